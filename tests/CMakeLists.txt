set(SPRINGBLEND_TEST_DATA "${PROJECT_SOURCE_DIR}/examples/data")
add_subdirectory(solver)
