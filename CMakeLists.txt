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

# x86-64-v3 (AVX2) doubles the vector width of the candidate kernels. Results are
# bit-identical to the baseline build: the kernels use only + - * / sqrt and comparisons,
# and -ffp-contract=off keeps FMA from being used. AUTO enables it when the build machine
# can run it.
set(RTPLAN_X86_64_V3 AUTO CACHE STRING "Build for x86-64-v3 (AVX2): ON, OFF or AUTO")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT CMAKE_CROSSCOMPILING)
  if(RTPLAN_X86_64_V3 STREQUAL "AUTO")
    try_run(rtplan_v3_run rtplan_v3_compile ${CMAKE_BINARY_DIR}/v3check ${PROJECT_SOURCE_DIR}/cmake/check_x86_64_v3.cpp
            COMPILE_DEFINITIONS -march=x86-64-v3)
    if(rtplan_v3_compile AND rtplan_v3_run EQUAL 0)
      set(rtplan_use_v3 ON)
    endif()
  elseif(RTPLAN_X86_64_V3)
    set(rtplan_use_v3 ON)
  endif()
endif()
if(rtplan_use_v3)
  message(STATUS "rtplan: building for x86-64-v3 (AVX2)")
  # -mno-fma: rtplan never wants fused multiply-add (results must equal the baseline and the
  # Arm build bit for bit), and -ffp-contract=off alone is not enough: GCC 12's SLP
  # vectorizer emitted vfmsubadd132pd for QuinticPolynomial::to_rest at -O3 (found by the
  # embedded host/target comparison).
  add_compile_options(-march=x86-64-v3 -mno-fma)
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
