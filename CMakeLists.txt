cmake_minimum_required(VERSION 3.22)
project(rtplan VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Built as its own project everything is on; vendored (add_subdirectory, FetchContent) the
# tests, the Python module and the install rules are off unless asked for.
option(RTPLAN_BUILD_HOST "Build the host side (CLI, config, plots)" ON)
option(RTPLAN_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(RTPLAN_INSTALL "Install rules and packaging (cmake --install, cpack)" ${PROJECT_IS_TOP_LEVEL})
option(RTPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RTPLAN_FUZZ "Also build the libFuzzer targets (clang; coverage instrumentation everywhere)" OFF)
option(RTPLAN_BUILD_PYTHON "Build the Python module (pybind11)" ${PROJECT_IS_TOP_LEVEL})
# Not in sanitizer builds: an ASan-instrumented module cannot load into an uninstrumented
# Python (the ASan runtime must come first).
if(RTPLAN_SANITIZE OR RTPLAN_FUZZ)
  set(RTPLAN_BUILD_PYTHON OFF)
endif()
if(RTPLAN_BUILD_PYTHON AND RTPLAN_BUILD_HOST AND NOT CMAKE_CROSSCOMPILING)
  # The libraries end up in a shared Python module.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# Warnings live on an interface target that every rtplan target links.
add_library(rtplan_warnings INTERFACE)
add_library(rtplan::warnings ALIAS rtplan_warnings)
target_compile_options(rtplan_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wdouble-promotion)
# The project's own code builds without a warning: `make` turns them into errors (issue 44),
# so a new one fails the build and CI. Third-party headers are included as system headers
# and stay out of it; a plain `cmake` build (a consumer's, a newer compiler) only warns.
option(RTPLAN_WERROR "Treat warnings in rtplan's own code as errors" OFF)
if(RTPLAN_WERROR)
  target_compile_options(rtplan_warnings INTERFACE -Werror)
endif()

# x86-64: the build targets the baseline ISA, so a binary runs on any x86-64 CPU, and the
# hot kernels get an AVX2 clone chosen at start-up (core/private/rtplan/dispatch.hpp):
# DISPATCH, the default. ON builds everything for x86-64-v3 (AVX2; such a binary dies with
# SIGILL on a CPU without it), OFF the baseline alone. Results are bit-identical in all
# three: the kernels use only + - * / sqrt and comparisons, and FMA is never used.
set(RTPLAN_X86_64_V3 DISPATCH CACHE STRING "x86-64 code: DISPATCH (baseline + AVX2 kernels chosen at run time), ON (x86-64-v3 only), OFF (baseline only)")
set_property(CACHE RTPLAN_X86_64_V3 PROPERTY STRINGS DISPATCH ON OFF)
set(RTPLAN_DISPATCH OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT CMAKE_CROSSCOMPILING)
  if(RTPLAN_X86_64_V3 STREQUAL "DISPATCH" OR RTPLAN_X86_64_V3 STREQUAL "AUTO")  # AUTO: the old default
    # ifunc needs glibc's loader; the sanitizers and libFuzzer get the baseline alone.
    if(NOT RTPLAN_SANITIZE AND NOT RTPLAN_FUZZ)
      set(RTPLAN_DISPATCH ON)
    endif()
  elseif(RTPLAN_X86_64_V3)
    set(rtplan_use_v3 ON)
  endif()
endif()
if(rtplan_use_v3)
  message(STATUS "rtplan: building for x86-64-v3 (AVX2): the binaries need a CPU with it")
  # -mno-fma: rtplan never wants fused multiply-add (results must equal the baseline and the
  # Arm build bit for bit), and -ffp-contract=off alone is not enough: GCC 12's SLP
  # vectorizer emitted vfmsubadd132pd for QuinticPolynomial::to_rest at -O3 (found by the
  # embedded host/target comparison).
  add_compile_options(-march=x86-64-v3 -mno-fma)
elseif(RTPLAN_DISPATCH)
  message(STATUS "rtplan: building for the baseline ISA, hot kernels with an AVX2 clone chosen at run time")
else()
  message(STATUS "rtplan: building for the baseline ISA")
endif()

if(RTPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RTPLAN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The core's sources and its flags (RTPLAN_CORE_FLAGS; the scene and embedded code use them too).
include(core/sources.cmake)
add_subdirectory(core)
add_subdirectory(scene)
add_subdirectory(embedded)
if(RTPLAN_BUILD_HOST)
  add_subdirectory(host)
endif()
if(RTPLAN_BUILD_PYTHON AND RTPLAN_BUILD_HOST AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(python)
endif()
if(RTPLAN_BUILD_TESTS AND RTPLAN_BUILD_HOST)
  enable_testing()
  add_subdirectory(tests)
endif()

if(RTPLAN_INSTALL)
  include(cmake/install.cmake)
endif()

# Examples: small, one idea each, built with everything else.
if(NOT CMAKE_CROSSCOMPILING AND PROJECT_IS_TOP_LEVEL)
  add_executable(example_01_plan_one_cycle examples/01_plan_one_cycle.cpp)
  target_link_libraries(example_01_plan_one_cycle PRIVATE rtplan::core rtplan::warnings)
endif()
