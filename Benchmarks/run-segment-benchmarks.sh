#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Times `meshseg segment` (defaults, file read to labels written) on
# Loop-subdivided benchmark meshes: 281 once (202,168 faces) and twice
# (808,672), 102 three times (2,013,184); with --large also 102 four times
# (8,052,736; about 3 GB to make it). For each run: wall seconds and peak
# memory of the whole process (GNU time), and from --stats the seconds and
# peak memory of each stage and the longest wait between progress reports
# (how long an abort can take). For each size the medians over the runs.
#   Benchmarks/run-segment-benchmarks.sh [--large] [--baseline] [BUILD_DIR [DATADIR [RUNS [OUT]]]]
# BUILD_DIR defaults to build/, DATADIR to ../shared/data/psb, RUNS to 3
# (1 for the 8M mesh), OUT to BUILD_DIR/segment-benchmarks: OUT/runs.csv
# (one row per run and stage) and OUT/stage-seconds.png, seconds against
# faces per stage on log-log axes.
# --baseline also runs each size with the average geodesic distance at full
# resolution (--proxy-faces 0), alternated with the default runs (A B A B),
# as the baseline the coarse proxy is measured against (minutes at 2M faces).
set -euo pipefail
cd "$(dirname "$0")/.."
cases=("281 1" "281 2" "102 3")
large=0
baseline=0
while [ $# -gt 0 ]; do
  case "$1" in
    --large) large=1; cases+=("102 4"); shift ;;
    --baseline) baseline=1; shift ;;
    *) break ;;
  esac
done
build=${1:-build}
data=${2:-../shared/data/psb}
runs=${3:-3}
out=${4:-$build/segment-benchmarks}
meshseg="$build/bin/meshseg"
mkdir -p "$out"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
csv="$out/runs.csv"
echo "faces,variant,run,stage,seconds,peak_mb" > "$csv"
for c in "${cases[@]}"; do
  read -r model levels <<< "$c"
  mesh="$scratch/$model-loop$levels.vtp"
  PYTHONPATH= /usr/bin/python3 - "$data/off/$model.off" "$levels" "$mesh" <<'PY'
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
  variants=(default)
  # (No full-resolution baseline at 8M faces: its factorisations alone would
  # take many minutes and gigabytes.)
  if [ "$baseline" = 1 ] && [ "$levels" != 4 ]; then
    variants+=(full-resolution)
  fi
  n=$runs
  if [ "$levels" = 4 ] && [ $# -lt 3 ]; then
    n=1
  fi
  for ((r = 0; r < n; ++r)); do
    for variant in "${variants[@]}"; do
      extra=()
      if [ "$variant" = full-resolution ]; then
        extra=(--proxy-faces 0)
      fi
      /usr/bin/time -f "%e %M" -o "$scratch/time" "$meshseg" segment "$mesh" "${extra[@]}" --quiet \
        --labels "$scratch/labels.seg" --stats > "$scratch/stats.json"
      read -r wall kb < "$scratch/time"
      echo "$model x$levels $variant run $r: ${wall} s wall, $((kb / 1024)) MB peak; $(cat "$scratch/stats.json")"
      /usr/bin/python3 - "$scratch/stats.json" "$variant" "$r" "$wall" "$kb" >> "$csv" <<'PY'
import json, sys
stats, variant, run, wall, kb = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), int(sys.argv[5])
s = json.load(open(stats))
peaks = s["peak_mb"]
for stage, seconds in s["seconds"].items():
    if stage != "total":
        print("%d,%s,%s,%s,%g,%s" % (s["faces"], variant, run, stage, seconds, peaks.get(stage, "")))
