# rtplan::core: freestanding planner library. No heap, no exceptions, no RTTI, no I/O.
# RTPLAN_CORE_SOURCE_FILES and RTPLAN_CORE_FLAGS: core/sources.cmake.
set(RTPLAN_CORE_SOURCES ${RTPLAN_CORE_SOURCE_FILES})

# rtplan/version.hpp: the project's version, generated next to the build's other headers.
set(RTPLAN_GENERATED_INCLUDE ${PROJECT_BINARY_DIR}/generated/include CACHE INTERNAL "rtplan's generated headers")
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${RTPLAN_GENERATED_INCLUDE}/rtplan/version.hpp @ONLY)

# The core's private headers (core/private: geometry, polynomials, portable math, the
# fallback's profiles) are seen by the core itself, the scene (the same bits on host and
# target need the core's sin and cos) and the white-box unit tests only: host/, python/
# and an installed rtplan do not see them (OSQP's public / private split;
# tests/house/include_graph.py names an include that tries).
set(RTPLAN_CORE_PRIVATE_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/private CACHE INTERNAL "the core's private headers")

function(rtplan_add_core name)
  add_library(${name} STATIC ${RTPLAN_CORE_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                             $<BUILD_INTERFACE:${RTPLAN_GENERATED_INCLUDE}> $<INSTALL_INTERFACE:include>)
  target_include_directories(${name} PRIVATE ${RTPLAN_CORE_PRIVATE_INCLUDE})
  if(RTPLAN_DISPATCH)
    target_compile_definitions(${name} PRIVATE RTPLAN_DISPATCH)
  endif()
  target_compile_options(${name} PRIVATE ${RTPLAN_CORE_FLAGS})
  target_compile_options(${name} PUBLIC -ffp-contract=off)
  target_link_libraries(${name} PRIVATE rtplan::warnings)
  target_compile_features(${name} PUBLIC cxx_std_20)
endfunction()

rtplan_add_core(rtplan_core)
add_library(rtplan::core ALIAS rtplan_core)

# The embedded capacity profile: the default configuration (462 candidates x 31 points), 1 km of reference path.
include(${CMAKE_CURRENT_LIST_DIR}/capacity_profiles.cmake)
rtplan_add_core(rtplan_core_small)
target_compile_definitions(rtplan_core_small PUBLIC ${RTPLAN_SMALL_DEFINES})
add_library(rtplan::core_small ALIAS rtplan_core_small)
