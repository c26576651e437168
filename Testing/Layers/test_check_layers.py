#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The layering check (check_layers.py) on small trees made here: it passes
a tree that keeps the layers and fails each kind of violation."""
import os
import subprocess
import sys
import tempfile

CHECK = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_layers.py")

GOOD = {
    "Filters/Core/meshseg/Topology.h": "#include <vector>\n",
    "Filters/vtkMeshSegThing.h": '#include "meshseg/Topology.h"\n#include "vtkObject.h"\n',
    "Apps/Tool.cxx": '#include "vtkMeshSegThing.h"\n',
    "Python/src/Module.cxx": '#include "meshseg/Topology.h"\n#include "Local.h"\n#include <pybind11/pybind11.h>\n',
    "Python/src/Local.h": "\n",
    "Support/meshseg/testing/Meshes.h": '#include "meshseg/Topology.h"\n',
    "Testing/Core/TestTopology.cxx": '#include "meshseg/testing/Meshes.h"\n#include "Helper.h"\n',
    "Testing/Core/Helper.h": "\n",
    "Benchmarks/Bench.cxx": '#include "meshseg/testing/Meshes.h"\n',
    "Benchmarks/CMakeLists.txt": "target_include_directories(b PRIVATE Support)\n",
}

VIOLATIONS = {
    "a benchmark includes a test file": ("Benchmarks/Bench2.cxx", '#include "Helper.h"\n'),
    "the tool includes a benchmark header": ("Benchmarks/Lib/Data.h", "\n", "Apps/Bench.cxx", '#include "Lib/Data.h"\n'),
    "a test includes a benchmark header": ("Benchmarks/Only.h", "\n", "Testing/Core/TestB.cxx", '#include "Only.h"\n'),
    "the product includes test support": ("Apps/Tool2.cxx", '#include "meshseg/testing/Meshes.h"\n'),
    "the core includes VTK": ("Filters/Core/Bad.cxx", '#include "vtkPolyData.h"\n'),
    "the core includes the VTK layer": ("Filters/Core/Bad2.cxx", '#include "vtkMeshSegThing.h"\n'),
    "the Python module includes VTK": ("Python/src/Bad.cxx", '#include "vtkPolyData.h"\n'),
    "the Python module includes the VTK layer": ("Python/src/Bad2.cxx", '#include "vtkMeshSegThing.h"\n'),
    "an include path into Testing": ("Benchmarks/More.cmake", 'include_directories("${X}/../Testing/Core")\n'),
}


def make_tree(root, files):
    for path, text in files.items():
        full = os.path.join(root, path)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        with open(full, "w") as out:
            out.write(text)


def run(root):
    return subprocess.run([sys.executable, CHECK, root], capture_output=True, text=True)


def main():
    failures = 0
    with tempfile.TemporaryDirectory() as root:
        make_tree(root, GOOD)
        result = run(root)
        if result.returncode != 0:
            print("FAIL: a tree that keeps the layers was refused:\n" + result.stdout)
            failures += 1
    for name, spec in VIOLATIONS.items():
        with tempfile.TemporaryDirectory() as root:
            files = dict(GOOD)
            files.update(dict(zip(spec[0::2], spec[1::2])))
            make_tree(root, files)
            result = run(root)
            if result.returncode != 1 or "violation" not in result.stdout:
                print("FAIL: %s was not caught:\n%s" % (name, result.stdout))
                failures += 1
    print("%d passed, %d failed" % (1 + len(VIOLATIONS) - failures, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