print("%d,%s,%s,whole process,%g,%d" % (s["faces"], variant, run, wall, kb // 1024))
print("%d,%s,%s,longest progress gap,%g," % (s["faces"], variant, run, s["longest_progress_gap"]["seconds"]))
PY
    done
  done
done
# Medians per size, variant and stage, and the chart (rendered offscreen;
# without a display, in a virtual one).
plot=(/usr/bin/python3)
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run > /dev/null; then
  plot=(xvfb-run -a /usr/bin/python3)
fi
PYTHONPATH= "${plot[@]}" - "$csv" "$out/stage-seconds.png" <<'PY'
import csv, statistics, sys
from collections import defaultdict
rows = list(csv.DictReader(open(sys.argv[1])))
seconds, peaks = defaultdict(list), defaultdict(list)
for r in rows:
    key = (int(r["faces"]), r["variant"], r["stage"])
    seconds[key].append(float(r["seconds"]))
    if r["peak_mb"]:
        peaks[key].append(float(r["peak_mb"]))
stages = []
for r in rows:
    if r["stage"] not in stages:
        stages.append(r["stage"])
print("\nmedians (seconds / peak MB) per stage:")
print("| faces | variant | " + " | ".join(stages) + " |")
print("|---|---|" + "---|" * len(stages))
for faces, variant in sorted({(k[0], k[1]) for k in seconds}):
    cells = []
    for st in stages:
        s = seconds.get((faces, variant, st))
        p = peaks.get((faces, variant, st))
        cells.append("–" if not s else "%.3g s" % statistics.median(s) + (" / %d MB" % statistics.median(p) if p else ""))
    print("| %d | %s | %s |" % (faces, variant, " | ".join(cells)))
try:
    from vtkmodules.vtkChartsCore import vtkAxis, vtkChart, vtkChartXY
    from vtkmodules.vtkCommonCore import vtkFloatArray
    from vtkmodules.vtkCommonDataModel import vtkTable
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingContext2D import vtkContextScene
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    from vtkmodules.vtkViewsContext2D import vtkContextView
    import vtkmodules.vtkRenderingContextOpenGL2, vtkmodules.vtkRenderingOpenGL2  # noqa: F401
except ImportError as e:
    sys.exit("no chart: %s" % e)
plotted = [st for st in stages if st not in ("longest progress gap",)]
view = vtkContextView()
view.GetRenderWindow().SetSize(900, 600)
view.GetRenderWindow().SetOffScreenRendering(1)
chart = vtkChartXY()
view.GetScene().AddItem(chart)
chart.SetShowLegend(True)
chart.SetTitle("meshseg segment: seconds per stage (defaults, medians)")
palette = [(31, 119, 180), (255, 127, 14), (44, 160, 44), (214, 39, 40), (148, 103, 189),
           (140, 86, 75), (227, 119, 194), (127, 127, 127), (188, 189, 34), (23, 190, 207)]
for i, st in enumerate(plotted):
    pts = sorted((f, statistics.median(v)) for (f, var, s), v in seconds.items() if s == st and var == "default")
    pts = [(f, max(v, 1e-3)) for f, v in pts]
    if len(pts) < 2:
        continue
    table = vtkTable()
    x, y = vtkFloatArray(), vtkFloatArray()
    x.SetName("faces"); y.SetName(st)
    for f, v in pts:
        x.InsertNextValue(f); y.InsertNextValue(v)
    table.AddColumn(x); table.AddColumn(y)
    line = chart.AddPlot(vtkChart.LINE)
    line.SetInputData(table, 0, 1)
    line.SetColor(*palette[i % len(palette)], 255)
    line.SetWidth(2.0)
for side, title in ((vtkAxis.BOTTOM, "faces"), (vtkAxis.LEFT, "seconds")):
    axis = chart.GetAxis(side)
    axis.SetLogScale(True)
    axis.SetTitle(title)
# One tick per mesh size (a log axis takes its custom ticks in log10 units).
import math
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkStringArray
from vtkmodules.vtkChartsCore import vtkChartLegend
ticks, names = vtkDoubleArray(), vtkStringArray()
for f in sorted({k[0] for k in seconds}):
    ticks.InsertNextValue(math.log10(f))
    names.InsertNextValue("%.3gM" % (f / 1e6) if f >= 1e6 else "%dk" % round(f / 1e3))
chart.GetAxis(vtkAxis.BOTTOM).SetCustomTickPositions(ticks, names)
chart.GetLegend().SetHorizontalAlignment(vtkChartLegend.LEFT)
chart.GetLegend().SetVerticalAlignment(vtkChartLegend.TOP)
view.GetRenderWindow().Render()
grab = vtkWindowToImageFilter()
grab.SetInput(view.GetRenderWindow())
grab.Update()
png = vtkPNGWriter()
png.SetFileName(sys.argv[2])
png.SetInputConnection(grab.GetOutputPort())
png.Write()
print("chart: %s" % sys.argv[2])
PY
echo "runs: $csv"
