# SPDX-License-Identifier: BSD-3-Clause
# Tests, one folder per layer. Labels: solver, filters, python, plugin, viewer, install; realdata
# for the checks on ../shared/data (skipped where that folder is absent). The shapes and VTK
# helpers they share with the benchmark are in testing/.
set(SPRINGBLEND_TEST_DATA "${PROJECT_SOURCE_DIR}/examples/data")
get_filename_component(SPRINGBLEND_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
include(GoogleTest)
add_subdirectory(solver)
add_subdirectory(filters)
# The tests of a part that is not built (SPRINGBLEND_BUILD_*, or its dependency missing) are
# skipped with it.
if (SPRINGBLEND_PYTHON_ENABLED)
  add_subdirectory(python)
endif ()
add_subdirectory(realdata)
if (SPRINGBLEND_PLUGIN_ENABLED)
  add_subdirectory(plugin)
endif ()
if (SPRINGBLEND_VIEWER_ENABLED)
  add_subdirectory(viewer)
endif ()
add_subdirectory(fuzz)

# The install tree works on its own: the C++ example builds against the installed CMake
# package (find_package(SpringBlend)) and runs; with the Python package, the package imports
# and the installed launcher runs the demo.
add_test(NAME install
  COMMAND "${CMAKE_COMMAND}"
          -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_BINARY_DIR}/test-install
          -DSOURCE=${PROJECT_SOURCE_DIR} -DGENERATOR=${CMAKE_GENERATOR}
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -DWITH_PYTHON=${SPRINGBLEND_PYTHON_ENABLED}
          -P "${CMAKE_CURRENT_SOURCE_DIR}/InstallTest.cmake")
set_tests_properties(install PROPERTIES LABELS "install" TIMEOUT 600)
