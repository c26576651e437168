"""Tests of `meshseg batch`: every mesh of a folder segmented, the same labels
as `meshseg segment` whatever the number of jobs, a bad mesh recorded without
stopping the others, finished meshes skipped on a second run, --force, --split.

usage: test_batch.py MESHSEG DATA_DIR TEMP_DIR
"""
import csv
import os
import shutil
import sys

from tooltest import check, finish, run_on_terminal, runner

exe, data, tmp = sys.argv[1:4]
shutil.rmtree(tmp, ignore_errors=True)
inputs = os.path.join(tmp, "in")
os.makedirs(inputs)
run = runner(exe)

for name in ("animal.off", "cup.off", "quadcube.off"):
    shutil.copy(os.path.join(data, name), inputs)
with open(os.path.join(inputs, "bad.off"), "w") as f:
    f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n")
with open(os.path.join(inputs, "notes.txt"), "w") as f:
    f.write("not a mesh\n")
good = ["animal", "cup", "quadcube"]


def summary(out):
    with open(os.path.join(out, "summary.csv")) as f:
        return {r["name"]: r for r in csv.DictReader(f)}


def labels(path):
    with open(path) as f:
        return f.read().split()


# The reference: meshseg segment, one mesh at a time.
reference = {}
for name in good:
    path = os.path.join(tmp, name + ".seg")
    rc, out, err = run("segment", os.path.join(inputs, name + ".off"), "--labels", path)
    check(rc == 0, "segment " + name + " " + err.strip())
    reference[name] = labels(path) if rc == 0 else None

for jobs in ("1", "2"):
    out_dir = os.path.join(tmp, "out-" + jobs)
    rc, out, err = run("batch", inputs, "--out", out_dir, "--jobs", jobs)
    check(rc == 1 and "1 of 4 meshes failed" in err, "--jobs %s: a bad mesh makes the exit status 1: %s" % (jobs, err.strip()))
    rows = summary(out_dir)
    check(sorted(rows) == sorted(good + ["bad"]), "--jobs %s: one summary row per mesh, no row for notes.txt" % jobs)
    check(rows.get("bad", {}).get("status") == "failed" and "non-finite" in rows.get("bad", {}).get("error", ""),
          "--jobs %s: the bad mesh's error is in the summary" % jobs)
    for name in good:
        r = rows.get(name, {})
        check(r.get("status") == "ok" and int(r.get("faces") or 0) > 0 and int(r.get("segments") or 0) > 0,
              "--jobs %s: %s ok with faces and segments in the summary" % (jobs, name))
        seg = os.path.join(out_dir, name + ".seg")
        check(os.path.exists(seg) and labels(seg) == reference[name], "--jobs %s: %s labels as meshseg segment's" % (jobs, name))
        check(os.path.exists(os.path.join(out_dir, name + ".vtp")), "--jobs %s: %s.vtp written" % (jobs, name))
    # Not a terminal: one line per mesh on standard output.
    check(sum(1 for line in out.splitlines() if line.startswith("[")) == 4, "--jobs %s: one line per mesh" % jobs)

# A second run skips what is done (and tries the bad mesh again); --force redoes.
out_dir = os.path.join(tmp, "out-1")
stamp = os.path.getmtime(os.path.join(out_dir, "cup.seg"))
rc, out, err = run("batch", inputs, "--out", out_dir)
rows = summary(out_dir)
check(rc == 1 and "skipping 3 meshes" in out and all(rows[n]["status"] == "skipped" for n in good)
      and os.path.getmtime(os.path.join(out_dir, "cup.seg")) == stamp, "a second run skips the finished meshes")
check(all(rows[n]["segments"] == summary(os.path.join(tmp, "out-2"))[n]["segments"] for n in good),
      "skipped meshes keep their counts in the summary")
# Other options redo a mesh without --force; the same options again skip it.
# The options are recorded in <name>.stats.json and in summary.csv.
opt_dir = os.path.join(tmp, "out-options")
animal = os.path.join(inputs, "animal.off")
rc, out, err = run("batch", animal, "--out", opt_dir, "--quiet")
first = labels(os.path.join(opt_dir, "animal.seg")) if rc == 0 else None
check(rc == 0 and summary(opt_dir)["animal"]["options"] == "", "default options recorded as none: " + err.strip())
rc, out, err = run("batch", animal, "--out", opt_dir, "--segments", "3", "--quiet")
rows = summary(opt_dir)
third = labels(os.path.join(opt_dir, "animal.seg")) if rc == 0 else None
check(rc == 0 and rows["animal"]["status"] == "ok" and rows["animal"]["segments"] == "3" and
      rows["animal"]["options"] == "--segments 3" and len(set(third or [])) == 3 and third != first,
      "--segments 3 after a default run redoes the mesh, its labels change: %s %s" % (rows.get("animal"), err.strip()))
