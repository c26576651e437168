#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the generated part of Documentation/Benchmark.md from the runs in
Benchmarks/results/ (update-results.sh calls it after the three runs).

The part between the markers <!-- begin generated --> and
<!-- end generated --> is replaced: the per-category 1 - Rand index of the
three runs (auto, k by model, paper) with the anchors, the split between the
models the defaults were first chosen on (ids 1-2 of each category) and the
others, and the all-metrics table and times of the automatic run, copied from
its summary.md.

  python3 Benchmarks/write-report.py [RESULTS_DIR [PAGE]]
"""
import csv
import os
import re
import sys

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
results = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "Benchmarks", "results")
page = sys.argv[2] if len(sys.argv) > 2 else os.path.join(root, "Documentation", "Benchmark.md")
runs = ["auto", "by-model", "paper"]


def rows(run):
    with open(os.path.join(results, run, "models.csv")) as f:
        return list(csv.DictReader(f))


def mean(values):
    values = list(values)
    return sum(values) / len(values) if values else float("nan")


data = {run: rows(run) for run in runs}
models = data["auto"]
categories = []
for r in models:
    if r["category"] not in categories:
        categories.append(r["category"])
by_id = {run: {r["id"]: r for r in data[run]} for run in runs}


def ri(run, ids):
    return mean(float(by_id[run][i]["RI"]) for i in ids if i in by_id[run])


def anchor(column, ids):
    return mean(float(by_id["auto"][i][column]) for i in ids if by_id["auto"][i][column] != "")


out = []
out.append("| category | models | auto | k by model | paper literal | humans | one segment | every face "
           "| segments, auto (humans' most common) |")
out.append("|---|---|---|---|---|---|---|---|---|")
for c in categories:
    ids = [r["id"] for r in models if r["category"] == c]
    segs = mean(float(by_id["auto"][i]["segments"]) for i in ids)
    human = mean(float(by_id["auto"][i]["segments_by_model"]) for i in ids)
    out.append("| %s | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.1f (%.1f) |" % (
        c, len(ids), ri("auto", ids), ri("by-model", ids), ri("paper", ids), anchor("humans_RI", ids),
        anchor("one_segment_RI", ids), anchor("every_face_RI", ids), segs, human))
ids = [r["id"] for r in models]
out.append("| **all** | %d | **%.3f** | **%.3f** | **%.3f** | %.3f | %.3f | %.3f | %.1f (%.1f) |" % (
    len(ids), ri("auto", ids), ri("by-model", ids), ri("paper", ids), anchor("humans_RI", ids),
    anchor("one_segment_RI", ids), anchor("every_face_RI", ids),
    mean(float(by_id["auto"][i]["segments"]) for i in ids),
    mean(float(by_id["auto"][i]["segments_by_model"]) for i in ids)))
first = [i for i in ids if (int(i) - 1) % 20 < 2]
rest = [i for i in ids if i not in first]
out.append("")
out.append("Means over the %d models with ids 1-2 of each category (those the defaults were first "
           "chosen on) and over the %d others:" % (len(first), len(rest)))
out.append("")
out.append("| models | auto | k by model | paper literal | humans |")
out.append("|---|---|---|---|---|")
for name, group in (("ids 1-2", first), ("ids 5-8", rest)):
    out.append("| %s (%d) | %.3f | %.3f | %.3f | %.3f |" % (
        name, len(group), ri("auto", group), ri("by-model", group), ri("paper", group),
        anchor("humans_RI", group)))

def cd(run, ids):
    # CD is undefined for a model left in one segment (it has no boundary):
    # the tool writes an empty field, and the mean is over the others.
    return mean(float(by_id[run][i]["CD"]) for i in ids if i in by_id[run] and by_id[run][i]["CD"] != "")


def cd_undefined(run, ids):
    return sum(1 for i in ids if i in by_id[run] and by_id[run][i]["CD"] == "")


out.append("")
out.append("Cut discrepancy (CD), mean over the models where it is defined (not for a model left in one "
           "segment: auto %d, k by model %d, paper literal %d): auto %.3f, k by model %.3f, paper literal %.3f; "
           "wrong segment count with k by model (more components than k aside): %d of %d." % (
               cd_undefined("auto", ids), cd_undefined("by-model", ids), cd_undefined("paper", ids),
               cd("auto", ids), cd("by-model", ids), cd("paper", ids),
               sum(1 for i in ids if by_id["by-model"][i]["segments"] != by_id["by-model"][i]["segments_by_model"]
                   and int(by_id["by-model"][i]["segments"]) < int(by_id["by-model"][i]["segments_by_model"])),
               len(ids)))

with open(os.path.join(results, "auto", "summary.md")) as f:
    summary = f.read()
metrics = re.search(r"## All metrics, mean over models\n\n(.*?)\n\n", summary, re.S)
times = re.search(r"## Time\n\n(.*?)\n", summary, re.S)
out.append("")
out.append("All metrics of the automatic run, means over the models (from `Benchmarks/results/auto/summary.md`):")
out.append("")
out.append(metrics.group(1) if metrics else "(no table)")
out.append("")
out.append("Time of the automatic run: " + (times.group(1) if times else "(not found)"))

with open(page) as f:
    text = f.read()
begin, end = "<!-- begin generated -->", "<!-- end generated -->"
if begin not in text or end not in text:
    sys.exit("write-report.py: %s has no %s ... %s markers" % (page, begin, end))
head, rest_text = text.split(begin, 1)
_, tail = rest_text.split(end, 1)
with open(page, "w") as f:
    f.write(head + begin + "\n" + "\n".join(out) + "\n" + end + tail)
print("write-report.py: wrote %s" % os.path.relpath(page), file=sys.stderr)
