"""Tests of `meshseg benchmark` on a benchmark folder made here: three small
synthetic meshes, their manifest.tsv and human .seg files.

usage: test_benchmark.py MESHSEG TEMP_DIR
"""
import csv
import json
import math
import os
import re
import shutil
import struct
import sys
import zlib

from tooltest import check, finish, runner

exe, tmp = sys.argv[1:3]
shutil.rmtree(tmp, ignore_errors=True)
os.makedirs(tmp)
run = runner(exe)


def surface(radius, rows=18, cols=24):
    """A closed surface r = radius(theta, phi) over a latitude-longitude grid."""
    verts = [(0.0, 0.0, radius(0.0, 0.0))]
    for i in range(1, rows):
        theta = math.pi * i / rows
        for j in range(cols):
            phi = 2 * math.pi * j / cols
            r = radius(theta, phi)
            verts.append((r * math.sin(theta) * math.cos(phi), r * math.sin(theta) * math.sin(phi), r * math.cos(theta)))
    verts.append((0.0, 0.0, -radius(math.pi, 0.0)))
    south = len(verts) - 1
    ring = lambda i, j: 1 + (i - 1) * cols + j % cols
    faces = [(0, ring(1, j), ring(1, j + 1)) for j in range(cols)]
    for i in range(1, rows - 1):
        for j in range(cols):
            faces.append((ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)))
            faces.append((ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)))
    faces += [(south, ring(rows - 1, j + 1), ring(rows - 1, j)) for j in range(cols)]
    return verts, faces


# Model 1: a capsule (long in z); 2: a ball with four bumps; 3: a peanut.
shapes = {
    "1": surface(lambda t, p: 1.0 + 1.2 * abs(math.cos(t)) ** 3, 20, 24),
    "2": surface(lambda t, p: 1.0 + 0.5 * max(0.0, math.sin(t) * math.cos(2 * p)) ** 8, 18, 32),
    "3": surface(lambda t, p: 1.0 + 0.6 * math.cos(2 * t) ** 2 * (1 if abs(math.cos(t)) > 0.3 else 0.3)),
}
categories = {"1": "Capsule", "2": "Ball", "3": "Capsule"}
off, seg = os.path.join(tmp, "data", "off"), os.path.join(tmp, "data", "seg", "Benchmark")
truths = {}
manifest = ["id\tcategory\tn_vertices\tn_faces\tn_human_segs\tk_per_human_seg(_0,_1,...)\tnSeg_ByModel\tnSeg_ByCategory"]
for mid, (verts, faces) in shapes.items():
    os.makedirs(off, exist_ok=True)
    with open(os.path.join(off, mid + ".off"), "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(verts), len(faces)))
        f.writelines("%.6f %.6f %.6f\n" % v for v in verts)
        f.writelines("3 %d %d %d\n" % t for t in faces)
    centres = [[sum(verts[i][k] for i in t) / 3 for k in range(3)] for t in faces]
    # Human segmentations: halves, thirds along z, and (model 3) quarters.
    humans = [[int(c[2] > 0) for c in centres],
              [0 if c[2] < -0.5 else 1 if c[2] < 0.5 else 2 for c in centres]]
    if mid == "3":
        humans.append([int(c[2] > 0) * 2 + int(c[0] > 0) for c in centres])
    truths[mid] = humans
    os.makedirs(os.path.join(seg, mid), exist_ok=True)
    for k, labels in enumerate(humans):
        with open(os.path.join(seg, mid, "%s_%d.seg" % (mid, k)), "w") as f:
            f.writelines("%d\n" % l for l in labels)
    manifest.append("%s\t%s\t%d\t%d\t%d\t%s\t%d\t%d" % (mid, categories[mid], len(verts), len(faces), len(humans),
                                                       ",".join(str(len(set(h))) for h in humans),
                                                       len(set(humans[-1])), 3))
with open(os.path.join(tmp, "data", "manifest.tsv"), "w") as f:
    f.write("\n".join(manifest) + "\n")
data = os.path.join(tmp, "data")


def exact_ri(a, b):
    """1 - Rand index over unordered face pairs."""
    n = len(a)
    pairs = lambda counts: sum(c * (c - 1) // 2 for c in counts.values())
    ca, cb, cab = {}, {}, {}
    for x, y in zip(a, b):
        ca[x] = ca.get(x, 0) + 1
        cb[y] = cb.get(y, 0) + 1
        cab[(x, y)] = cab.get((x, y), 0) + 1
    disagree = pairs(ca) + pairs(cb) - 2 * pairs(cab)
    return disagree / (n * (n - 1) / 2)


def read_png(path):
    """Width, height and rows of RGB(A) pixels of an 8-bit PNG (non-interlaced)."""
    with open(path, "rb") as f:
        blob = f.read()
    if blob[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    pos, idat, header = 8, b"", None
    while pos < len(blob):
        length, kind = struct.unpack(">I4s", blob[pos:pos + 8])
        body = blob[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour = header[:4]
    if depth != 8 or colour not in (2, 6):
        return None
    bpp = 3 if colour == 2 else 4
    raw, stride, rows, prev = zlib.decompress(idat), width * bpp, [], bytearray(width * bpp)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b, c = prev[x], prev[x - bpp] if x >= bpp else 0
            if kind == 1:
                line[x] = (line[x] + a) & 255
            elif kind == 2:
                line[x] = (line[x] + b) & 255
            elif kind == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x:x + 3]) for x in range(0, stride, bpp)])
        prev = line
    return width, height, rows


