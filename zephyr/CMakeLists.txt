# rtplan's Zephyr module: the core (and optionally the built-in scene and the scene runner)
# as a Zephyr library.
if(CONFIG_RTPLAN)
  set(RTPLAN_ROOT ${CMAKE_CURRENT_LIST_DIR}/..)
  include(${RTPLAN_ROOT}/core/sources.cmake)
  include(${RTPLAN_ROOT}/core/capacity_profiles.cmake)

  zephyr_library_named(rtplan)
  foreach(f IN LISTS RTPLAN_CORE_SOURCE_FILES)
    zephyr_library_sources(${RTPLAN_ROOT}/core/${f})
  endforeach()
  if(CONFIG_RTPLAN_DEFAULT_SCENE)
    zephyr_library_sources(${RTPLAN_ROOT}/scene/src/default_scene.cpp ${RTPLAN_ROOT}/scene/src/worst_case_scene.cpp)
    zephyr_include_directories(${RTPLAN_ROOT}/scene/include)
  endif()
  if(CONFIG_RTPLAN_SCENE_RUNNER)
    zephyr_library_sources(${RTPLAN_ROOT}/embedded/scene_runner.cpp ${RTPLAN_ROOT}/embedded/supervisor_cycles.cpp
                           ${RTPLAN_ROOT}/embedded/recorded_scene.cpp ${RTPLAN_ROOT}/embedded/recorded_scenes.cpp)
    zephyr_include_directories(${RTPLAN_ROOT}/embedded)
  endif()
  zephyr_include_directories(${RTPLAN_ROOT}/core/include)
  # The core's private headers: for the library's own sources (the core and the scene), not the application.
  zephyr_library_include_directories(${RTPLAN_ROOT}/core/private)
  # -Wno-psabi: GCC notes on every std::span argument that its Arm ABI changed in GCC 7.1;
  # all of an image is built by one compiler.
  zephyr_library_compile_options(${RTPLAN_CORE_FLAGS} -Wno-psabi)
  # Every translation unit that includes the core's headers must see the same capacities
  # and must not fuse a*b+c either (bit-identical results).
  zephyr_compile_options(-ffp-contract=off)
  if(CONFIG_RTPLAN_EMBEDDED_PROFILE)
    zephyr_compile_definitions(${RTPLAN_SMALL_DEFINES})
  endif()
endif()
