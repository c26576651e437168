#!/usr/bin/env bash
# The core-only build from scratch, with VTK and ParaView made unfindable, so
# that a VTK include or link cannot creep into the core or into meshseg_core:
# configures a fresh BUILD_DIR (default build-core/), builds the core, its
# tests and the Python module, runs their tests, then installs the module
# with pip from the checkout into a virtual environment and checks it there.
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
if [ "$(cd "$build" && ctest -N -L core-python | grep -c 'Test #')" -eq 0 ]; then
  echo "test-core: no meshseg_core test: is pybind11 installed (Scripts/setup-debian.sh)?" >&2
  exit 1
fi

# pip from the checkout, offline, into a virtual environment that sees
# Debian's numpy; then the installed module alone (TestCoreIsolation.py).
venv="$build/venv"
/usr/bin/python3 -m venv --system-site-packages "$venv"
MESHSEG_JOBS="$jobs" "$venv/bin/python" -m pip install --no-build-isolation --no-index -q "$root"
site="$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["platlib"])')"
"$venv/bin/python" "$root/Testing/CorePython/TestCoreIsolation.py" "$site"
echo "test-core: passed"
