#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Times `meshseg segment` (defaults, file read to labels written) on benchmark
# mesh 281 Loop-subdivided once (~202k faces) and twice (~809k faces): wall
# seconds and peak memory per run (GNU time), the --stats stage seconds, and
# the median over the runs. Each size is also run with --threads 1 in the same
# command, as the baseline the automatic thread count is compared with.
#   Benchmarks/run-segment-benchmarks.sh [BUILD_DIR [DATADIR [RUNS]]]
# BUILD_DIR defaults to build/, DATADIR to ../shared/data/psb, RUNS to 3.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
data=${2:-../shared/data/psb}
runs=${3:-3}
meshseg="$build/bin/meshseg"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
PYTHONPATH= /usr/bin/python3 - "$data/off/281.off" "$scratch" <<'PY'
import sys
from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
src, out = sys.argv[1], sys.argv[2]
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
with open(src) as f:
    words = [w for line in f for w in line.split("#")[0].split()]
nv, nf = int(words[1]), int(words[2])
pts = vtkPoints()
for i in range(nv):
    pts.InsertNextPoint(*(float(x) for x in words[4 + 3 * i:7 + 3 * i]))
cells = vtkCellArray()
k = 4 + 3 * nv
for _ in range(nf):
    n = int(words[k]); cells.InsertNextCell(n, [int(x) for x in words[k + 1:k + 1 + n]]); k += 1 + n
mesh = vtkPolyData(); mesh.SetPoints(pts); mesh.SetPolys(cells)
for levels in (1, 2):
    loop = vtkLoopSubdivisionFilter(); loop.SetInputData(mesh); loop.SetNumberOfSubdivisions(levels); loop.Update()
    w = vtkXMLPolyDataWriter(); w.SetInputData(loop.GetOutput()); w.SetDataModeToBinary()
    w.SetFileName("%s/281-loop%d.vtp" % (out, levels)); w.Write()
    print("281 Loop-subdivided %d time(s): %d faces" % (levels, loop.GetOutput().GetNumberOfCells()))
PY
for levels in 1 2; do
  mesh="$scratch/281-loop$levels.vtp"
  for threads in 0 1; do
    walls=()
    for ((r = 0; r < runs; ++r)); do
      /usr/bin/time -f "%e %M" -o "$scratch/time" "$meshseg" segment "$mesh" --threads "$threads" \
        --labels "$scratch/labels.seg" --stats > "$scratch/stats.json"
      read -r wall kb < "$scratch/time"
      walls+=("$wall")
      echo "281 x$levels threads=$threads run $r: ${wall} s wall, $((kb / 1024)) MB peak; $(cat "$scratch/stats.json")"
    done
    median=$(printf '%s\n' "${walls[@]}" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')
    echo "281 x$levels threads=$threads: median ${median} s over $runs runs"
  done
done
