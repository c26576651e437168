#!/usr/bin/env bash
# The Debian package, end to end: makes it from the build folder (cpack -G
# DEB), installs it with apt-get as a user would, checks what was installed
# (the tool, the Python package from Debian's python3 and pvpython, the plugin
# in pvbatch through the profile script, find_package(MeshSeg) from /usr)
# and purges the package again (files and dpkg's record), whatever happened.
#   bash Scripts/test-package.sh        (after bash Scripts/test.sh; BUILD_DIR as there)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
if dpkg-query -W -f='${Status}' meshseg 2>/dev/null | grep -q "install ok installed"; then
  echo "test-package: a meshseg package is installed already; remove it first (apt-get remove meshseg)" >&2
  exit 1
fi

cd "$build"
rm -f meshseg_*.deb
cpack -G DEB > cpack.log 2>&1 || { cat cpack.log; exit 1; }
deb="$(ls "$build"/meshseg_*.deb)"
echo "test-package: built $(basename "$deb"): $(dpkg-deb -f "$deb" Depends)"

work="$(mktemp -d)"
remove() {
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get purge -y -q meshseg > "$work/remove.log" 2>&1 || cat "$work/remove.log"
  rm -rf "$work"
}
trap remove EXIT
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "$deb" > "$work/install.log" 2>&1 ||
  { cat "$work/install.log"; exit 1; }

failures=0
check() { # check WHAT COMMAND...: runs COMMAND in a user's clean environment
  local what="$1"
  shift
  if (cd "$work" && env -i HOME="$work" PATH=/usr/bin:/bin "$@") > "$work/out.log" 2>&1; then
    echo "ok: $what"
  else
    echo "FAILED: $what"
    sed 's/^/  | /' "$work/out.log" | tail -20
    failures=$((failures + 1))
  fi
}
cup="$root/Data/cup.off"
check "meshseg --version from /usr/bin" bash -c 'meshseg --version | grep -q "^meshseg "'
check "meshseg segment on the cup" bash -c "meshseg segment '$cup' --stats | grep -q '\"segments\": [1-9]'"
check "import meshseg in Debian's python3" /usr/bin/python3 -c \
  "import meshseg; assert meshseg.__file__.startswith('/usr/lib/python3/dist-packages/meshseg'), meshseg.__file__"
check "import meshseg in pvpython" pvpython -c "import meshseg; meshseg.vtkMeshSegPointGuidedSegmentation()"
cat > "$work/plugin.py" <<PY
from paraview.simple import *
seg = PointGuidedSegmentation(Input=MeshSegOFFReader(FileName="$cup"))
seg.UpdatePipeline()
assert int(seg.FieldData['NumberOfSegments'].GetRange()[0]) > 0
PY
check "the plugin in pvbatch, named by the profile script" bash -c \
  ". /etc/profile.d/meshseg-paraview.sh && pvbatch --force-offscreen-rendering '$work/plugin.py'"
check "find_package(MeshSeg) from /usr" bash -c \
  "cmake -S '$root/Testing/Install/Consumer' -B '$work/consumer' -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null &&
   cmake --build '$work/consumer' > /dev/null && '$work/consumer/segment_mesh' '$cup' | grep -q '^faces 6000 segments [1-9]'"

trap - EXIT
remove
if [ -e /usr/bin/meshseg ] || [ -d /usr/lib/python3/dist-packages/meshseg ] ||
  [ -e /etc/profile.d/meshseg-paraview.sh ] || dpkg-query -W meshseg > /dev/null 2>&1; then
  echo "FAILED: apt-get purge left files or dpkg's record behind"
  failures=$((failures + 1))
else
  echo "ok: apt-get purge meshseg removes every file"
fi
if [ "$failures" -ne 0 ]; then
  echo "test-package: $failures check(s) failed"
  exit 1
fi
echo "test-package: all checks passed"
