find_package(GTest REQUIRED)
include(GoogleTest)

function(rtplan_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest rtplan::warnings)
  target_compile_options(${name} PRIVATE -ffp-contract=off)
endfunction()

rtplan_test(rtplan_unit_test
  SOURCES unit/polynomial_test.cpp unit/portable_math_test.cpp unit/reference_path_test.cpp unit/frenet_test.cpp
          unit/feasibility_test.cpp unit/cost_test.cpp unit/sampler_test.cpp unit/fixed_vector_test.cpp
          unit/planner_test.cpp unit/geometry_test.cpp unit/geometry_oracle_test.cpp unit/collision_test.cpp
          unit/trajectory_verifier_test.cpp unit/goal_cost_test.cpp unit/goal_pursuit_test.cpp unit/arrival_speed_test.cpp unit/road_test.cpp unit/road_fit_test.cpp
          unit/refinement_test.cpp unit/names_test.cpp unit/nearest_obstacles_test.cpp unit/primary_resample_test.cpp
          unit/supervisor_test.cpp unit/swept_footprints_test.cpp unit/obstacle_set_test.cpp unit/broad_phase_test.cpp
          unit/cost_bound_test.cpp unit/pruning_test.cpp unit/drivable_fallback_test.cpp unit/in_step_collision_test.cpp
          unit/traffic_rules_test.cpp unit/budget_test.cpp unit/low_speed_lateral_test.cpp unit/speed_at_offset_test.cpp
  LIBS rtplan::core rtplan::scene GTest::gtest_main)
# White-box tests of the core's internals: its private headers (core/CMakeLists.txt).
target_include_directories(rtplan_unit_test PRIVATE ${RTPLAN_CORE_PRIVATE_INCLUDE})
gtest_discover_tests(rtplan_unit_test)

rtplan_test(rtplan_alloc_test SOURCES unit/alloc_test.cpp support/alloc_counter.cpp LIBS rtplan::core rtplan::scene GTest::gtest_main ${CMAKE_DL_LIBS})
add_test(NAME alloc.plan_allocates_nothing COMMAND rtplan_alloc_test)

# The embedded capacity profile: the scene is compiled in with the same capacities.
rtplan_test(rtplan_small_profile_test
  SOURCES unit/small_profile_test.cpp ${PROJECT_SOURCE_DIR}/scene/src/default_scene.cpp
  LIBS rtplan::core_small GTest::gtest_main)
target_include_directories(rtplan_small_profile_test PRIVATE ${PROJECT_SOURCE_DIR}/scene/include ${RTPLAN_CORE_PRIVATE_INCLUDE})
add_test(NAME small_profile.fits_384KiB COMMAND rtplan_small_profile_test)

set(RTPLAN_PROPERTY_COUNT 3000 CACHE STRING "Random cases of the property test in ctest")
rtplan_test(rtplan_property_test SOURCES property/property_test.cpp LIBS rtplan::core)
target_include_directories(rtplan_property_test PRIVATE ${RTPLAN_CORE_PRIVATE_INCLUDE})
add_test(NAME property.random_plans COMMAND rtplan_property_test --count ${RTPLAN_PROPERTY_COUNT} --seed 1)

rtplan_test(rtplan_host_test
  SOURCES host/config_loader_test.cpp host/atomic_file_test.cpp host/output_text_test.cpp host/goal_slices_test.cpp host/started_in_goal_test.cpp host/cli_test.cpp host/commonroad_test.cpp host/route_window_test.cpp host/reference_message_test.cpp host/traffic_rules_host_test.cpp host/band_stretches_test.cpp host/rules_arrival_test.cpp host/junction_priority_test.cpp host/recorded_source_test.cpp host/scene_scale_test.cpp host/planning_step_test.cpp host/route_tail_test.cpp host/route_lane_change_test.cpp
          host/init_ladder_test.cpp host/goal_test.cpp host/run_outcome_test.cpp host/polygon_judge_test.cpp host/batch_progress_test.cpp host/multi_agent_test.cpp host/cli_agents_test.cpp
          host/lane_prediction_test.cpp host/interactive_scenario_test.cpp host/sumo_conversion_test.cpp host/translation_test.cpp
  LIBS rtplan::host GTest::gtest_main)
