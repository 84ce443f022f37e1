# rtplan::core: freestanding planner library. No heap, no exceptions, no RTTI, no I/O.
set(RTPLAN_CORE_SOURCES
  src/candidate.cpp src/cost.cpp src/fallback.cpp src/feasibility.cpp src/frenet.cpp
  src/lateral_profiles.cpp src/longitudinal_profiles.cpp src/names.cpp src/planner.cpp
  src/planner_config.cpp src/polynomial.cpp src/portable_math.cpp src/reference_path.cpp
  src/sampler.cpp src/geometry.cpp src/obstacle_set.cpp src/road.cpp src/collision_checker.cpp)

# RTPLAN_CORE_FLAGS: set in the top-level CMakeLists.txt (the scene and embedded code use them too).

function(rtplan_add_core name)
  add_library(${name} STATIC ${RTPLAN_CORE_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_compile_options(${name} PRIVATE ${RTPLAN_CORE_FLAGS})
  target_compile_options(${name} PUBLIC -ffp-contract=off)
  target_link_libraries(${name} PRIVATE rtplan::warnings)
  target_compile_features(${name} PUBLIC cxx_std_20)
endfunction()

rtplan_add_core(rtplan_core)
add_library(rtplan::core ALIAS rtplan_core)

# The embedded capacity profile: 100 candidates x 31 points, 1 km of reference path.
set(RTPLAN_SMALL_DEFINES RTPLAN_MAX_STEPS=30 RTPLAN_MAX_CANDIDATES=100 RTPLAN_MAX_LON_PROFILES=25
    RTPLAN_MAX_LAT_PROFILES=25 RTPLAN_MAX_TIME_SAMPLES=5 RTPLAN_MAX_LATERAL_SAMPLES=5
    RTPLAN_MAX_VELOCITY_SAMPLES=5 RTPLAN_MAX_REFERENCE_SAMPLES=1024 RTPLAN_MAX_PATH_POINTS=512 RTPLAN_MAX_OBSTACLES=8)
rtplan_add_core(rtplan_core_small)
target_compile_definitions(rtplan_core_small PUBLIC ${RTPLAN_SMALL_DEFINES})
add_library(rtplan::core_small ALIAS rtplan_core_small)
