#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Regenerates Benchmarks/results/ and the tables of Documentation/Benchmark.md
# (Benchmarks/write-report.py), the benchmark report:
#   auto/      meshseg benchmark with its defaults (summary.md, models.csv,
#              ri_by_category.png, seconds_by_faces.png, segmentations.png)
#   by-model/  the same with --segments by-model: the humans' most common
#              count for each model, cut from the same hierarchy (summary.md,
#              models.csv, ri_by_category.png, segmentations.png)
#   paper/     the paper's literal method, --paper (summary.md, models.csv)
#   remeshed/  with REMESHED_DIR: the defaults on the benchmark's remeshed
#              copies in that folder (made by ../shared/tools/remesh, see
#              Documentation/Benchmark.md): summary.md, models.csv and the
#              contact sheet segmentations.png
# usage (from anywhere): [REMESHED_DIR=DIR] bash Benchmarks/update-results.sh [BUILD_DIR [DATADIR]]
# BUILD_DIR defaults to build/, DATADIR to ../shared/data/psb (both relative to
# the repository root). Renders off screen: runs under xvfb-run when there is
# no display.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
data=${2:-../shared/data/psb}
meshseg="$build/bin/meshseg"
[ -x "$meshseg" ] || { echo "update-results.sh: no $meshseg (build first)" >&2; exit 1; }
[ -f "$data/manifest.tsv" ] || { echo "update-results.sh: no $data/manifest.tsv" >&2; exit 1; }
run() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s '-screen 0 1024x768x24 -noreset' "$@"; fi
}
out=Benchmarks/results
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
run "$meshseg" benchmark "$data" --out "$scratch/auto"
run "$meshseg" benchmark "$data" --out "$scratch/by-model" --segments by-model
run "$meshseg" benchmark "$data" --out "$scratch/paper" --paper
remeshed=${REMESHED_DIR:-}
if [ -n "$remeshed" ]; then
  [ -f "$remeshed/manifest.tsv" ] || { echo "update-results.sh: no $remeshed/manifest.tsv" >&2; exit 1; }
  run "$meshseg" benchmark "$remeshed" --out "$scratch/remeshed"
fi
# A run without the copies keeps the remeshed results it finds.
[ -n "$remeshed" ] || { [ -d "$out/remeshed" ] && cp -r "$out/remeshed" "$scratch/kept-remeshed"; } || true
rm -rf "$out"
mkdir -p "$out/auto" "$out/by-model" "$out/paper"
if [ -n "$remeshed" ]; then
  mkdir -p "$out/remeshed"
  cp "$scratch"/remeshed/{summary.md,models.csv,segmentations.png} "$out/remeshed/"
elif [ -d "$scratch/kept-remeshed" ]; then
  cp -r "$scratch/kept-remeshed" "$out/remeshed"
fi
cp "$scratch"/auto/{summary.md,models.csv,ri_by_category.png,seconds_by_faces.png,segmentations.png} "$out/auto/"
cp "$scratch"/by-model/{summary.md,models.csv,ri_by_category.png,segmentations.png} "$out/by-model/"
cp "$scratch"/paper/{summary.md,models.csv} "$out/paper/"
echo "update-results.sh: wrote $out" >&2
python3 Benchmarks/write-report.py "$out" Documentation/Benchmark.md