target_compile_definitions(rtplan_host_test PRIVATE RTPLAN_CLI="$<TARGET_FILE:rtplan>"
  RTPLAN_SHARED_SCENARIOS="${PROJECT_SOURCE_DIR}/../shared/scenarios"
  RTPLAN_SHARED_LARGE_SCENARIOS="${PROJECT_SOURCE_DIR}/../shared/scenarios-large"
  RTPLAN_SHIPPED_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
  RTPLAN_SHARED_INTERACTIVE="${PROJECT_SOURCE_DIR}/../shared/scenarios-interactive")
add_dependencies(rtplan_host_test rtplan)
gtest_discover_tests(rtplan_host_test)

# The cycle record: written by the host, read by the embedded replay (embedded/cycle_record.*).
rtplan_test(rtplan_cycle_record_test
  SOURCES host/cycle_record_test.cpp ${PROJECT_SOURCE_DIR}/embedded/cycle_record.cpp ${PROJECT_SOURCE_DIR}/embedded/recorded_scene.cpp
  LIBS rtplan::host rtplan::scene GTest::gtest_main)
target_include_directories(rtplan_cycle_record_test PRIVATE ${PROJECT_SOURCE_DIR}/embedded ${PROJECT_SOURCE_DIR}/scene/include)
gtest_discover_tests(rtplan_cycle_record_test)
# Every cycle of a closed-loop run recorded and replayed: each the recorded plan.
add_test(NAME embedded.every_recorded_cycle_replays
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/embedded/replay_test.sh $<TARGET_FILE:rtplan> $<TARGET_FILE:rtplan_replay_host>
                 ${PROJECT_SOURCE_DIR}/scenarios/ZAM_Tjunction-1_42_T-1.xml)

