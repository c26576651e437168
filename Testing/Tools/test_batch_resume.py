"""`meshseg batch` killed mid-run (SIGKILL to the batch and its workers, as
a crash or a lost machine would) and started again: it finishes every mesh,
with the labels of a clean run, redoing only what was not finished, and
leaves no partial file behind.

usage: test_batch_resume.py MESHSEG DATA_DIR TEMP_DIR
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import time

from tooltest import check, finish, runner

exe, data, tmp = sys.argv[1:4]
shutil.rmtree(tmp, ignore_errors=True)
inputs = os.path.join(tmp, "in")
os.makedirs(inputs)
run = runner(exe)
names = ["mesh%02d" % i for i in range(10)]
for i, name in enumerate(names):
    shutil.copy(os.path.join(data, ("animal.off", "cup.off")[i % 2]), os.path.join(inputs, name + ".off"))


def results(out):
    """The labels of every finished mesh of `out`, by name."""
    found = {}
    for name in names:
        seg = os.path.join(out, name + ".seg")
        if os.path.exists(os.path.join(out, name + ".stats.json")) and os.path.exists(seg):
            with open(seg) as f:
                found[name] = f.read()
    return found


def partial_files(out):
    return sorted(f for f in os.listdir(out) if f.endswith(".partial"))


clean = os.path.join(tmp, "clean")
rc, _, err = run("batch", inputs, "--out", clean, "--jobs", "1")
check(rc == 0 and len(results(clean)) == len(names), "a clean run segments all %d meshes: %s" % (len(names), err.strip()))

# Killed once the first mesh is finished, while others are not.
killed = os.path.join(tmp, "killed")
batch = subprocess.Popen([exe, "batch", inputs, "--out", killed, "--jobs", "1"], stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL, start_new_session=True)
deadline = time.monotonic() + 120
while time.monotonic() < deadline and batch.poll() is None and not results(killed):
    time.sleep(0.01)
if batch.poll() is None:
    os.killpg(batch.pid, signal.SIGKILL)
batch.wait()
done_before = results(killed)
check(batch.returncode == -signal.SIGKILL, "the batch was killed by SIGKILL (status %s)" % batch.returncode)
check(0 < len(done_before) < len(names), "killed mid-run: %d of %d meshes finished" % (len(done_before), len(names)))

rc, _, err = run("batch", inputs, "--out", killed, "--jobs", "1")
check(rc == 0, "the restarted batch succeeds: " + err.strip())
after = results(killed)
check(sorted(after) == sorted(names), "the restarted batch finishes every mesh")
check(all(after.get(name) == labels for name, labels in results(clean).items()),
      "every mesh has the labels of the clean run")
check(all(after[name] == labels for name, labels in done_before.items()),
      "the meshes finished before the kill are kept as they were")
with open(os.path.join(killed, "summary.csv")) as f:
    status = {row["name"]: row["status"] for row in csv.DictReader(f)}
check(all(status.get(name) == ("skipped" if name in done_before else "ok") for name in names),
      "the restarted run skips the meshes finished before the kill and redoes the others: %s" % status)
check(partial_files(killed) == [], "no partial file is left: %s" % partial_files(killed))
finish()
