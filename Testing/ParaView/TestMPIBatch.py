"""Examples/Python/batch_segment.py on 2 MPI ranks (pvbatch --mpi --symmetric)
against `meshseg batch` in one process: the same labels for every mesh, the
meshes shared by both ranks, one summary.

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
two = subprocess.run([mpiexec, "-n", "2", pvbatch, "--mpi", "--symmetric", os.path.join(examples, "batch_segment.py"),
                      inputs, os.path.join(tmp, "mpi")], capture_output=True, text=True, timeout=300)
print(two.stdout[-2000:] + two.stderr[-2000:])
check(two.returncode != 0 and "1 of the meshes failed" in two.stderr + two.stdout,
      "the MPI batch: the bad mesh makes the status non-zero")
with open(os.path.join(tmp, "mpi", "summary.csv")) as f:
    rows = {r["name"]: r for r in csv.DictReader(f)}
check(sorted(rows) == ["animal", "bad", "cup", "quadcube"], "one summary row per mesh")
check(sorted(set(r["rank"] for r in rows.values())) == ["0", "1"], "both ranks segmented meshes")
check(rows.get("bad", {}).get("status") == "failed", "the bad mesh is recorded as failed")
for name in ("animal", "cup", "quadcube"):
    with open(os.path.join(tmp, "one", name + ".seg")) as a, open(os.path.join(tmp, "mpi", name + ".seg")) as b:
        check(a.read() == b.read(), name + ": the same labels on 2 ranks as in one process")
check(os.path.exists(os.path.join(tmp, "mpi", "animal.vtp")), "the meshes are written")

# Without --symmetric only rank 0 would run the script: refused with a message.
p = subprocess.run([mpiexec, "-n", "2", pvbatch, "--mpi", os.path.join(examples, "batch_segment.py"), inputs,
                    os.path.join(tmp, "x")], capture_output=True, text=True, timeout=300)
check(p.returncode != 0 and "--symmetric" in p.stderr, "without --symmetric: a message naming it")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
