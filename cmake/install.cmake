# Installation and packaging: `cmake --install build --prefix P` and `cpack -G DEB` (make package).
# Installed: the core's public headers and rtplan::core / rtplan::core_small (static,
# freestanding), rtplan::scene, rtplan::host and rtplan::dds with their headers, the rtplan CLI, the Python
# module, the Zephyr module's sources, docs and licences; rtplanConfig.cmake exporting the
# namespaced targets, and rtplan.pc for pkg-config users of the core.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RTPLAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rtplan)
set(RTPLAN_HOST_INCLUDE ${CMAKE_INSTALL_INCLUDEDIR}/rtplan-host)
set(RTPLAN_BUILT_WITH_DDS FALSE)

# Core and scene (component dev).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/rtplan ${RTPLAN_GENERATED_INCLUDE}/rtplan
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scene/include/rtplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
set_target_properties(rtplan_core PROPERTIES EXPORT_NAME core)
set_target_properties(rtplan_core_small PROPERTIES EXPORT_NAME core_small)
set_target_properties(rtplan_scene PROPERTIES EXPORT_NAME scene)
set(rtplan_export_targets rtplan_core rtplan_core_small rtplan_scene rtplan_warnings)
set_target_properties(rtplan_warnings PROPERTIES EXPORT_NAME warnings)

# Host library (component dev): its headers keep their folders (commonroad/, sim/, ...).
if(TARGET rtplan_host)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/host/ DESTINATION ${RTPLAN_HOST_INCLUDE} COMPONENT dev
          FILES_MATCHING PATTERN "*.hpp" PATTERN "dds" EXCLUDE PATTERN "transport" EXCLUDE PATTERN "cli" EXCLUDE)
  set(RTPLAN_BUILT_WITH_DDS FALSE)
  if(TARGET rtplan_dds)
    set(RTPLAN_BUILT_WITH_DDS TRUE)
  endif()
  set_target_properties(rtplan_host PROPERTIES EXPORT_NAME host)
  list(APPEND rtplan_export_targets rtplan_host)
  if(TARGET rtplan_dds)
    # The DDS transport: its headers beside the host's, the generated message headers below.
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/host/dds DESTINATION ${RTPLAN_HOST_INCLUDE} COMPONENT dev
            FILES_MATCHING PATTERN "*.hpp" PATTERN "idl" EXCLUDE)
    install(DIRECTORY ${PROJECT_BINARY_DIR}/host/dds/ DESTINATION ${RTPLAN_HOST_INCLUDE}/dds/messages COMPONENT dev
            FILES_MATCHING PATTERN "*.h" PATTERN "CMakeFiles" EXCLUDE)
    set_target_properties(rtplan_dds PROPERTIES EXPORT_NAME dds)
    set_target_properties(rtplan_dds_msgs PROPERTIES EXPORT_NAME dds_messages)
    # The simulation's transport (rtplan::sim_transport), which needs the DDS adapter's headers.
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/host/sim/transport DESTINATION ${RTPLAN_HOST_INCLUDE}/sim COMPONENT dev
            FILES_MATCHING PATTERN "*.hpp")
    set_target_properties(rtplan_sim_transport PROPERTIES EXPORT_NAME sim_transport)
    list(APPEND rtplan_export_targets rtplan_dds rtplan_dds_msgs rtplan_sim_transport)
  endif()
  # The CLI (component cli).
  install(TARGETS rtplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
endif()

install(TARGETS ${rtplan_export_targets} EXPORT rtplanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT rtplanTargets NAMESPACE rtplan:: DESTINATION ${RTPLAN_CMAKE_DIR} COMPONENT dev)

# The package configuration records what this build was for: a consumer for another
# processor (an x86-64 project against an Arm install, or the reverse) fails to configure.
set(RTPLAN_BUILT_FOR_PROCESSOR ${CMAKE_SYSTEM_PROCESSOR})
set(RTPLAN_BUILT_WITH_HOST ${RTPLAN_BUILD_HOST})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rtplanConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/rtplanConfig.cmake INSTALL_DESTINATION ${RTPLAN_CMAKE_DIR})
# ARCH_INDEPENDENT: the processor check in rtplanConfig.cmake says what is wrong, where the
# version file would only report "not compatible".
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rtplanConfigVersion.cmake COMPATIBILITY SameMinorVersion
                                 ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/rtplanConfig.cmake ${PROJECT_BINARY_DIR}/rtplanConfigVersion.cmake
        DESTINATION ${RTPLAN_CMAKE_DIR} COMPONENT dev)

