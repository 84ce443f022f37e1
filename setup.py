"""Builds the `rtplan` extension module from the sources (the same files CMake compiles)."""
import glob

from pybind11.setup_helpers import ParallelCompile, Pybind11Extension
from setuptools import setup

ParallelCompile("NPY_NUM_BUILD_JOBS", default=0).install()



def host_sources():
    """The sources of CMake's rtplan_host library, read from host/CMakeLists.txt (one list)."""
    text = open("host/CMakeLists.txt", encoding="utf-8").read()
    start = text.index("add_library(rtplan_host STATIC")
    body = text[start:text.index(")", start)]
    return [tok for tok in body.split() if tok.endswith(".cpp")]


HOST = host_sources()
sources = (["python/rtplan_module.cpp"] + sorted(glob.glob("core/src/*.cpp")) + ["scene/src/default_scene.cpp"]
           + ["host/" + f for f in HOST])

setup(
    ext_modules=[
        Pybind11Extension(
            "rtplan",
            sources,
            include_dirs=["core/include", "scene/include", "host"],
            libraries=["pugixml", "yaml-cpp"],
            cxx_std=20,
            # The core's arithmetic rules: results equal the CLI's bit for bit.
            extra_compile_args=["-ffp-contract=off", "-fno-fast-math", "-fno-math-errno", "-O2"],
        )
    ],
    options={"build": {"build_base": "build/setuptools"}},
)