def check_png(path, width, height, what, min_colours=4):
    png = read_png(path) if os.path.exists(path) else None
    check(png is not None, what + ": an 8-bit RGB PNG " + os.path.basename(path))
    if png is None:
        return None
    check(png[0] == width and png[1] == height, "%s is %dx%d (got %dx%d)" % (what, width, height, png[0], png[1]))
    pixels = [p for row in png[2] for p in row]
    colours = set(pixels)
    drawn = sum(1 for p in pixels if p != (255, 255, 255)) / len(pixels)
    check(len(colours) >= min_colours and drawn > 0.02,
          "%s is not blank (%d colours, %.0f%% not white)" % (what, len(colours), 100 * drawn))
    return png


def run_benchmark(out, *extra):
    rc, stdout, err = run("benchmark", data, "--out", out, "--labels", *extra)
    check(rc == 0, "benchmark %s runs: %s" % (" ".join(extra), err.strip()[-300:]))
    progress = [l for l in err.splitlines() if re.search(r"\[\d/3\] \d \w+: \d+ faces", l)]
    check(len(progress) == 3, "one progress line per mesh on standard error (%d)" % len(progress))
    rows = []
    if os.path.exists(os.path.join(out, "models.csv")):
        with open(os.path.join(out, "models.csv")) as f:
            rows = list(csv.DictReader(f))
    check(len(rows) == 3, "models.csv has 3 rows")
    return rows


out = os.path.join(tmp, "auto")
rows = run_benchmark(out)
columns = ["id", "category", "faces", "vertices", "humans", "seed_limit", "seeds", "segments", "segments_by_model",
           "CD", "HD", "Rm", "Rf", "RI", "GCE", "LCE", "humans_RI", "one_segment_RI", "every_face_RI",
           "seconds_read", "seconds_curvature", "seconds_feature_points", "seconds_seeds",
           "seconds_segmentation", "seconds_metrics", "seconds_total"]
