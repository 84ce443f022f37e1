# Host side: may allocate and throw; errors become messages at the edge.
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(pugixml REQUIRED)

add_library(rtplan_host STATIC
  config/config_loader.cpp io/atomic_file.cpp io/batch_progress.cpp io/output_text.cpp io/plan_io.cpp viz/svg_plot.cpp viz/candidates_plot.cpp
  commonroad/loader.cpp commonroad/rules_reader.cpp commonroad/route_rules.cpp commonroad/band_stretches.cpp commonroad/junction_priority.cpp commonroad/route.cpp commonroad/polyline.cpp commonroad/lanelet_union.cpp commonroad/drivable_bounds.cpp sim/closed_loop.cpp sim/vehicle_run.cpp sim/plan_sample.cpp sim/vehicle_run_messages.cpp sim/vehicle_run_window.cpp sim/route_window.cpp sim/multi_agent.cpp sim/agent_results.cpp sim/run_outcome.cpp sim/init_ladder.cpp sim/goal.cpp sim/goal_slices.cpp sim/rules_judge.cpp sim/rules_arrival.cpp sim/scene_obstacles.cpp sim/lane_prediction.cpp sim/traffic_results.cpp commonroad/driven_scenario.cpp sumo/interactive_scenario.cpp sumo/plain_network.cpp sumo/recorded_routes.cpp sumo/scenario_conversion.cpp sim/polygon_judge.cpp sim/road_judge.cpp sim/recorded_source.cpp sim/cycle_record.cpp sim/results.cpp sim/replay_run.cpp sim/campaign_report.cpp viz/replay_html.cpp viz/replay_page.cpp
  rt/realtime.cpp)
target_include_directories(rtplan_host PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/rtplan-host>)
target_link_libraries(rtplan_host PUBLIC rtplan::core rtplan::scene yaml-cpp nlohmann_json::nlohmann_json pugixml::pugixml
                      PRIVATE rtplan::warnings)
add_library(rtplan::host ALIAS rtplan_host)

find_package(Threads REQUIRED)
target_link_libraries(rtplan_host PUBLIC Threads::Threads)

add_library(rtplan_bench STATIC bench/planner_bench.cpp bench/paper_bench.cpp bench/paper_plots.cpp)
target_link_libraries(rtplan_bench PUBLIC rtplan::core rtplan::scene rtplan::host nlohmann_json::nlohmann_json PRIVATE rtplan::warnings)

option(RTPLAN_DDS "Build the DDS adapter (Cyclone DDS): rtplan node, sim --dds, bench --dds" ON)
set(rtplan_cli_dds "")
if(RTPLAN_DDS)
  add_subdirectory(dds)
  add_subdirectory(sim/transport)
  set(rtplan_cli_dds cli/node_command.cpp cli/supervisor_command.cpp cli/dds_bench.cpp)
endif()

# --traffic sumo: Eclipse SUMO's libsumo (Debian's sumo package ships the library and its
# headers, no CMake package), built when it is there.
option(RTPLAN_SUMO "Build rtplan sim --traffic sumo when libsumo is installed" ON)
if(RTPLAN_SUMO)
  find_path(SUMO_INCLUDE_DIR libsumo/libsumo.h)
  find_library(SUMO_LIBRARY sumocpp)
endif()
set(RTPLAN_HAVE_SUMO OFF)
if(RTPLAN_SUMO AND SUMO_INCLUDE_DIR AND SUMO_LIBRARY)
  set(RTPLAN_HAVE_SUMO ON)
  add_library(rtplan_sumo STATIC sumo/sumo_traffic.cpp sumo/sumo_run.cpp)
  target_include_directories(rtplan_sumo SYSTEM PRIVATE ${SUMO_INCLUDE_DIR})
  target_link_libraries(rtplan_sumo PUBLIC rtplan::host PRIVATE ${SUMO_LIBRARY} rtplan::warnings)
  add_library(rtplan::sumo ALIAS rtplan_sumo)
  message(STATUS "rtplan: SUMO found (${SUMO_LIBRARY}): sim --traffic sumo is built")
elseif(RTPLAN_SUMO)
  message(STATUS "rtplan: libsumo not found: sim --traffic sumo is not built (Debian: apt-get install sumo)")
endif()
set(RTPLAN_HAVE_SUMO ${RTPLAN_HAVE_SUMO} PARENT_SCOPE)

add_executable(rtplan cli/main.cpp cli/plan_command.cpp cli/bench_command.cpp cli/sim_command.cpp cli/sim_sumo.cpp cli/sim_records.cpp cli/child_process.cpp cli/report_command.cpp ${rtplan_cli_dds})
if(RTPLAN_HAVE_SUMO)
  target_link_libraries(rtplan PRIVATE rtplan::sumo)
  target_compile_definitions(rtplan PRIVATE RTPLAN_HAVE_SUMO=1)
endif()
target_link_libraries(rtplan PRIVATE rtplan::host rtplan_bench CLI11::CLI11 Threads::Threads rtplan::warnings)
# `sim --record-inputs` writes scenes for the embedded profile: its obstacle capacity, from
# the profile itself (core/capacity_profiles.cmake), not a second literal.
include(${PROJECT_SOURCE_DIR}/core/capacity_profiles.cmake)
foreach(d IN LISTS RTPLAN_SMALL_DEFINES)
  if(d MATCHES "^RTPLAN_MAX_OBSTACLES=([0-9]+)$")
    target_compile_definitions(rtplan PRIVATE RTPLAN_SMALL_MAX_OBSTACLES=${CMAKE_MATCH_1})
  elseif(d MATCHES "^RTPLAN_MAX_SPEED_LIMITS=([0-9]+)$")
    target_compile_definitions(rtplan PRIVATE RTPLAN_SMALL_MAX_SPEED_LIMITS=${CMAKE_MATCH_1})
  elseif(d MATCHES "^RTPLAN_MAX_STOP_LINES=([0-9]+)$")
    target_compile_definitions(rtplan PRIVATE RTPLAN_SMALL_MAX_STOP_LINES=${CMAKE_MATCH_1})
  elseif(d MATCHES "^RTPLAN_MAX_GOAL_SLICES=([0-9]+)$")
    target_compile_definitions(rtplan PRIVATE RTPLAN_SMALL_MAX_GOAL_SLICES=${CMAKE_MATCH_1})
  endif()
endforeach()
if(RTPLAN_DDS)
  target_link_libraries(rtplan PRIVATE rtplan::dds rtplan::sim_transport)
  target_compile_definitions(rtplan PRIVATE RTPLAN_HAVE_DDS=1)
endif()
