# SPDX-License-Identifier: BSD-3-Clause
# The benchmark (springblend_bench): built with SPRINGBLEND_BUILD_BENCHMARKS, which follows
# BUILD_TESTING unless set. It uses the shapes and VTK helpers of testing/, never tests/.
add_executable(springblend_bench SpringBlendBenchmark.cxx)
target_link_libraries(springblend_bench PRIVATE
  SpringBlend::Filters springblend_testing_vtk VTK::IOPLY)

# What self-contact costs (issue 18): on the solver alone, with the shapes of testing/.
add_executable(springblend_selfcontact_bench SelfContactBenchmark.cxx)
target_link_libraries(springblend_selfcontact_bench PRIVATE springblend_testing)
