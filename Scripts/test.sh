#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the test results: installs the
# packages, configures, builds and runs every test (CTest) under Xvfb.
#   bash Scripts/test.sh              normal build in build/
#   bash Scripts/test.sh --sanitize   AddressSanitizer + UBSan build in build-asan/
#   bash Scripts/test.sh --memcheck   the core unit tests of the normal build
#                                     under Valgrind (Scripts/memcheck.sh)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/Scripts/setup-debian.sh"

cmake_args=()
if [ "${1:-}" = "--sanitize" ]; then
  export BUILD_DIR="${BUILD_DIR:-$root/build-asan}"
  export CMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-RelWithDebInfo}"
  cmake_args+=(-DMESHSEG_ENABLE_SANITIZERS=ON -DMESHSEG_BUILD_BENCHMARKS=OFF)
  shift
fi
memcheck=0
if [ "${1:-}" = "--memcheck" ]; then
  memcheck=1
  shift
fi
build="${BUILD_DIR:-$root/build}"
bash "$root/Scripts/build.sh" "${cmake_args[@]}"
if [ "$memcheck" -eq 1 ]; then
  exec bash "$root/Scripts/memcheck.sh" "$build"
fi

# Both VTKs on Debian are built for X only: render tests need a display.
# --timeout: a test without its own TIMEOUT is stopped after 15 minutes
# (a hang fails instead of blocking CI).
cd "$build"
xvfb-run -a -s '-screen 0 1024x768x24 -noreset' \
  ctest --output-on-failure --timeout 900 -j "${MESHSEG_JOBS:-2}" "$@"