with open(os.path.join(opt_dir, "animal.stats.json")) as f:
    check('"options": "--segments 3"' in f.read(), "the options are in animal.stats.json")
stamp = os.path.getmtime(os.path.join(opt_dir, "animal.seg"))
rc, out, err = run("batch", animal, "--out", opt_dir, "--segments", "3", "--quiet")
check(rc == 0 and summary(opt_dir)["animal"]["status"] == "skipped" and
      os.path.getmtime(os.path.join(opt_dir, "animal.seg")) == stamp, "the same options again skip the mesh")
rc, out, err = run("batch", animal, "--out", opt_dir, "--segments", "3", "--threads", "1", "--quiet")
check(rc == 0 and summary(opt_dir)["animal"]["status"] == "skipped", "--threads does not count as an option")
rc, out, err = run("batch", animal, "--out", opt_dir, "--quiet")
check(rc == 0 and summary(opt_dir)["animal"]["status"] == "ok" and labels(os.path.join(opt_dir, "animal.seg")) == first,
      "back to the default options: redone, the first run's labels")
# A stats file without recorded options (an older meshseg's) is redone.
with open(os.path.join(opt_dir, "animal.stats.json"), "w") as f:
    f.write('{"faces": 1}\n')
rc, out, err = run("batch", animal, "--out", opt_dir, "--quiet")
check(rc == 0 and summary(opt_dir)["animal"]["status"] == "ok", "results without recorded options are redone")

rc, out, err = run("batch", os.path.join(inputs, "cup.off"), "--out", out_dir, "--force", "--segments", "2")
rows = summary(out_dir)
check(rc == 0 and list(rows) == ["cup"] and rows["cup"]["status"] == "ok" and rows["cup"]["segments"] == "2",
      "--force with files given redoes them, options passed on (--segments 2)")

# --split: each mesh's pieces in DIR/<name>/.
out_dir = os.path.join(tmp, "out-split")
rc, out, err = run("batch", os.path.join(inputs, "animal.off"), os.path.join(inputs, "cup.off"), "--out", out_dir,
                   "--split", "--format", "ply", "--quiet")
rows = summary(out_dir)
for name in ("animal", "cup"):
    pieces = os.listdir(os.path.join(out_dir, name)) if os.path.isdir(os.path.join(out_dir, name)) else []
    check(rc == 0 and len(pieces) == int(rows[name]["segments"]) and all(p.endswith(".ply") for p in pieces),
          "--split: %s's %d pieces" % (name, len(pieces)))
check(out == "", "--quiet prints nothing")

# On a terminal: one progress line (meshes done, a bar), redrawn in place,
# instead of a line per mesh.
rc, stdout, drawn = run_on_terminal([exe, "batch", os.path.join(inputs, "animal.off"), os.path.join(inputs, "cup.off"),
                                     "--out", os.path.join(tmp, "out-tty"), "--jobs", "2"])
check(rc == 0 and b"meshseg batch 2/2 [" in drawn and b"\r" in drawn and b"100%" in drawn,
      "a terminal gets a progress bar: %r" % drawn[-120:])
check(not any(line.startswith(b"[") for line in stdout.splitlines()), "no line per mesh on a terminal")

# Errors before any work.
rc, out, err = run("batch", inputs)
check(rc != 0 and "usage" in err, "batch without --out is refused")
rc, out, err = run("batch", os.path.join(tmp, "missing"), "--out", os.path.join(tmp, "x"))
check(rc != 0 and "missing" in err, "a missing input is refused")
rc, out, err = run("batch", inputs, "--out", os.path.join(tmp, "x"), "--max-seeds", "0")
check(rc != 0 and "--max-seeds" in err and not os.path.exists(os.path.join(tmp, "x", "summary.csv")),
      "a bad segment option is refused before any work")
os.makedirs(os.path.join(tmp, "dup"))
shutil.copy(os.path.join(data, "cup.off"), os.path.join(tmp, "dup", "cup.off"))
rc, out, err = run("batch", inputs, os.path.join(tmp, "dup"), "--out", os.path.join(tmp, "x"))
check(rc != 0 and "same results" in err, "two inputs of the same name are refused")

finish()
