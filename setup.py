"""Builds the `rtplan` extension module from the sources (the same files CMake compiles)."""
import glob
import os
import re

from pybind11.setup_helpers import ParallelCompile, Pybind11Extension
from setuptools import setup

ParallelCompile("NPY_NUM_BUILD_JOBS", default=0).install()



def host_sources():
    """The sources of CMake's rtplan_host library, read from host/CMakeLists.txt (one list)."""
    text = open("host/CMakeLists.txt", encoding="utf-8").read()
    start = text.index("add_library(rtplan_host STATIC")
    body = text[start:text.index(")", start)]
    return [tok for tok in body.split() if tok.endswith(".cpp")]


def cmake_version():
    """The one version number: project(rtplan VERSION x.y.z) in CMakeLists.txt."""
    text = open("CMakeLists.txt", encoding="utf-8").read()
    return re.search(r"project\(rtplan VERSION ([0-9]+)\.([0-9]+)\.([0-9]+)", text).groups()


def generated_include():
    """rtplan/version.hpp as CMake writes it (cmake/version.hpp.in), under build/setuptools."""
    major, minor, patch = cmake_version()
    text = open("cmake/version.hpp.in", encoding="utf-8").read()
    for key, value in {"PROJECT_VERSION": f"{major}.{minor}.{patch}", "PROJECT_VERSION_MAJOR": major,
                       "PROJECT_VERSION_MINOR": minor, "PROJECT_VERSION_PATCH": patch}.items():
        text = text.replace(f"@{key}@", value)
    out = os.path.join("build", "setuptools", "generated", "include")
    os.makedirs(os.path.join(out, "rtplan"), exist_ok=True)
    with open(os.path.join(out, "rtplan", "version.hpp"), "w", encoding="utf-8") as f:
        f.write(text)
    return out


HOST = host_sources()
sources = (["python/rtplan_module.cpp"] + sorted(glob.glob("core/src/*.cpp")) + ["scene/src/default_scene.cpp"]
           + ["host/" + f for f in HOST])

setup(
    version=".".join(cmake_version()),
    ext_modules=[
        Pybind11Extension(
            "rtplan",
            sources,
            include_dirs=["core/include", generated_include(), "scene/include", "host"],
            libraries=["pugixml", "yaml-cpp"],
            cxx_std=20,
            # The core's arithmetic rules: results equal the CLI's bit for bit.
            extra_compile_args=["-ffp-contract=off", "-fno-fast-math", "-fno-math-errno", "-O2"],
        )
    ],
    options={"build": {"build_base": "build/setuptools"}},
)
