#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The Debian packages, end to end: makes both from the build folder (cpack -G
# DEB: meshseg-core and meshseg), checks that each file is in one of them,
# installs meshseg-core alone with apt-get as a user would and checks it
# (nothing of VTK pulled in, meshseg_core from Debian's python3,
# find_package(MeshSegCore) from /usr), then installs meshseg and checks it
# (the tool, the Python package from Debian's python3 and pvpython, the plugin
# in pvbatch through the profile script, find_package(MeshSeg) from /usr),
# and purges both again (files and dpkg's records), whatever happened.
#   bash Scripts/test-package.sh        (after bash Scripts/test.sh; BUILD_DIR as there)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
packages=(meshseg-core meshseg)
for p in "${packages[@]}"; do
  if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    echo "test-package: package $p is installed already; remove it first (apt-get purge ${packages[*]})" >&2
    exit 1
  fi
done

cd "$build"
rm -f meshseg*.deb
cpack -G DEB > cpack.log 2>&1 || { cat cpack.log; exit 1; }
# One package per install component: a rule without a component would make
# a third one (meshseg-unspecified).
made="$(for d in meshseg*.deb; do dpkg-deb -f "$d" Package; done | sort | tr '\n' ' ')"
if [ "$made" != "meshseg meshseg-core " ]; then
  echo "test-package: cpack made the packages $made instead of meshseg-core and meshseg" >&2
  exit 1
fi
core_deb="$(ls "$build"/meshseg-core_*.deb)"
deb="$(ls "$build"/meshseg_*.deb)"
for d in "$core_deb" "$deb"; do
  echo "test-package: built $(basename "$d") ($(dpkg-deb -c "$d" | grep -vc '/$') files): $(dpkg-deb -f "$d" Depends)"
done

work="$(mktemp -d)"
known() { # the packages of ours dpkg has a record of
  local p
  for p in "${packages[@]}"; do
    if dpkg-query -W "$p" > /dev/null 2>&1; then echo "$p"; fi
  done
}
remove() { # (apt-get refuses the whole purge when it knows one name not)
  local installed
  installed="$(known)"
  if [ -n "$installed" ]; then
    # shellcheck disable=SC2086
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get purge -y -q $installed > "$work/remove.log" 2>&1 || cat "$work/remove.log"
  fi
  rm -rf "$work"
}
trap remove EXIT
install_deb() { # install_deb DEB: as a user would, without the recommended packages
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "$1" > "$work/install.log" 2>&1 ||
    { cat "$work/install.log"; exit 1; }
}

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
files() { # files DEB: the files (not the folders) a package holds
  dpkg-deb -c "$1" | awk '{ print $NF }' | grep -v '/$' | sort
}
files "$core_deb" > "$work/core.files"
files "$deb" > "$work/meshseg.files"
check "each file is in one package only" bash -c \
  "! sort '$work/core.files' '$work/meshseg.files' | uniq -d | grep ."
check "meshseg-core holds nothing of VTK or ParaView" bash -c \
  "! grep -Ei 'vtk|paraview|/bin/|libMeshSegFilters' '$work/core.files'"
check "meshseg-core depends on nothing of VTK or ParaView" bash -c \
  "! dpkg-deb -f '$core_deb' Depends | grep -Ei 'vtk|paraview|qt'"
check "meshseg depends on meshseg-core of its version" bash -c \
  "dpkg-deb -f '$deb' Depends | grep -Fq 'meshseg-core (= $(dpkg-deb -f "$deb" Version))'"

# meshseg-core alone.
install_deb "$core_deb"
check "meshseg-core installed alone" bash -c \
  "! dpkg-query -W -f='\${Status}' meshseg 2>/dev/null | grep -q 'install ok installed'"
cat > "$work/core.py" <<PY
import numpy, meshseg_core
assert meshseg_core.__file__.startswith("/usr/lib/python3/dist-packages/meshseg_core/"), meshseg_core.__file__
with open("$cup") as f:
    words = [l.split("#")[0].split() for l in f]
words = [w for l in words for w in l]
assert words[0] == "OFF", words[0]
nv, nf = int(words[1]), int(words[2])
points = numpy.array(words[4:4 + 3 * nv], dtype=float).reshape(nv, 3)
faces = numpy.array(words[4 + 3 * nv:], dtype=numpy.int64).reshape(nf, 4)[:, 1:]
r = meshseg_core.segment(points, faces)
assert r.labels.shape == (nf,) and r.number_of_segments > 0, (r.labels.shape, r.number_of_segments)
import sys
assert not any(m.startswith(("vtk", "paraview")) for m in sys.modules), "VTK loaded"
print("faces", nf, "segments", r.number_of_segments)
PY
check "import meshseg_core in Debian's python3 and segment the cup" /usr/bin/python3 "$work/core.py"
check "find_package(MeshSegCore) from /usr" bash -c \
  "cmake -S '$root/Testing/Install/CoreConsumer' -B '$work/core-consumer' -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null &&
   cmake --build '$work/core-consumer' > /dev/null && '$work/core-consumer/segment_mesh_core' '$cup' | grep -q '^faces 6000 segments [1-9]'"

# Then meshseg over it.
install_deb "$deb"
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
  [ -d /usr/lib/python3/dist-packages/meshseg_core ] || [ -e /usr/lib/libMeshSegCore.a ] ||
  [ -d /usr/include/MeshSeg ] || [ -d /usr/lib/cmake/MeshSegCore ] ||
  [ -e /etc/profile.d/meshseg-paraview.sh ] || [ -n "$(known)" ]; then
  echo "FAILED: apt-get purge left files or dpkg's records behind"
  failures=$((failures + 1))
else
  echo "ok: apt-get purge ${packages[*]} removes every file"
fi
if [ "$failures" -ne 0 ]; then
  echo "test-package: $failures check(s) failed"
  exit 1
fi
echo "test-package: all checks passed"