# SUMO's traffic (where libsumo was found): in-process tests, then the CLI on the four
# interactive scenarios, judged by the independent checker (tests/sumo/interactive_test.sh).
if(RTPLAN_HAVE_SUMO)
  rtplan_test(rtplan_sumo_test SOURCES sumo/sumo_traffic_test.cpp LIBS rtplan::sumo GTest::gtest_main)
  target_compile_definitions(rtplan_sumo_test PRIVATE RTPLAN_SHARED_INTERACTIVE="${PROJECT_SOURCE_DIR}/../shared/scenarios-interactive")
  gtest_discover_tests(rtplan_sumo_test PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sumo/lsan.supp")
  add_test(NAME sumo.interactive_scenarios_judged
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sumo/interactive_test.sh $<TARGET_FILE:rtplan>
                   ${PROJECT_SOURCE_DIR}/../shared/scenarios-interactive ${PROJECT_SOURCE_DIR}/../shared/checker)
endif()

# Scenario regressions on a few files per class of ../shared/scenarios-pool (unpacked from
# its archive), judged by the independent checker too (tests/sim/pool_regressions.sh).
add_test(NAME sim.pool_regressions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/pool_regressions.sh $<TARGET_FILE:rtplan>
                 ${PROJECT_SOURCE_DIR}/../shared/scenarios-pool/scenarios-pool.tar.xz ${PROJECT_SOURCE_DIR}/../shared/checker
                 ${CMAKE_CURRENT_BINARY_DIR}/pool_regressions)

# Highway recordings as highD's (0.04 s steps) in dense traffic, judged by the checker
# (tests/sim/highway_regressions.sh).
add_test(NAME sim.highway_regressions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim/highway_regressions.sh $<TARGET_FILE:rtplan>
                 ${PROJECT_SOURCE_DIR}/../shared/checker ${CMAKE_CURRENT_BINARY_DIR}/highway_regressions)

# The pool's two halves by map (tests/sim/pool_halves.py): two files of one map land in one
# half, a refuted goal does not count, a line that is not a verdict is an error.
add_test(NAME sim.pool_halves
         COMMAND sh -c "mkdir -p \"$1\" && printf 'DEU_Muc-2_1_T-1\\tpp=1\\tgoal_reached\\tverified=yes\\t{}\\nDEU_Muc-2_2_T-1\\tpp=1\\tgoal_reached\\tverified=no\\t{}\\nITA_Foggia-12_1_T-1\\tpp=1\\tgoal_reached\\tverified=yes\\t{}\\nZAM_Tjunction-1_42_T-1\\tpp=1\\ttimeout\\tverified=no\\t{}\\n' > \"$1/verdicts.txt\" && test \"$(python3 \"$2\" \"$1\")\" = 'halves by map: 1 / 2 and 1 / 2 verified' && echo x >> \"$1/verdicts.txt\" && ! python3 \"$2\" \"$1\" 2>/dev/null"
                 sh ${CMAKE_CURRENT_BINARY_DIR}/pool_halves ${CMAKE_CURRENT_SOURCE_DIR}/sim/pool_halves.py)

# The replay page in headless Chromium (Debian chromium, installed by the Makefile).
add_test(NAME browser.replay_html
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/replay_test.sh $<TARGET_FILE:rtplan>
                 ${PROJECT_SOURCE_DIR}/scenarios/ZAM_Tjunction-1_42_T-1.xml)

# Fuzz targets (tests/fuzz): replayed once on their seed corpora and on every kept
# regression input in each build, with any compiler; with RTPLAN_FUZZ (clang) they are also
# linked with libFuzzer for `make fuzz` (see the README).
set(RTPLAN_FUZZ_TARGETS commonroad config planner sim)
if(RTPLAN_DDS)
  list(APPEND RTPLAN_FUZZ_TARGETS dds)
endif()
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
foreach(t IN LISTS RTPLAN_FUZZ_TARGETS)
  add_executable(rtplan_fuzz_${t}_replay fuzz/fuzz_${t}.cpp fuzz/replay_main.cpp)
  target_link_libraries(rtplan_fuzz_${t}_replay PRIVATE rtplan::host rtplan::warnings)
  if(t STREQUAL "dds")
    target_link_libraries(rtplan_fuzz_${t}_replay PRIVATE rtplan::dds rtplan::sim_transport)
  endif()
  add_test(NAME fuzz_replay.${t} COMMAND rtplan_fuzz_${t}_replay ${fuzz_dir}/corpus/${t} ${fuzz_dir}/regressions/${t})
  if(t STREQUAL "commonroad")  # the shipped scenarios are the loader's seeds
    add_test(NAME fuzz_replay.commonroad_scenarios COMMAND rtplan_fuzz_commonroad_replay ${PROJECT_SOURCE_DIR}/scenarios)
  endif()
  if(t STREQUAL "sim")  # and the simulation's
    add_test(NAME fuzz_replay.sim_scenarios COMMAND rtplan_fuzz_sim_replay ${PROJECT_SOURCE_DIR}/scenarios)
  endif()
  if(RTPLAN_FUZZ)
    add_executable(rtplan_fuzz_${t} fuzz/fuzz_${t}.cpp)
    target_link_libraries(rtplan_fuzz_${t} PRIVATE rtplan::host rtplan::warnings)
    if(t STREQUAL "dds")
      target_link_libraries(rtplan_fuzz_${t} PRIVATE rtplan::dds rtplan::sim_transport)
    endif()
    target_link_options(rtplan_fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

# The embedded runner's CommonRoad data must be what the host records today: regenerate it
# with the command in embedded/README.md when the closed loop changes on purpose.
add_test(NAME embedded.recorded_inputs_are_current
  COMMAND sh -c "$<TARGET_FILE:rtplan> sim --out \"$1/o\" --record-inputs \"$1/t.inc\" --record-name tjunction_scene --record-cycles 3 \"$2\" >/dev/null && cmp \"$1/t.inc\" \"$3\""
          sh ${CMAKE_CURRENT_BINARY_DIR}/recorded_inputs ${PROJECT_SOURCE_DIR}/scenarios/ZAM_Tjunction-1_42_T-1.xml
          ${PROJECT_SOURCE_DIR}/embedded/data/tjunction_cycles.inc)
# The same for the red light's cycles (with their stop line and goal region).
add_test(NAME embedded.recorded_rules_inputs_are_current
  COMMAND sh -c "$<TARGET_FILE:rtplan> sim --out \"$1/o\" --record-inputs \"$1/t.inc\" --record-name redlight_scene --record-cycles 3 \"$2\" >/dev/null && cmp \"$1/t.inc\" \"$3\""
          sh ${CMAKE_CURRENT_BINARY_DIR}/recorded_rules_inputs ${PROJECT_SOURCE_DIR}/scenarios/ZAM_RedLight-1_1_T-1.xml
          ${PROJECT_SOURCE_DIR}/embedded/data/redlight_cycles.inc)
add_test(NAME embedded.host_runner_plans_every_scene COMMAND rtplan_embedded_host)
# The DDS adapter: message conversions and the node's core without DDS; the node over DDS
# on loopback (tests/dds/*.sh, a domain id per run).
if(RTPLAN_DDS)
  rtplan_test(rtplan_dds_test SOURCES dds/message_codec_test.cpp dds/node_core_test.cpp dds/supervisor_core_test.cpp dds/lockstep_test.cpp dds/path_speed_cap_test.cpp dds/diagnostic_array_test.cpp dds/stamp_check_test.cpp
    LIBS rtplan::dds rtplan::sim_transport GTest::gtest_main)
  target_compile_definitions(rtplan_dds_test PRIVATE RTPLAN_SHIPPED_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
  gtest_discover_tests(rtplan_dds_test)
  rtplan_test(rtplan_dds_alloc_test SOURCES dds/node_alloc_test.cpp support/alloc_counter.cpp LIBS rtplan::dds rtplan::sim_transport GTest::gtest_main)
  add_test(NAME alloc.dds_node_cycle_allocates_nothing COMMAND rtplan_dds_alloc_test)
  set_tests_properties(alloc.dds_node_cycle_allocates_nothing PROPERTIES
    ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/host/dds/cyclonedds_loopback.xml;ROS_DOMAIN_ID=231")
  rtplan_test(rtplan_dds_loan_test SOURCES dds/loan_test.cpp LIBS rtplan::dds GTest::gtest_main)
  add_test(NAME dds.loan_takes_every_sample COMMAND rtplan_dds_loan_test)
  set_tests_properties(dds.loan_takes_every_sample PROPERTIES
    ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/host/dds/cyclonedds_loopback.xml;ROS_DOMAIN_ID=229")
endif()
if(RTPLAN_DDS)
  add_executable(rtplan_dds_probe dds/dds_probe.cpp)
  target_link_libraries(rtplan_dds_probe PRIVATE rtplan::dds rtplan::warnings)
endif()
if(RTPLAN_DDS)
  foreach(mode equal restart faults flood clock autoware-path foreign-path)
    add_test(NAME dds.node_${mode}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dds/node_e2e_test.sh $<TARGET_FILE:rtplan> $<TARGET_FILE:rtplan_dds_probe>
                     ${PROJECT_SOURCE_DIR}/scenarios/ZAM_Tjunction-1_42_T-1.xml ${CMAKE_CURRENT_BINARY_DIR}/dds_${mode} ${mode})
  endforeach()
endif()
if(RTPLAN_DDS)
  # Node and simulation as two machines: two network namespaces, unicast discovery.
  add_test(NAME dds.two_hosts
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dds/two_hosts_test.sh $<TARGET_FILE:rtplan>
                   ${PROJECT_SOURCE_DIR}/scenarios/ZAM_Tjunction-1_42_T-1.xml ${CMAKE_CURRENT_BINARY_DIR}/dds_two_hosts)
  set_tests_properties(dds.two_hosts PROPERTIES SKIP_RETURN_CODE 77)
endif()
# Interop with an independent DDS: Fast DDS with types from `fastddsgen -typeros2` on the
# same ROS-form IDL (Debian libfastrtps-dev, fastddsgen).
option(RTPLAN_FASTDDS_INTEROP "Build the Fast DDS interop test" ON)
if(RTPLAN_DDS AND RTPLAN_FASTDDS_INTEROP)
  find_package(fastrtps REQUIRED)
  find_program(FASTDDSGEN fastddsgen REQUIRED)
  set(fdds_dir ${CMAKE_CURRENT_BINARY_DIR}/fastdds_types)
  set(fdds_src "")
  foreach(name builtin_interfaces std_msgs geometry_msgs autoware_planning_msgs)
    list(APPEND fdds_src ${fdds_dir}/${name}.cxx ${fdds_dir}/${name}PubSubTypes.cxx)
  endforeach()
  add_custom_command(OUTPUT ${fdds_src}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${fdds_dir}
    COMMAND ${FASTDDSGEN} -cs -typeros2 -replace -d ${fdds_dir} -I ${PROJECT_SOURCE_DIR}/host/dds/idl
            ${PROJECT_SOURCE_DIR}/host/dds/idl/autoware_planning_msgs.idl > ${fdds_dir}/fastddsgen.log
    DEPENDS ${RTPLAN_ROS_IDL_FILES}
    COMMENT "fastddsgen -typeros2 on the ROS-form IDL")
  add_executable(rtplan_fastdds_peer dds/fastdds_peer.cpp ${fdds_src})
  target_include_directories(rtplan_fastdds_peer PRIVATE ${fdds_dir})
  target_link_libraries(rtplan_fastdds_peer PRIVATE fastrtps fastcdr)
  add_test(NAME dds.fastdds_interop
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dds/fastdds_interop_test.sh $<TARGET_FILE:rtplan>
                   $<TARGET_FILE:rtplan_dds_probe> $<TARGET_FILE:rtplan_fastdds_peer>
                   ${PROJECT_SOURCE_DIR}/scenarios/ZAM_Tjunction-1_42_T-1.xml ${CMAKE_CURRENT_BINARY_DIR}/dds_interop)
endif()
if(RTPLAN_DDS)
  # The DDS benchmark runs and reports (a smoke test: its figures are not checked).
  add_test(NAME dds.bench_reports_round_trip
           COMMAND sh -c "$1 bench --dds --runs 1 --json \"$2\" --scenario \"$3\" && grep -q median_us \"$2\""
                   sh $<TARGET_FILE:rtplan> ${CMAKE_CURRENT_BINARY_DIR}/dds_bench.json ${PROJECT_SOURCE_DIR}/scenarios/ZAM_Tjunction-1_42_T-1.xml)
  set_tests_properties(dds.bench_reports_round_trip PROPERTIES
    ENVIRONMENT "CYCLONEDDS_URI=file://${PROJECT_SOURCE_DIR}/host/dds/cyclonedds_loopback.xml;ROS_DOMAIN_ID=230")
endif()
if(RTPLAN_DDS)
  foreach(mode ok stale infeasible collide garbage alternate)
    add_test(NAME dds.supervisor_${mode}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dds/supervisor_e2e_test.sh $<TARGET_FILE:rtplan>
                     ${PROJECT_SOURCE_DIR}/scenarios/ZAM_Tjunction-1_42_T-1.xml ${CMAKE_CURRENT_BINARY_DIR}/dds_supervisor_${mode} ${mode})
  endforeach()
  # A primary that sends 200 points per trajectory at varying spacing (as Autoware's do):
  # followed when good, its collision seen when bent into an obstacle.
  foreach(mode ok collide)
    add_test(NAME dds.supervisor_${mode}_200_points
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dds/supervisor_e2e_test.sh $<TARGET_FILE:rtplan>
                     ${PROJECT_SOURCE_DIR}/scenarios/ZAM_Tjunction-1_42_T-1.xml ${CMAKE_CURRENT_BINARY_DIR}/dds_supervisor_${mode}_200 ${mode} 200)
  endforeach()
endif()

# Installation and packages (issue 23): an installed prefix and the Debian packages, each used
# from outside the tree (tests/consumer); the Arm install is checked by `make embedded`. Not in
# the sanitizer builds: their instrumented libraries are nothing to install, and a consumer
# without the sanitizer runtime cannot link them.
if(RTPLAN_INSTALL AND NOT CMAKE_CROSSCOMPILING AND NOT RTPLAN_SANITIZE AND NOT RTPLAN_FUZZ)
  add_test(NAME packaging.install_and_find_package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/packaging_install)
  add_test(NAME packaging.debian_packages
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/deb_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/packaging_deb)
  add_test(NAME packaging.add_subdirectory
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/vendor_test.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:example_01_plan_one_cycle> ${CMAKE_CURRENT_BINARY_DIR}/packaging_vendor)
  # Both read the whole build tree: after everything else is built (they are run by ctest,
  # which comes after the build), one at a time.
  set_tests_properties(packaging.install_and_find_package packaging.debian_packages PROPERTIES RESOURCE_LOCK packaging)
endif()

# The include graph between folders follows docs/architecture.md's table (issue 22), and the
# check itself finds a disallowed include and a cyclic table.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME house.include_graph COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/house/include_graph.py ${PROJECT_SOURCE_DIR})
if(NOT CMAKE_CROSSCOMPILING AND NOT RTPLAN_SANITIZE AND NOT RTPLAN_FUZZ)
  include(${PROJECT_SOURCE_DIR}/core/capacity_profiles.cmake)  # RTPLAN_SMALL_DEFINES
  add_test(NAME house.mixed_profile_fails_to_link
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/house/mixed_profile_test.sh ${CMAKE_CXX_COMPILER}
                   ${PROJECT_SOURCE_DIR}/core/include $<TARGET_FILE:rtplan_core> $<TARGET_FILE:rtplan_core_small>
                   ${CMAKE_CURRENT_BINARY_DIR}/mixed_profile ${RTPLAN_SMALL_DEFINES})
endif()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT CMAKE_CROSSCOMPILING AND NOT RTPLAN_SANITIZE AND NOT RTPLAN_FUZZ)
  add_test(NAME packaging.runs_on_any_x86_64
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/any_x86_64_test.sh $<TARGET_FILE:rtplan>
                   ${PROJECT_SOURCE_DIR}/scenarios/ZAM_Tjunction-1_42_T-1.xml ${CMAKE_CURRENT_BINARY_DIR}/any_x86_64)
  set_tests_properties(packaging.runs_on_any_x86_64 PROPERTIES SKIP_RETURN_CODE 77)
endif()
add_test(NAME house.public_headers_stand_alone
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/house/public_headers_test.sh ${CMAKE_CXX_COMPILER}
                 ${PROJECT_SOURCE_DIR}/core/include ${RTPLAN_GENERATED_INCLUDE} ${CMAKE_CURRENT_BINARY_DIR}/public_headers)
add_test(NAME house.ros_msgs_current COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/house/ros_msgs_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME house.include_graph_self_test COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/house/include_graph.py --self-test)
