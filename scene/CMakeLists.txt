# rtplan::scene: the built-in default scene (freestanding data, shared by host and target).
add_library(rtplan_scene STATIC src/default_scene.cpp src/worst_case_scene.cpp)
target_include_directories(rtplan_scene PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_options(rtplan_scene PRIVATE ${RTPLAN_CORE_FLAGS})
target_link_libraries(rtplan_scene PUBLIC rtplan::core PRIVATE rtplan::warnings)
# The core's sin and cos give the scene the same bits on host and target (core/CMakeLists.txt).
target_include_directories(rtplan_scene PRIVATE ${RTPLAN_CORE_PRIVATE_INCLUDE})
add_library(rtplan::scene ALIAS rtplan_scene)
