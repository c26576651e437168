# SPDX-License-Identifier: BSD-3-Clause
"""Builds the extension meshseg_core._core with the project's own core-only
CMake build (cmake -DMESHSEG_CORE_ONLY=ON, VTK not searched), so that pip
compiles it exactly as CTest's build does; the metadata is in pyproject.toml.
The version comes from CMakeLists.txt's project(MeshSeg VERSION ...)."""
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as cmake:
        match = re.search(r"project\(MeshSeg VERSION ([0-9.]+)", cmake.read())
    if not match:
        raise RuntimeError("no project(MeshSeg VERSION ...) in CMakeLists.txt")
    return match.group(1)


class CMakeBuild(build_ext):
    """Configures the core-only build in build_temp, builds the module's
    target and puts the library where setuptools expects the extension."""

    def build_extension(self, ext):
        build = os.path.abspath(os.path.join(self.build_temp, "cmake"))
        configure = ["cmake", "-S", ROOT, "-B", build, "--no-warn-unused-cli",
                     "-DCMAKE_BUILD_TYPE=Release", "-DMESHSEG_CORE_ONLY=ON", "-DBUILD_TESTING=OFF",
                     "-DCMAKE_DISABLE_FIND_PACKAGE_VTK=ON", "-DCMAKE_DISABLE_FIND_PACKAGE_ParaView=ON",
                     "-DPython3_EXECUTABLE=" + sys.executable]
        if shutil.which("ninja"):
            configure += ["-G", "Ninja"]
        subprocess.run(configure, check=True)
        jobs = os.environ.get("MESHSEG_JOBS", "2")
        subprocess.run(["cmake", "--build", build, "-j", jobs, "--target", "meshseg_core_python"], check=True)
        built = os.path.join(build, "lib", "python3", "core-packages", "meshseg_core")
        library = [name for name in os.listdir(built) if name.startswith("_core") and name.endswith(".so")]
        if len(library) != 1:
            raise RuntimeError("the CMake build made no single _core module in %s: %s" % (built, library))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(built, library[0]), target)


setup(version=project_version(),
      ext_modules=[Extension("meshseg_core._core", sources=[])],
      cmdclass={"build_ext": CMakeBuild})
