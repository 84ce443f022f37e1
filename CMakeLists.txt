cmake_minimum_required(VERSION 3.22)
project(rtplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(RTPLAN_BUILD_HOST "Build the host side (CLI, config, plots)" ON)
option(RTPLAN_BUILD_TESTS "Build the tests" ON)
option(RTPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Warnings live on an interface target that every rtplan target links.
add_library(rtplan_warnings INTERFACE)
add_library(rtplan::warnings ALIAS rtplan_warnings)
target_compile_options(rtplan_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wdouble-promotion)

if(RTPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(scene)
if(RTPLAN_BUILD_HOST)
  add_subdirectory(host)
endif()
if(RTPLAN_BUILD_TESTS AND RTPLAN_BUILD_HOST)
  enable_testing()
  add_subdirectory(tests)
endif()
