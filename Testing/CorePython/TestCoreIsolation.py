#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""meshseg_core stands alone: its extension links no VTK or ParaView library
(ldd), and it imports and segments with PYTHONPATH holding only its own
folder, loading no VTK module.

usage: TestCoreIsolation.py PACKAGE_PARENT_DIR
"""
import glob
import os
import re
import subprocess
import sys
import tempfile

folder = os.path.abspath(sys.argv[1])
extensions = glob.glob(os.path.join(folder, "meshseg_core", "_core*.so"))
failures = []


def check(cond, what):
    print(("ok: " if cond else "FAILED: ") + what)
    if not cond:
        failures.append(what)


check(len(extensions) == 1, "one extension in %s: %s" % (folder, extensions))
if extensions:
    linked = subprocess.run(["ldd", extensions[0]], capture_output=True, text=True, check=True).stdout
    print(linked)
    check(not re.search(r"vtk|paraview", linked, re.IGNORECASE), "ldd lists no VTK or ParaView library")
    check("libMeshSeg" not in linked, "the core is linked in (static), not a library to find")

script = r"""
import sys, numpy, meshseg_core
points = numpy.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
faces = numpy.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
r = meshseg_core.segment(points, faces)
assert r.labels.shape == (4,), r.labels
print(meshseg_core.__file__)
print(",".join(sorted(m for m in sys.modules if "vtk" in m.lower() or m.startswith("meshseg"))))
"""
env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
env["PYTHONPATH"] = folder
with tempfile.TemporaryDirectory() as elsewhere:  # not the source tree
    run = subprocess.run([sys.executable, "-c", script], env=env, cwd=elsewhere, capture_output=True, text=True)
print(run.stdout, run.stderr)
check(run.returncode == 0, "imports and segments with PYTHONPATH=%s alone" % folder)
lines = run.stdout.split("\n")
check(len(lines) > 1 and lines[0].startswith(folder), "the module comes from that folder")
check(len(lines) > 1 and lines[1] == "meshseg_core,meshseg_core._core", "no VTK module loaded: %r" % lines[1:2])
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
