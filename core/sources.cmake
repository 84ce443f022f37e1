# The core's sources, relative to core/, and the options of every core build (used by the
# project's CMakeLists.txt and by zephyr/CMakeLists.txt).
set(RTPLAN_CORE_SOURCE_FILES
  src/arc_length_lateral.cpp
  src/arrival_speed.cpp
  src/capacity.cpp
  src/candidate.cpp
  src/cost.cpp
  src/cost_bound.cpp
  src/fallback.cpp
  src/feasibility.cpp
  src/frenet.cpp
  src/goal_cost.cpp
  src/goal_pursuit.cpp
  src/lateral_profiles.cpp
  src/longitudinal_profiles.cpp
  src/names.cpp
  src/nearest_obstacles.cpp
  src/planner.cpp
  src/planner_fallback.cpp src/planner_refinement.cpp src/planner_rules.cpp
  src/planner_obstacles.cpp
  src/planner_pursuit.cpp
  src/planner_selection.cpp
  src/planner_config.cpp
  src/polynomial.cpp
  src/portable_math.cpp
  src/reference_path.cpp
  src/reference_path_batch.cpp
  src/sampler.cpp
  src/geometry.cpp
  src/obstacle_set.cpp
  src/road.cpp
  src/road_stretches.cpp
  src/steered_stop.cpp
  src/road_fit.cpp
  src/collision_checker.cpp
  src/swept_footprints.cpp
  src/trajectory_verifier.cpp
  src/primary_resample.cpp
  src/supervisor.cpp
  src/traffic_rules.cpp)

# Options of every core build: bit-identical arithmetic (no fused multiply-add, no
# fast-math), the embedded rules, and no errno from sqrt (-fno-math-errno: the result of
# sqrt is unchanged, but loops that call it can vectorise). -fno-trapping-math: the core
# never enables floating-point traps nor reads the exception flags, so GCC may evaluate
# an operation both sides of a select need not (the results are IEEE's all the same;
# clang assumes this by default). Without it GCC 12 kept the proximity cost's loop scalar:
# it had turned max(0, g)^2 into "g > 0 ? g * g : 0", a product it may not speculate.
set(RTPLAN_CORE_FLAGS -fno-exceptions -fno-rtti -fno-threadsafe-statics -ffp-contract=off -fno-fast-math -fno-math-errno -fno-trapping-math)

