# SPDX-License-Identifier: BSD-3-Clause
add_executable(springblend_realdata_tests TestRealData.cxx TestRealDataShell.cxx
  TestRealDataSelfContact.cxx)
target_include_directories(springblend_realdata_tests PRIVATE "${PROJECT_SOURCE_DIR}/tests/filters")
target_link_libraries(springblend_realdata_tests PRIVATE
  SpringBlend::Filters springblend_testing_vtk VTK::IOPLY VTK::CommonMath GTest::gtest_main)
target_compile_definitions(springblend_realdata_tests PRIVATE
  SPRINGBLEND_SHARED_DATA="${SPRINGBLEND_SHARED_DATA}")
gtest_discover_tests(springblend_realdata_tests PROPERTIES LABELS "realdata")
