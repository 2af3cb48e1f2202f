# Tests, one folder per layer. Labels: solver, filters, python, plugin, viewer, install; realdata
# for the checks on ../shared/data (skipped where that folder is absent). The shapes and VTK
# helpers they share with the benchmark are in testing/.
set(SPRINGBLEND_TEST_DATA "${PROJECT_SOURCE_DIR}/examples/data")
get_filename_component(SPRINGBLEND_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
include(GoogleTest)
add_subdirectory(solver)
add_subdirectory(filters)
add_subdirectory(python)
add_subdirectory(realdata)
add_subdirectory(plugin)
add_subdirectory(viewer)
add_subdirectory(fuzz)

# The install tree works on its own (package import, launcher, bundled data).
add_test(NAME install
  COMMAND "${CMAKE_COMMAND}" -DBUILD=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_BINARY_DIR}/test-install
          -P "${CMAKE_CURRENT_SOURCE_DIR}/InstallTest.cmake")
set_tests_properties(install PROPERTIES LABELS "install")