check(rows and all(c in rows[0] for c in columns), "models.csv has the columns " + ", ".join(columns))
for r in rows:
    mid = r["id"]
    humans = truths[mid]
    n = len(humans[0])
    check(r["category"] == categories[mid] and int(r["faces"]) == n and int(r["humans"]) == len(humans),
          "model %s: category, faces and humans as in the folder" % mid)
    check(r["seed_limit"] == "auto" and 1 <= int(r["segments"]) <= int(r["seeds"]) <= 1000,
          "model %s: seed limit auto, %s seeds, %s segments" % (mid, r["seeds"], r["segments"]))
    for k in ("HD", "Rm", "Rf", "RI", "GCE", "LCE", "humans_RI", "one_segment_RI", "every_face_RI"):
        check(0.0 <= float(r[k]) <= 1.0, "model %s: %s = %s is in [0, 1]" % (mid, k, r[k]))
    stages = [float(r[k]) for k in columns if k.startswith("seconds_") and k != "seconds_total"]
    # The stages are timed inside the total (which also holds the steps between them).
    check(all(s >= 0 for s in stages) and 0 < sum(stages) <= float(r["seconds_total"]) + 1e-3
          and float(r["seconds_total"]) < 60,
          "model %s: the seconds per stage, %.4f in all, fit in the total %s" % (mid, sum(stages), r["seconds_total"]))
    # Anchors, computed here from their definitions (exact 1 - Rand index).
    one = sum(exact_ri([0] * n, h) for h in humans) / len(humans)
    every = sum(exact_ri(list(range(n)), h) for h in humans) / len(humans)
    pairs = [sum(exact_ri(a, b) for j, b in enumerate(humans) if j != i) / (len(humans) - 1)
             for i, a in enumerate(humans)]
    check(abs(float(r["one_segment_RI"]) - one) < 1e-5, "model %s: one-segment anchor %s = %.6f" % (mid, r["one_segment_RI"], one))
    check(abs(float(r["every_face_RI"]) - every) < 1e-5, "model %s: every-face anchor %s = %.6f" % (mid, r["every_face_RI"], every))
    check(abs(float(r["humans_RI"]) - sum(pairs) / len(pairs)) < 1e-5,
          "model %s: human anchor %s = %.6f" % (mid, r["humans_RI"], sum(pairs) / len(pairs)))
    # The prediction's metrics are those of `meshseg evaluate` on its labels.
    truth_files = [os.path.join(seg, mid, "%s_%d.seg" % (mid, k)) for k in range(len(humans))]
    rc, stdout, err = run("evaluate", os.path.join(off, mid + ".off"), os.path.join(out, "labels", mid + ".seg"),
                          *truth_files, "--json")
    if rc == 0:
        ev = json.loads(stdout)
        same = all(abs(ev[k] - float(r[k])) < 2e-6 for k in ("HD", "Rm", "Rf", "RI", "GCE", "LCE"))
        same = same and ((ev["CD"] is None and r["CD"] == "") or abs(ev["CD"] - float(r["CD"] or "nan")) < 2e-6)
        check(same, "model %s: the CSV's metrics are those of meshseg evaluate" % mid)
        with open(os.path.join(out, "labels", mid + ".seg")) as f:
            labels = [int(x) for x in f.read().split()]
        check(len(set(labels)) == int(r["segments"]), "model %s: the labels have %s segments" % (mid, r["segments"]))
    else:
        check(False, "evaluate on the benchmark's labels: " + err.strip())

summary_path = os.path.join(out, "summary.md")
summary = open(summary_path).read() if os.path.exists(summary_path) else ""
for text in ("Seed limit: **auto**", "exact definitions", "| Capsule | 2 |", "| Ball | 1 |", "| **all** | 3 |",
             "| humans |", "| one segment |", "| every face |", "| meshseg |", "## Time"):
    check(text in summary, "summary.md has '%s'" % text)
humans_row = re.search(r"\| humans \| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) \| ([0-9.]+) \|", summary)
check(humans_row is not None and humans_row.group(3) == humans_row.group(4),
      "the human anchor counts each pair both ways (its Rm equals its Rf)")
if rows:
    mean_ri = sum(float(r["RI"]) for r in rows) / 3
    check("| **all** | 3 | **%.3f** |" % mean_ri in summary, "summary.md gives the mean 1 - RI over models %.3f" % mean_ri)
check_png(os.path.join(out, "ri_by_category.png"), 960, 480, "the 1 - RI chart")
check_png(os.path.join(out, "seconds_by_faces.png"), 960, 480, "the seconds chart")
sheet = check_png(os.path.join(out, "segmentations.png"), 3 * 128, 128, "the contact sheet")
if sheet:
    for k in range(3):
        tile = set(p for row in sheet[2] for p in row[k * 128:(k + 1) * 128])
        check(len(tile) > 10, "tile %d of the contact sheet is drawn (%d colours)" % (k, len(tile)))

# Both protocols from one run: the automatic count and k by model.
auto_rows = {r["id"]: r for r in rows}
for r in rows:
    check(r["RI_automatic"] == r["RI"] and r["segments_automatic"] == r["segments"],
          "model %s: the automatic columns are the main ones of an automatic run" % r["id"])
    check(r["segments_k_by_model"] == r["segments_by_model"],
          "model %s: k by model gives exactly %s segments (%s)" % (r["id"], r["segments_by_model"], r["segments_k_by_model"]))
