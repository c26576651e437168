# SPDX-License-Identifier: BSD-3-Clause
"""Installs the build into a temporary prefix and uses it from there, as a
user would: C++ projects outside the tree built with find_package(MeshSeg)
and find_package(MeshSegCore), the installed tool, the installed Python
package (the build tree off the paths) and the installed ParaView plugin in
pvbatch (through PV_PLUGIN_PATH and through its plugin configuration file).
Also installs each install component alone (`core`, the Debian package
meshseg-core; `meshseg` and `development`, the package meshseg): together
they hold every file, and no file is in both packages.

usage: test_install.py CMAKE BUILD_DIR SOURCE_DIR TEMP_DIR PYTHON PVBATCH
"""
import json
import os
import shutil
import subprocess
import sys

cmake, build, source, tmp, python, pvbatch = sys.argv[1:7]
failures = []


def check(cond, what):
    print(("ok: " if cond else "FAILED: ") + what)
    if not cond:
        failures.append(what)


def run(args, env=None, cwd=None):
    p = subprocess.run(args, capture_output=True, text=True, env=env, cwd=cwd, timeout=600)
    if p.returncode != 0:
        print("$ " + " ".join(args) + "\n" + p.stdout[-3000:] + p.stderr[-3000:])
    return p


shutil.rmtree(tmp, ignore_errors=True)
os.makedirs(tmp)
prefix = os.path.join(tmp, "prefix")
cup = os.path.join(source, "Data", "cup.off")
# The environment of a user: nothing of the build tree.
env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH", "PV_PLUGIN_PATH")}

p = run([cmake, "--install", build, "--prefix", prefix])
check(p.returncode == 0, "cmake --install into a temporary prefix")
files = [os.path.relpath(os.path.join(d, f), prefix) for d, _, fs in os.walk(prefix) for f in fs]
for wanted in ("bin/meshseg", "lib/libMeshSegFilters.so", "lib/cmake/MeshSeg/MeshSegConfig.cmake",
               "lib/cmake/MeshSeg/MeshSegConfigVersion.cmake", "lib/python3/dist-packages/meshseg/__init__.py",
               "lib/paraview-plugins/MeshSeg/MeshSeg.so", "lib/paraview-plugins/MeshSeg.plugins.xml",
               "include/MeshSeg/vtkMeshSegPointGuidedSegmentation.h", "share/doc/meshseg/LICENSE"):
    check(wanted in files, "installed: " + wanted)
check(not any("TestAbortClicker" in f or "paraview-test-plugins" in f for f in files), "the test plugin is not installed")
for wanted in ("lib/libMeshSegCore.a", "lib/cmake/MeshSegCore/MeshSegCoreConfig.cmake",
               "include/MeshSeg/meshseg/Segmenter.h", "lib/python3/dist-packages/meshseg_core/__init__.py",
               "share/doc/meshseg-core/LICENSE"):
    check(wanted in files, "installed: " + wanted)

# The install components: core (package meshseg-core), meshseg and
# development (package meshseg; CMake/MeshSegPackaging.cmake).
parts = {}
for component in ("core", "meshseg", "development"):
    part = os.path.join(tmp, "component-" + component)
    p = run([cmake, "--install", build, "--prefix", part, "--component", component])
    parts[component] = set(os.path.relpath(os.path.join(d, f), part) for d, _, fs in os.walk(part) for f in fs)
    check(p.returncode == 0 and parts[component], "cmake --install --component %s: %d files" % (component, len(parts[component])))
both = parts["core"] & (parts["meshseg"] | parts["development"])
check(not both, "no file in both packages' components: %s" % sorted(both)[:5])
left = set(files) - parts["core"] - parts["meshseg"] - parts["development"]
check(not left, "the components hold every installed file: missing %s" % sorted(left)[:5])
check(not any("vtk" in f.lower() or "paraview" in f.lower() or f.startswith("bin/") for f in parts["core"]),
      "the core component holds nothing of VTK or ParaView")

# The installed tool, without the build tree's libraries.
p = run([os.path.join(prefix, "bin", "meshseg"), "segment", cup, "--stats"], env=env, cwd=tmp)
tool = json.loads(p.stdout) if p.returncode == 0 else {}
check(tool.get("segments", 0) > 0, "the installed tool segments the cup: %s segments" % tool.get("segments"))