# pkg-config: the core (its flags: C++20 and no fused multiply-add, as every includer needs).
configure_file(${PROJECT_SOURCE_DIR}/cmake/rtplan.pc.in ${PROJECT_BINARY_DIR}/rtplan.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/rtplan.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)

# The Zephyr module as sources (ZEPHYR_EXTRA_MODULES=<prefix>/share/rtplan/zephyr-module).
set(RTPLAN_ZEPHYR_DIR ${CMAKE_INSTALL_DATADIR}/rtplan/zephyr-module)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/zephyr DESTINATION ${RTPLAN_ZEPHYR_DIR} COMPONENT dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include ${PROJECT_SOURCE_DIR}/core/private ${PROJECT_SOURCE_DIR}/core/src
        DESTINATION ${RTPLAN_ZEPHYR_DIR}/core COMPONENT dev)
install(FILES ${PROJECT_SOURCE_DIR}/core/sources.cmake ${PROJECT_SOURCE_DIR}/core/capacity_profiles.cmake
        DESTINATION ${RTPLAN_ZEPHYR_DIR}/core COMPONENT dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scene/include ${PROJECT_SOURCE_DIR}/scene/src DESTINATION ${RTPLAN_ZEPHYR_DIR}/scene COMPONENT dev)
# The scene runner (CONFIG_RTPLAN_SCENE_RUNNER, which the sample uses).
install(FILES ${PROJECT_SOURCE_DIR}/embedded/scene_runner.hpp ${PROJECT_SOURCE_DIR}/embedded/scene_runner.cpp
              ${PROJECT_SOURCE_DIR}/embedded/recorded_scene.hpp ${PROJECT_SOURCE_DIR}/embedded/recorded_scene.cpp
              ${PROJECT_SOURCE_DIR}/embedded/recorded_scenes.cpp
              ${PROJECT_SOURCE_DIR}/embedded/supervisor_cycles.hpp ${PROJECT_SOURCE_DIR}/embedded/supervisor_cycles.cpp
              ${PROJECT_SOURCE_DIR}/embedded/trajectory_hash.hpp ${PROJECT_SOURCE_DIR}/embedded/line.hpp DESTINATION ${RTPLAN_ZEPHYR_DIR}/embedded COMPONENT dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/embedded/data DESTINATION ${RTPLAN_ZEPHYR_DIR}/embedded COMPONENT dev)

# The Cyclone DDS configurations (one machine on loopback, two machines by unicast).
install(FILES ${PROJECT_SOURCE_DIR}/host/dds/cyclonedds_loopback.xml ${PROJECT_SOURCE_DIR}/host/dds/cyclonedds_two_hosts.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/rtplan/dds COMPONENT cli)

# Docs, the shipped scenario and its licence (component cli: what `rtplan demo` users read).
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT cli)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs COMPONENT cli)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rtplan/scenarios COMPONENT cli)

# Debian packages: rtplan-dev (library, headers, CMake and pkg-config files, Zephyr module),
# rtplan (the CLI, docs), python3-rtplan (the module). Shared-library dependencies come from
# dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME rtplan)
set(CPACK_PACKAGE_VENDOR "rtplan")
set(CPACK_PACKAGE_CONTACT "rtplan developers <rtplan@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Deterministic real-time Frenet trajectory planner")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_DEV_PACKAGE_NAME rtplan-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libyaml-cpp-dev, nlohmann-json3-dev, libpugixml-dev, cyclonedds-dev")
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_CLI_PACKAGE_NAME rtplan)
set(CPACK_DEBIAN_CLI_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-rtplan)
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "python3, python3-numpy")
# rtplan.campaign runs on Dask; the planner itself does not need it.
set(CPACK_DEBIAN_PYTHON_PACKAGE_RECOMMENDS "python3-distributed, rtplan")
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
set(CPACK_COMPONENTS_ALL dev cli)
if(TARGET rtplan_python)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
include(CPack)
