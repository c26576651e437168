#!/usr/bin/env bash
# Runs the core unit tests (the GoogleTest programs bin/MeshSegCoreTest*)
# under Valgrind's memcheck: invalid reads and writes, uses of uninitialised
# values and definite or indirect leaks fail the run.
#   bash Scripts/memcheck.sh [BUILD_DIR]     (default: build/ in the repo)
# Any build type works; RelWithDebInfo gives file and line in the reports.
# MESHSEG_JOBS (default 2) programs run at once. Valgrind's log and the
# program's output go to BUILD_DIR/Testing/Memcheck/<program>.{log,out}.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
jobs="${MESHSEG_JOBS:-2}"
if ! command -v valgrind > /dev/null; then
  echo "memcheck: SKIPPED: valgrind is not installed (Debian package valgrind)"
  exit 0
fi
if grep -qs "^MESHSEG_ENABLE_SANITIZERS:BOOL=ON" "$build/CMakeCache.txt"; then
  echo "memcheck: $build is a sanitizer build; Valgrind needs a build without them" >&2
  exit 1
fi
shopt -s nullglob
programs=("$build"/bin/MeshSegCoreTest*)
if [ "${#programs[@]}" -eq 0 ]; then
  echo "memcheck: no core test programs in $build/bin (is BUILD_TESTING on?)" >&2
  exit 1
fi
logs="$build/Testing/Memcheck"
mkdir -p "$logs"
# Tests that need the benchmark data skip themselves when it is absent.
export MESHSEG_SHARED_DIR="${MESHSEG_SHARED_DIR:-$root/../shared}"
# Left out: the five cases that loop over benchmark meshes of up to 50k faces
# (exact geodesics, heat against exact, curvature on every mesh, the metrics
# and the benchmark library's means against SegEval's values), the
# pipeline on 1.3 million faces (the coarse proxy's large-mesh case) and
# the benchmark meshes at 16 times their faces (Resolution.*). They take
# seconds to minutes each natively, 10 to 20 times that under Valgrind, and
# run code the other cases run on smaller meshes.
# MESHSEG_MEMCHECK_FILTER='*' runs every case.
filter="${MESHSEG_MEMCHECK_FILTER:--ExactGeodesic.BenchmarkMeshes:HeatGeodesic.BenchmarkMeshesAgainstExactGeodesics:Curvature.PSBMeshNoNaNAndTiming:SegmentationMetrics.MatchesSegEvalOnPSB:BenchmarkLibrary.MatchesTheBenchmarksPerModelMeans:CoarseProxy.MillionFacePipeline:Resolution.*}"

run_one() {
  local program="$1" name start status
  name="$(basename "$program")"
  start=$(date +%s)
  status=0
  valgrind --tool=memcheck --error-exitcode=1 --leak-check=full \
    --errors-for-leak-kinds=definite,indirect --num-callers=30 \
    --log-file="$logs/$name.log" "$program" --gtest_filter="$filter" > "$logs/$name.out" 2>&1 || status=$?
  echo "$status $(($(date +%s) - start))" > "$logs/$name.status"
}

start=$(date +%s)
running=0
for program in "${programs[@]}"; do
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
  run_one "$program" &
  running=$((running + 1))
done
wait

failed=0
for program in "${programs[@]}"; do
  name="$(basename "$program")"
  read -r status seconds < "$logs/$name.status"
  summary="$(grep -h "ERROR SUMMARY" "$logs/$name.log" | sed 's/^==[0-9]*== //')"
  tests="$(grep -h "^\[  PASSED  \]\|^\[  FAILED  \]\|^\[  SKIPPED \]" "$logs/$name.out" | tr '\n' ' ')"
  if [ "$status" -ne 0 ]; then
    failed=$((failed + 1))
    echo "memcheck: FAILED $name (exit $status, ${seconds} s): $summary; $tests"
    echo "  see $logs/$name.log and $logs/$name.out"
  else
    echo "memcheck: ok     $name (${seconds} s): $summary; $tests"
  fi
done
echo "memcheck: ${#programs[@]} programs, $failed failed, $(($(date +%s) - start)) s"
[ "$failed" -eq 0 ]
