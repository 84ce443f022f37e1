# The IDL in idl/ is in the form rosidl writes (module <pkg> { module msg { struct T }}),
# which Fast DDS's `fastddsgen -typeros2` reads directly. rmw_cyclonedds_cpp names the same
# types <pkg>::msg::dds_::T_, so Cyclone's idlc gets a copy with the dds_ module and the
# trailing underscore added, and @final on every struct (XCDR1, as ROS 2 expects).
function(rtplan_cyclone_idl out_var out_dir)
  set(result "")
  foreach(src ${ARGN})
    get_filename_component(name ${src} NAME)
    file(READ ${src} text)
    string(REPLACE "module msg {" "module msg { module dds_ {" text "${text}")
    string(REPLACE "}; };  // msg" "}; }; };  // msg" text "${text}")
    string(REGEX REPLACE "struct ([A-Za-z0-9]+) {" "@final struct \\1_ {" text "${text}")
    string(REGEX REPLACE "([a-z_]+)::msg::([A-Za-z0-9]+)" "\\1::msg::dds_::\\2_" text "${text}")
    file(WRITE ${out_dir}/${name}.tmp "${text}")
    # Rewrite only on change, so that idlc and the build do not rerun for nothing.
    configure_file(${out_dir}/${name}.tmp ${out_dir}/${name} COPYONLY)
    list(APPEND result ${out_dir}/${name})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${src})
  endforeach()
  set(${out_var} ${result} PARENT_SCOPE)
endfunction()