for text in ("## Both protocols", "| automatic |", "| k by model |", "Segment count (the *meshseg* columns): **auto**"):
    check(text in summary, "summary.md has '%s'" % text)
out = os.path.join(tmp, "segments-by-model")
k_rows = run_benchmark(out, "--segments", "by-model")
for r in k_rows:
    a = auto_rows.get(r["id"])
    check(r["segments"] == r["segments_by_model"] and r["RI"] == r["RI_k_by_model"],
          "--segments by-model: model %s has %s segments and its main columns are k by model's" % (r["id"], r["segments_by_model"]))
    check(a is not None and a["RI_automatic"] == r["RI_automatic"] and a["RI_k_by_model"] == r["RI_k_by_model"],
          "--segments by-model: model %s scores both protocols as the automatic run does" % r["id"])
summary = open(os.path.join(out, "summary.md")).read() if os.path.exists(os.path.join(out, "summary.md")) else ""
check("Segment count (the *meshseg* columns): **by-model**" in summary, "the summary names the segment count")

# Seed limit from the humans' segment counts (a budget of the paper's seeds;
# no sample seeds here, to count them), and --match-segeval.
out = os.path.join(tmp, "by-model")
rows = run_benchmark(out, "--seed-limit", "by-model", "--match-segeval", "--sample-seeds", "0")
for r in rows:
    check(r["seed_limit"] == r["segments_by_model"] and int(r["seeds"]) <= int(r["segments_by_model"]),
          "by-model: model %s has at most %s seeds (%s)" % (r["id"], r["segments_by_model"], r["seeds"]))
    n = int(r["faces"])
    one = sum(exact_ri([0] * n, h) for h in truths[r["id"]]) / len(truths[r["id"]])
    check(abs(float(r["one_segment_RI"]) - one * n / (n - 1)) < 1e-5, "--match-segeval: segEval's 1 - RI (x N/(N-1))")
summary = open(os.path.join(out, "summary.md")).read() if os.path.exists(os.path.join(out, "summary.md")) else ""
check("Seed limit: **by-model**" in summary and "--match-segeval" in summary, "the summary names the seed limit and metrics")

# Errors.
for bad_args, what in (((tmp,), "a folder without manifest.tsv"),
                       ((data, "--seed-limit", "some"), "--seed-limit some"),
                       ((data, "--segments", "7"), "--segments 7"),
                       ((data, "--seed-limit", "by-model", "--max-seeds", "3"), "--max-seeds with --seed-limit by-model"),
                       ((data, "--seeds", "1,2"), "--seeds"),
                       ((data, "--radius-factor", "7"), "--radius-factor 7")):
    rc, stdout, err = run("benchmark", *bad_args, "--out", os.path.join(tmp, "bad"))
    check(rc != 0 and "error" in err, "benchmark refuses " + what)
os.remove(os.path.join(seg, "3", "3_2.seg"))
rc, stdout, err = run("benchmark", data, "--out", os.path.join(tmp, "missing"))
check(rc != 0 and "3_2.seg" in err and os.path.exists(os.path.join(tmp, "missing", "summary.md")),
      "a missing human segmentation fails that model (named), the others are still reported")

# Without a display and without Xvfb: the scores are written, the PNGs are
# not, one message says why and the exit status is 1 (never a core dump).
import subprocess  # noqa: E402
env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
env["PATH"] = "/nonexistent"
headless = os.path.join(tmp, "headless")
p = subprocess.run([os.path.abspath(exe), "benchmark", data, "--out", headless], env=env, capture_output=True,
                   text=True, timeout=300)
check(p.returncode == 1 and "no X display" in p.stderr and "xvfb" in p.stderr,
      "benchmark without a display: exit status 1 and a message (status %d)" % p.returncode)
check(os.path.exists(os.path.join(headless, "models.csv")) and os.path.exists(os.path.join(headless, "summary.md")),
      "benchmark without a display still writes models.csv and summary.md")
check(not any(f.endswith(".png") for f in os.listdir(headless)) if os.path.isdir(headless) else False,
      "benchmark without a display writes no PNG")

finish()
