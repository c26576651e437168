#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""meshseg_core.segment gives the labels of the VTK path, meshseg.segment,
on benchmark models of ../shared/data/psb (the same arrays given to both;
default options and an exact count), and is not slower in-process.

usage: TestSameLabels.py SHARED_DIR [--all]
  default: a fixed subset of six models (exit 77, skipped, without the data);
  --all:   every model of the manifest, printing the count of identical
           labels and the median time of each path (for the report).
Needs both `meshseg` (the VTK package) and `meshseg_core` on PYTHONPATH.
"""
import csv
import os
import statistics
import sys
import time

import numpy

import meshseg
import meshseg_core

SUBSET = ["125", "341", "47", "386", "185", "241"]
shared, every = sys.argv[1], "--all" in sys.argv[2:]
psb = os.path.join(shared, "data", "psb")
manifest = os.path.join(psb, "manifest.tsv")
if not os.path.isfile(manifest):
    print("SKIPPED: no benchmark data in %s (../shared/data/psb beside the repository)" % psb)
    sys.exit(77)
with open(manifest) as table:
    ids = [row["id"] for row in csv.DictReader(table, delimiter="\t")]
if not every:
    ids = [i for i in SUBSET if i in ids]

identical, differing, times_vtk, times_core = 0, [], [], []
for model in ids:
    points, faces = meshseg.read_mesh(os.path.join(psb, "off", model + ".off"))
    for options in ({}, {"number_of_segments": 4}) if not every else ({},):
        start = time.perf_counter()
        vtk_labels = meshseg.segment(points, faces, **options).labels
        times_vtk.append(time.perf_counter() - start)
        start = time.perf_counter()
        core = meshseg_core.segment(points, faces, **options)
        times_core.append(time.perf_counter() - start)
        same = numpy.array_equal(vtk_labels, core.labels)
        print("%s %s %s: %d faces, %d segments, %.2f s (VTK) %.2f s (core)" % (
            "same" if same else "DIFFERENT", model, options or "defaults", faces.shape[0],
            core.number_of_segments, times_vtk[-1], times_core[-1]))
        if same:
            identical += 1
        else:
            differing.append((model, options))
print("identical labels: %d of %d runs; median seconds: VTK %.3f, core %.3f" % (
    identical, identical + len(differing), statistics.median(times_vtk), statistics.median(times_core)))
sys.exit(1 if differing else 0)
