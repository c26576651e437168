#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Checks the direction of the repository's layers: the module (Filters/,
its core Filters/Core/) at the bottom; the tool (Apps/) and the plugin
(Plugin/) over it; the test-support library (Support/) over the core; the
benchmarks (Benchmarks/) and the tests (Testing/) on top. Nothing reaches
back down:

- no file outside Testing/ includes a file of Testing/, and no file outside
  Benchmarks/ one of Benchmarks/;
- the product (Filters/, Apps/, Plugin/) includes nothing of Support/ either;
- the core (Filters/Core/) includes no VTK header and nothing of the VTK
  layer;
- the numpy-only Python module (Python/) includes no VTK header and nothing
  but the core;
- no CMake file outside Testing/ (or Benchmarks/) puts a folder of Testing/
  (or Benchmarks/) on an include path.

Usage: check_layers.py REPO_ROOT. Prints each violation and exits 1 when
there is one, else prints how many files it read and exits 0.
"""
import os
import re
import sys

SOURCE_EXTENSIONS = (".h", ".cxx", ".cpp", ".hpp", ".in")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')
SKIPPED_FOLDERS = {".git", "build", "build-asan", "demo-output"}


def layer_of(path):
    """The top folder of a repository-relative path ("Filters/Core" for the core)."""
    parts = path.split("/")
    if parts[0] == "Filters" and len(parts) > 1 and parts[1] == "Core":
        return "Filters/Core"
    return parts[0]


def source_files(root):
    for folder, subfolders, files in os.walk(root):
        subfolders[:] = sorted(d for d in subfolders if d not in SKIPPED_FOLDERS and not d.startswith("build"))
        for name in sorted(files):
            path = os.path.relpath(os.path.join(folder, name), root).replace(os.sep, "/")
            yield path


def headers_by_name(root, paths):
    """Every header's repository path, by the paths an include may spell it
    with (its file name, and each tail of its path)."""
    index = {}
    for path in paths:
        if not path.endswith((".h", ".hpp")):
            continue
        parts = path.split("/")
        for start in range(len(parts)):
            index.setdefault("/".join(parts[start:]), set()).add(path)
    return index


def forbidden(from_layer, to_path):
    """Why a file of `from_layer` may not include `to_path`, or None."""
    to_layer = layer_of(to_path)
    if to_layer == from_layer:
        return None
    if to_layer == "Testing":
        return "includes from Testing/ outside Testing/"
    if to_layer == "Benchmarks":
        return "includes from Benchmarks/ outside Benchmarks/"
    if to_layer == "Support" and from_layer in ("Filters", "Filters/Core", "Apps", "Plugin"):
        return "product code includes the test-support library"
    if from_layer == "Filters/Core" and to_layer != "Filters/Core":
        return "the VTK-free core includes from " + to_layer + "/"
    if from_layer == "Python" and to_layer != "Filters/Core":
        return "the numpy-only module includes from " + to_layer + "/"
    if from_layer in ("Filters", "Filters/Core") and to_layer in ("Apps", "Plugin"):
        return "the module includes from " + to_layer + "/"
    return None


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    paths = list(source_files(root))
    index = headers_by_name(root, paths)
    problems = []
    read = 0
    for path in paths:
        layer = layer_of(path)
        full = os.path.join(root, path)
        if path.endswith(SOURCE_EXTENSIONS):
            read += 1
            with open(full, encoding="utf-8", errors="replace") as source:
                for number, line in enumerate(source, 1):
                    match = INCLUDE.match(line)
                    if not match:
                        continue
                    included = match.group(1)
                    if layer in ("Filters/Core", "Python") and re.match(r"vtk[A-Z]", os.path.basename(included)):
                        what = "the VTK-free core" if layer == "Filters/Core" else "the numpy-only module"
                        problems.append("%s:%d: %s includes %s" % (path, number, what, included))
                        continue
                    # An include names a repository header when a header's
                    # path ends with it; one in the same folder wins, and an
                    # include that one allowed header could satisfy passes.
                    candidates = sorted(index.get(included, ()))
                    local = [c for c in candidates if os.path.dirname(c) == os.path.dirname(path)]
                    reasons = [forbidden(layer, c) for c in (local or candidates)]
                    if reasons and all(reasons):
                        problems.append("%s:%d: %s (%s)" % (path, number, reasons[0], (local or candidates)[0]))
        elif os.path.basename(path) == "CMakeLists.txt" or path.endswith(".cmake"):
            read += 1
            with open(full, encoding="utf-8", errors="replace") as cmake:
                for number, line in enumerate(cmake, 1):
                    if "include_directories" not in line and "INCLUDE_DIRECTORIES" not in line:
                        continue
                    for lower in ("Testing", "Benchmarks"):
                        if layer != lower and re.search(r"(^|[/\"\s])%s(/|\")" % lower, line):
                            problems.append("%s:%d: an include path into %s/ outside it" % (path, number, lower))
    for problem in problems:
        print(problem)
    if problems:
        print("check_layers: %d violation(s) in %d files" % (len(problems), read))
        return 1
    print("check_layers: %d files, no include against the layers" % read)
    return 0


if __name__ == "__main__":
    sys.exit(main())
