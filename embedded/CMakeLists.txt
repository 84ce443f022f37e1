# The embedded scene runner (embedded/scene_runner.*): the same program on the host (the
# reference output) and on the Arm target, both on the embedded capacity profile.
set(RTPLAN_EMBEDDED_SOURCES scene_runner.cpp supervisor_cycles.cpp recorded_scene.cpp recorded_scenes.cpp ${PROJECT_SOURCE_DIR}/scene/src/default_scene.cpp
    ${PROJECT_SOURCE_DIR}/scene/src/worst_case_scene.cpp)

function(rtplan_add_runner name main)
  add_executable(${name} ${main} ${RTPLAN_EMBEDDED_SOURCES})
  # The scene's source is compiled here too, with the core's private headers it needs.
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/scene/include
                             ${RTPLAN_CORE_PRIVATE_INCLUDE})
  target_link_libraries(${name} PRIVATE rtplan::core_small rtplan::warnings)
  target_compile_options(${name} PRIVATE ${RTPLAN_CORE_FLAGS})
endfunction()

# The cycle replay (cycle_replay.*): every recorded cycle of `rtplan sim --record-every-cycle`
# planned again, on the host profile the simulation plans with (bench/wcet.sh).
set(RTPLAN_REPLAY_SOURCES cycle_replay.cpp cycle_record.cpp recorded_scene.cpp ${PROJECT_SOURCE_DIR}/scene/src/worst_case_scene.cpp)
function(rtplan_add_replay name main)
  add_executable(${name} ${main} ${RTPLAN_REPLAY_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/scene/include)
  target_link_libraries(${name} PRIVATE rtplan::core rtplan::warnings)
  target_compile_options(${name} PRIVATE ${RTPLAN_CORE_FLAGS})
endfunction()

if(NOT CMAKE_CROSSCOMPILING)
  rtplan_add_runner(rtplan_embedded_host host_main.cpp)
  rtplan_add_replay(rtplan_replay_host replay_host_main.cpp)
  return()
endif()

# Bare metal: picolibc with semihosting for output and the exit status, no heap. Memory
# map per QEMU machine: -M virt (Cortex-R52 code on -cpu max) has RAM at 0x40000000;
# -M none -cpu cortex-r5f gets RAM at 0 from -m.
if(RTPLAN_ARM_CPU STREQUAL "cortex-r52")
  set(flash 0x40000000)
  set(ram 0x40400000)
else()
  set(flash 0x0)
  set(ram 0x400000)
endif()
rtplan_add_runner(rtplan_embedded.elf arm_main.cpp)
target_compile_options(rtplan_embedded.elf PRIVATE -fstack-usage)
target_compile_options(rtplan_core_small PRIVATE -fstack-usage)
target_link_options(rtplan_embedded.elf PRIVATE --oslib=semihost --crt0=semihost
  -Wl,--defsym=__flash=${flash} -Wl,--defsym=__flash_size=0x400000 -Wl,--defsym=__ram=${ram}
  -Wl,--defsym=__ram_size=0x1000000 -Wl,--defsym=__stack_size=0x10000 -Wl,-Map=rtplan_embedded.map)

# The replay image: Cortex-R52 only (-M virt), its frame buffers and the host profile's
# planner in 16 MB of RAM.
if(RTPLAN_ARM_CPU STREQUAL "cortex-r52")
  rtplan_add_replay(rtplan_replay.elf replay_arm_main.cpp)
  target_link_options(rtplan_replay.elf PRIVATE --oslib=semihost --crt0=semihost
    -Wl,--defsym=__flash=${flash} -Wl,--defsym=__flash_size=0x400000 -Wl,--defsym=__ram=${ram}
    -Wl,--defsym=__ram_size=0x1000000 -Wl,--defsym=__stack_size=0x10000)
endif()
