# SPDX-License-Identifier: BSD-3-Clause
add_executable(springblend_solver_tests
  TestBlend.cpp
  TestBlender.cpp
  TestConsistentRestLengths.cpp
  TestEnergy.cpp
  TestEquilibrium.cpp
  TestGradientBlend.cpp
  TestHessian.cpp
  TestMultigrid.cpp
  TestNetwork.cpp
  TestRig.cpp
  TestSelfContact.cpp
  TestShell.cpp
  TestWarmStarts.cpp
  TestWindingNumber.cpp)
target_link_libraries(springblend_solver_tests PRIVATE springblend_testing GTest::gtest_main)
# TestHessian.cpp tests the solver's private units (Hessian assembly, CG, rigid motions).
target_link_libraries(springblend_solver_tests PRIVATE SpringBlend::SolverInternals
  OpenMP::OpenMP_CXX) # the factor on 1 to 4 threads (TestMultigrid.cpp)
target_compile_definitions(springblend_solver_tests PRIVATE
  SPRINGBLEND_TEST_DATA="${SPRINGBLEND_TEST_DATA}")
gtest_discover_tests(springblend_solver_tests PROPERTIES LABELS "solver")
