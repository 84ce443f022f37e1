"""Builds the `rtplan` extension module with the project's own CMake build: the same target
(rtplan_python, python/CMakeLists.txt), the same sources and flags as `make build` (the
release preset's configuration), so `pip install .` and `make build` compile the same code
the same way. Debian 12 has no scikit-build; this build step runs CMake itself."""
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def cmake_version():
    """The one version number: project(rtplan VERSION x.y.z) in CMakeLists.txt."""
    text = open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8").read()
    return re.search(r"project\(rtplan VERSION ([0-9]+)\.([0-9]+)\.([0-9]+)", text).groups()


class CMakeBuild(build_ext):
    """Configures with the release preset into the build folder, builds rtplan_python only,
    and copies the extension to where setuptools expects it."""

    def build_extension(self, ext):
        build = os.path.abspath(os.path.join(self.build_temp, "cmake"))
        configure = ["cmake", "--preset", "release", "-S", ROOT, "-B", build, f"-DPython3_EXECUTABLE={sys.executable}",
                     "-DRTPLAN_BUILD_TESTS=OFF", "-DRTPLAN_INSTALL=OFF", "-DRTPLAN_DDS=OFF"]
        subprocess.run(configure, cwd=ROOT, check=True)
        jobs = str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", build, "--target", "rtplan_python", "-j", jobs], cwd=ROOT, check=True)
        folder = os.path.join(build, "python", "rtplan")
        built = [f for f in os.listdir(folder) if f.startswith("_rtplan") and f.endswith(".so")]
        if len(built) != 1:
            raise RuntimeError(f"CMake built {built} in {folder}, expected one rtplan._rtplan module")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(folder, built[0]), target)


setup(
    version=".".join(cmake_version()),
    ext_modules=[Extension("rtplan._rtplan", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build/setuptools"}},
)
