add_executable(springblend_solver_tests
  TestBlend.cpp
  TestEnergy.cpp
  TestEquilibrium.cpp
  TestNetwork.cpp
  TestBlender.cpp
  TestShapes.cpp)
target_link_libraries(springblend_solver_tests PRIVATE SpringBlend::Solver GTest::gtest_main)
target_compile_definitions(springblend_solver_tests PRIVATE
  SPRINGBLEND_TEST_DATA="${SPRINGBLEND_TEST_DATA}")
include(GoogleTest)
gtest_discover_tests(springblend_solver_tests PROPERTIES LABELS "solver")
