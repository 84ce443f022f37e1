# A project outside rtplan's tree that uses an installed rtplan the way an integrator would:
# find_package, the namespaced targets, nothing else (tests/packaging/install_test.sh).
cmake_minimum_required(VERSION 3.22)
project(rtplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rtplan 0.1 REQUIRED)
set(RTPLAN_EXAMPLES "" CACHE PATH "rtplan's examples/ folder (the sources built here)")

# The core alone: examples/01_plan_one_cycle.cpp as the user's program.
add_executable(plan_one_cycle ${RTPLAN_EXAMPLES}/01_plan_one_cycle.cpp)
target_link_libraries(plan_one_cycle PRIVATE rtplan::core)
if(CMAKE_SYSTEM_PROCESSOR STREQUAL "arm")
  # Bare metal on QEMU's -M virt (Cortex-R52 code on -cpu max): picolibc with semihosting
  # for printf and the exit status, RAM at 0x40400000 (the core's default profile needs 2 MB).
  target_link_options(plan_one_cycle PRIVATE --oslib=semihost --crt0=semihost -Wl,--defsym=__flash=0x40000000
    -Wl,--defsym=__flash_size=0x400000 -Wl,--defsym=__ram=0x40400000 -Wl,--defsym=__ram_size=0x1000000
    -Wl,--defsym=__stack_size=0x10000)
endif()

if(TARGET rtplan::host)
  # The host library: load a CommonRoad file and say what it holds.
  add_executable(load_scenario load_scenario.cpp)
  target_link_libraries(load_scenario PRIVATE rtplan::host)
endif()

if(TARGET rtplan::dds)
  # The DDS transport: a goal region through rtplan_msgs/Goal and back.
  add_executable(goal_round_trip goal_round_trip.cpp)
  target_link_libraries(goal_round_trip PRIVATE rtplan::dds)
endif()
