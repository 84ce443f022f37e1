# Cross-compiles rtplan's Zephyr module with stand-in zephyr_* functions (Zephyr itself is
# not installable here), and the sample's main.cpp against stand-in Zephyr headers
# (stub/zephyr/*.h: declarations of the kernel API it uses). Configure with the Arm
# toolchain file: cmake -S tests/zephyr -B build-zephyr-check --toolchain cmake/arm-none-eabi.cmake
cmake_minimum_required(VERSION 3.22)
project(rtplan_zephyr_module_check LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

# The Kconfig values of the sample's prj.conf.
set(CONFIG_RTPLAN y)
set(CONFIG_RTPLAN_EMBEDDED_PROFILE y)
set(CONFIG_RTPLAN_DEFAULT_SCENE y)
set(CONFIG_RTPLAN_CYCLE_PERIOD_MS 100)
set(CONFIG_RTPLAN_THREAD_PRIORITY 2)

# Stand-ins: a zephyr_library is a static library; zephyr_* options and include paths go
# to an interface target that the sample links too (as Zephyr's zephyr_interface does).
add_library(zephyr_interface INTERFACE)
macro(zephyr_library_named name)
  set(ZEPHYR_CURRENT_LIBRARY ${name})
  add_library(${name} STATIC)
  target_link_libraries(${name} PUBLIC zephyr_interface)
endmacro()
function(zephyr_library_sources)
  target_sources(${ZEPHYR_CURRENT_LIBRARY} PRIVATE ${ARGN})
endfunction()
function(zephyr_library_compile_options)
  target_compile_options(${ZEPHYR_CURRENT_LIBRARY} PRIVATE ${ARGN})
endfunction()
function(zephyr_include_directories)
  target_include_directories(zephyr_interface INTERFACE ${ARGN})
endfunction()
function(zephyr_compile_options)
  target_compile_options(zephyr_interface INTERFACE ${ARGN})
endfunction()
function(zephyr_compile_definitions)
  target_compile_definitions(zephyr_interface INTERFACE ${ARGN})
endfunction()

add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../zephyr module)

add_library(sample_planner_cycle OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/../../zephyr/samples/planner_cycle/src/main.cpp)
target_include_directories(sample_planner_cycle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/stub)
target_compile_definitions(sample_planner_cycle PRIVATE CONFIG_RTPLAN_CYCLE_PERIOD_MS=${CONFIG_RTPLAN_CYCLE_PERIOD_MS}
  CONFIG_RTPLAN_THREAD_PRIORITY=${CONFIG_RTPLAN_THREAD_PRIORITY})
target_link_libraries(sample_planner_cycle PRIVATE zephyr_interface)
# The module's library links and its symbols are the core's (no heap: checked on the image
# of the embedded runner by embedded/check_image.sh).
