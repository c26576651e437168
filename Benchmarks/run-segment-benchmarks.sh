#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Times `meshseg segment` (defaults, file read to labels written) on benchmark
# mesh 281 Loop-subdivided once (~202k faces) and twice (~809k faces): wall
# seconds and peak memory per run (GNU time), the --stats stage seconds, and
# the median over the runs. Each size is also run with --threads 1 in the same
# command, as the baseline the automatic thread count is compared with.
#   Benchmarks/run-segment-benchmarks.sh [--large] [BUILD_DIR [DATADIR [RUNS]]]
# BUILD_DIR defaults to build/, DATADIR to ../shared/data/psb, RUNS to 3.
# --large runs instead the large case alone: benchmark mesh 102 (31,456
# faces) Loop-subdivided three times, 2,013,184 faces (minutes per run and
# about 4 GB of memory; RUNS defaults to 1 there).
set -euo pipefail
cd "$(dirname "$0")/.."
cases=("281 1" "281 2")
default_runs=3
if [ "${1:-}" = "--large" ]; then
  cases=("102 3")
  default_runs=1
  shift
fi
build=${1:-build}
data=${2:-../shared/data/psb}
runs=${3:-$default_runs}
meshseg="$build/bin/meshseg"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for c in "${cases[@]}"; do
  read -r model levels <<< "$c"
  PYTHONPATH= /usr/bin/python3 - "$data/off/$model.off" "$levels" "$scratch/$model-loop$levels.vtp" <<'PY'
import sys
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
src, levels, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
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
loop = vtkLoopSubdivisionFilter(); loop.SetInputData(mesh); loop.SetNumberOfSubdivisions(levels); loop.Update()
w = vtkXMLPolyDataWriter(); w.SetInputData(loop.GetOutput()); w.SetDataModeToBinary()
w.SetFileName(out); w.Write()
print("%s Loop-subdivided %d time(s): %d faces" % (src.split("/")[-1], levels, loop.GetOutput().GetNumberOfCells()))
PY
done
for c in "${cases[@]}"; do
  read -r model levels <<< "$c"
  mesh="$scratch/$model-loop$levels.vtp"
  for threads in 0 1; do
    walls=()
    for ((r = 0; r < runs; ++r)); do
      /usr/bin/time -f "%e %M" -o "$scratch/time" "$meshseg" segment "$mesh" --threads "$threads" \
        --labels "$scratch/labels.seg" --stats > "$scratch/stats.json"
      read -r wall kb < "$scratch/time"
      walls+=("$wall")
      echo "$model x$levels threads=$threads run $r: ${wall} s wall, $((kb / 1024)) MB peak; $(cat "$scratch/stats.json")"
    done
    median=$(printf '%s\n' "${walls[@]}" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')
    echo "$model x$levels threads=$threads: median ${median} s over $runs runs"
  done
done
