# DDS adapter on Eclipse Cyclone DDS (C API): `rtplan node`, `rtplan sim --dds`, `rtplan bench --dds`.
# Topics and types are ROS 2 wire-compatible (see README.md here).
find_package(CycloneDDS REQUIRED)
include(ros_idl.cmake)

set(rtplan_idl builtin_interfaces std_msgs geometry_msgs nav_msgs diagnostic_msgs autoware_planning_msgs autoware_perception_msgs rtplan_msgs)
set(rtplan_idl_files "")
foreach(name ${rtplan_idl})
  list(APPEND rtplan_idl_files ${CMAKE_CURRENT_SOURCE_DIR}/idl/${name}.idl)
endforeach()
set(RTPLAN_ROS_IDL_FILES ${rtplan_idl_files} CACHE INTERNAL "ROS-form IDL of rtplan's topics")
rtplan_cyclone_idl(cyclone_idl ${CMAKE_CURRENT_BINARY_DIR} ${rtplan_idl_files})
idlc_generate(TARGET rtplan_dds_types FILES ${cyclone_idl} DEFAULT_EXTENSIBILITY final)

add_library(rtplan_dds STATIC message_codec.cpp message_buffers.cpp node_core.cpp dds_entities.cpp input_readers.cpp node_runner.cpp supervisor_core.cpp supervisor_runner.cpp path_speed_cap.cpp diagnostic_array.cpp stamp_check.cpp)
# The generated message types as a library of their own (idlc_generate gives an interface
# target whose sources and headers live in this build tree): what the install exports.
add_library(rtplan_dds_msgs STATIC)
target_link_libraries(rtplan_dds_msgs PRIVATE $<BUILD_INTERFACE:rtplan_dds_types> PUBLIC CycloneDDS::ddsc)
target_include_directories(rtplan_dds_msgs PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>
                           $<INSTALL_INTERFACE:include/rtplan-host/dds/messages>)
target_include_directories(rtplan_dds PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
                           $<INSTALL_INTERFACE:include/rtplan-host>)
target_link_libraries(rtplan_dds PUBLIC rtplan::core rtplan::host rtplan_dds_msgs CycloneDDS::ddsc PRIVATE rtplan::scene rtplan::warnings)
add_library(rtplan::dds ALIAS rtplan_dds)
