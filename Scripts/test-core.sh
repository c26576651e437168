#!/usr/bin/env bash
# The core-only build from scratch, with VTK and ParaView made unfindable, so
# that a VTK include or link cannot creep into the core or into meshseg_core:
# configures a fresh BUILD_DIR (default build-core/), builds the core and its
# tests and runs them.
#   bash Scripts/test-core.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build-core}"
jobs="${MESHSEG_JOBS:-2}"
rm -rf "$build"
cmake -S "$root" -B "$build" -G Ninja --no-warn-unused-cli \
  -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-Release}" \
  -DMESHSEG_CORE_ONLY=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_VTK=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_ParaView=ON \
  -DPython3_EXECUTABLE=/usr/bin/python3 \
  "$@"
if grep -Eq '^(VTK|ParaView)_DIR:PATH=/' "$build/CMakeCache.txt"; then
  echo "test-core: the core-only build found VTK or ParaView" >&2
  exit 1
fi
cmake --build "$build" -j "$jobs"
(cd "$build" && ctest -j "$jobs" --output-on-failure)
echo "test-core: passed"
