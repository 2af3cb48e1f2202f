# SPDX-License-Identifier: BSD-3-Clause
add_executable(springblend_filter_tests TestSpringBlendFilter.cxx TestBlendDistortionFilter.cxx TestContact.cxx
  TestChannels.cxx TestShellFace.cxx TestSpringNetwork.cxx)
target_link_libraries(springblend_filter_tests PRIVATE
  SpringBlend::Filters springblend_testing_vtk VTK::IOPLY VTK::IOXML VTK::FiltersCore VTK::CommonCore
  GTest::gtest_main)
target_compile_definitions(springblend_filter_tests PRIVATE
  SPRINGBLEND_TEST_DATA="${SPRINGBLEND_TEST_DATA}"
  SPRINGBLEND_SHARED_DATA="${SPRINGBLEND_SHARED_DATA}")
gtest_discover_tests(springblend_filter_tests PROPERTIES LABELS "filters")
