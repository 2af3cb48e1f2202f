add_executable(springblend_bench SpringBlendBenchmark.cxx)
# The generated shapes and VTK helpers of the tests (tests/common, tests/filters).
target_include_directories(springblend_bench PRIVATE "${PROJECT_SOURCE_DIR}/tests/filters")
target_link_libraries(springblend_bench PRIVATE
  SpringBlend::Filters springblend_test_shapes VTK::IOPLY)
