add_executable(springblend_solver_tests
  TestBlend.cpp
  TestBlender.cpp
  TestEnergy.cpp
  TestEquilibrium.cpp
  TestNetwork.cpp)
target_link_libraries(springblend_solver_tests PRIVATE springblend_testing GTest::gtest_main)
target_compile_definitions(springblend_solver_tests PRIVATE
  SPRINGBLEND_TEST_DATA="${SPRINGBLEND_TEST_DATA}")
gtest_discover_tests(springblend_solver_tests PROPERTIES LABELS "solver")