# A C++ project of its own, configured with only the prefix to go on.
consumer = os.path.join(tmp, "consumer")
p = run([cmake, "-S", os.path.join(source, "Testing", "Install", "Consumer"), "-B", consumer, "-G", "Ninja",
         "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_PREFIX_PATH=" + prefix], env=env)
check(p.returncode == 0, "find_package(MeshSeg) configures an outside project")
p = run([cmake, "--build", consumer], env=env) if p.returncode == 0 else p
check(p.returncode == 0, "the outside project builds against MeshSeg::Filters")
if p.returncode == 0:
    p = run([os.path.join(consumer, "segment_mesh"), cup], env=env, cwd=tmp)
    check(p.returncode == 0 and p.stdout.split() == ["faces", "6000", "segments", str(tool.get("segments"))],
          "the outside program segments the cup as the tool does: " + p.stdout.strip())

# The installed core's CMake package, in a project of its own.
consumer = os.path.join(tmp, "core-consumer")
p = run([cmake, "-S", os.path.join(source, "Testing", "Install", "CoreConsumer"), "-B", consumer, "-G", "Ninja",
         "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_PREFIX_PATH=" + prefix], env=env)
check(p.returncode == 0, "find_package(MeshSegCore) configures an outside project")
p = run([cmake, "--build", consumer], env=env) if p.returncode == 0 else p
check(p.returncode == 0, "the outside project builds against MeshSeg::Core")
if p.returncode == 0:
    p = run([os.path.join(consumer, "segment_mesh_core"), cup], env=env, cwd=tmp)
    check(p.returncode == 0 and p.stdout.split()[:3] == ["faces", "6000", "segments"] and int(p.stdout.split()[3]) > 0,
          "the outside core program segments the cup: " + p.stdout.strip())

# The installed Python package, the build tree off the paths.
pyenv = dict(env, PYTHONPATH=os.path.join(prefix, "lib", "python3", "dist-packages"))
code = ("import meshseg, sys; assert not any(p.startswith(%r) for p in sys.path); "
        "r = meshseg.vtkMeshSegOFFReader(); r.SetFileName(%r); s = meshseg.vtkMeshSegPointGuidedSegmentation(); "
        "s.SetInputConnection(r.GetOutputPort()); s.Update(); "
        "print(meshseg.__file__, int(s.GetOutput().GetFieldData().GetArray('NumberOfSegments').GetTuple1(0)))"
        % (os.path.join(os.path.abspath(build), "lib"), cup))
p = run([python, "-c", code], env=pyenv, cwd=tmp)
out = p.stdout.split()
check(p.returncode == 0 and out and out[0].startswith(prefix) and out[-1] == str(tool.get("segments")),
      "the installed Python package imports from the prefix and segments: " + p.stdout.strip())

# The installed plugin in pvbatch: autoloaded from PV_PLUGIN_PATH, and by
# name through its configuration file.
script = os.path.join(tmp, "plugin.py")
with open(script, "w") as f:
    f.write("import sys\nfrom paraview.simple import *\n"
            "if sys.argv[1] == 'config':\n    LoadDistributedPlugin('MeshSeg', remote=False, ns=globals())\n"
            "reader = MeshSegOFFReader(FileName=%r)\nseg = PointGuidedSegmentation(Input=reader)\n"
            "seg.UpdatePipeline()\nprint('segments', int(seg.FieldData['NumberOfSegments'].GetRange()[0]))\n" % cup)
for how, extra in (("path", {"PV_PLUGIN_PATH": os.path.join(prefix, "lib", "paraview-plugins", "MeshSeg")}),
                   ("config", {"PV_PLUGIN_CONFIG_FILE": os.path.join(prefix, "lib", "paraview-plugins", "MeshSeg.plugins.xml")})):
    p = run([pvbatch, "--force-offscreen-rendering", script, how], env=dict(env, **extra), cwd=tmp)
    check(p.returncode == 0 and ("segments %s" % tool.get("segments")) in p.stdout,
          "pvbatch loads the installed plugin (%s) and segments the cup" % how)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
