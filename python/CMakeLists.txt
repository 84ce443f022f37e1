# The Python package `rtplan`: the pybind11 extension `rtplan._rtplan` and the package's
# pure-Python files (python/rtplan/), put together in build/python/rtplan/ so that
# `PYTHONPATH=build/python python3 -c "import rtplan"` works from the build tree.
# Debian's interpreter: its python3-numpy, -pytest and -matplotlib are the ones installed
# (a machine may also have another python3 first on PATH).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(rtplan_python MODULE rtplan_module.cpp)
set_target_properties(rtplan_python PROPERTIES OUTPUT_NAME _rtplan LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/rtplan)
target_link_libraries(rtplan_python PRIVATE rtplan::host rtplan::warnings)
# pybind11 links its modules with a plain -flto, which makes GCC's lto-wrapper note "using
# serial compilation of N LTRANS jobs" at every build; the jobserver's count says the same
# thing without the note.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_link_options(rtplan_python PRIVATE -flto=auto)
endif()
# The package's Python files, copied beside the extension (configure_file re-copies on change).
set(RTPLAN_PY_FILES __init__.py campaign.py)
foreach(f IN LISTS RTPLAN_PY_FILES)
  configure_file(rtplan/${f} ${CMAKE_BINARY_DIR}/python/rtplan/${f} COPYONLY)
endforeach()
# Debian's layout for a package of every Python 3 (python3-rtplan).
install(TARGETS rtplan_python LIBRARY DESTINATION lib/python3/dist-packages/rtplan COMPONENT python)
list(TRANSFORM RTPLAN_PY_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/rtplan/)
install(FILES ${RTPLAN_PY_FILES} DESTINATION lib/python3/dist-packages/rtplan COMPONENT python)

if(RTPLAN_BUILD_TESTS)
  enable_testing()
  # pytest on the package in the build tree (`make test` also checks the pip install).
  add_test(NAME python.pytest COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;RTPLAN_CLI=$<TARGET_FILE:rtplan>;MPLBACKEND=Agg")
endif()
