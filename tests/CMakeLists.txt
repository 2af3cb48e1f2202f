# Tests, one folder per layer. Labels: solver, filters, python, examples; realdata for the
# checks on ../shared/data (skipped where that folder is absent).
set(SPRINGBLEND_TEST_DATA "${PROJECT_SOURCE_DIR}/examples/data")
get_filename_component(SPRINGBLEND_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
include(GoogleTest)
add_subdirectory(common)
add_subdirectory(solver)
add_subdirectory(filters)
add_subdirectory(python)
