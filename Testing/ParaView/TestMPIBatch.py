"""Examples/Python/batch_segment.py on 2 MPI ranks (pvbatch --mpi, and with
--symmetric) against `meshseg batch` in one process: the same labels for
every mesh, the meshes shared by both ranks, one summary.

usage: TestMPIBatch.py MPIEXEC PVBATCH MESHSEG DATA_DIR EXAMPLES_DIR TEMP_DIR
"""
import csv
import os
import shutil
import subprocess
import sys

mpiexec, pvbatch, tool, data, examples, tmp = sys.argv[1:7]
shutil.rmtree(tmp, ignore_errors=True)
inputs = os.path.join(tmp, "in")
os.makedirs(inputs)
for name in ("animal", "cup", "quadcube"):
    shutil.copy(os.path.join(data, name + ".off"), inputs)
with open(os.path.join(inputs, "bad.off"), "w") as f:
    f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n")
failures = []


def check(cond, what):
    print(("ok: " if cond else "FAILED: ") + what)
    if not cond:
        failures.append(what)


one = subprocess.run([tool, "batch", inputs, "--out", os.path.join(tmp, "one"), "--quiet"], capture_output=True,
                     text=True, timeout=300)
check(one.returncode == 1, "meshseg batch: the bad mesh makes the status 1")
for mode in ([], ["--symmetric"]):
    out = os.path.join(tmp, "mpi" + "".join(mode))
    what = "pvbatch --mpi " + " ".join(mode)
    two = subprocess.run([mpiexec, "-n", "2", pvbatch, "--mpi"] + mode + [os.path.join(examples, "batch_segment.py"),
                          inputs, out], capture_output=True, text=True, timeout=300)
    print(two.stdout[-2000:] + two.stderr[-2000:])
    check(two.returncode != 0 and "1 of the meshes failed" in two.stderr + two.stdout,
          what + ": the bad mesh makes the status non-zero")
    with open(os.path.join(out, "summary.csv")) as f:
        rows = {r["name"]: r for r in csv.DictReader(f)}
    check(sorted(rows) == ["animal", "bad", "cup", "quadcube"], what + ": one summary row per mesh")
    check(sorted(set(r["rank"] for r in rows.values())) == ["0", "1"], what + ": both ranks segmented meshes")
    check(rows.get("bad", {}).get("status") == "failed", what + ": the bad mesh is recorded as failed")
    for name in ("animal", "cup", "quadcube"):
        with open(os.path.join(tmp, "one", name + ".seg")) as a, open(os.path.join(out, name + ".seg")) as b:
            check(a.read() == b.read(), what + ": " + name + " has the labels of the one-process batch")
    check(os.path.exists(os.path.join(out, "animal.vtp")), what + ": the meshes are written")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
