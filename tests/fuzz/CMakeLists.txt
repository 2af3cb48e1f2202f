# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer target (clang only: cmake -DCMAKE_CXX_COMPILER=clang++ -DSPRINGBLEND_ENABLE_FUZZING=ON).
if (NOT SPRINGBLEND_ENABLE_FUZZING)
  return ()
endif ()
add_executable(springblend_fuzz FuzzSpringBlender.cpp)
target_link_options(springblend_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(springblend_fuzz PRIVATE springblend_testing)

# The same for the VTK filter: vtkPolyData inputs with the faults users feed in.
add_executable(springblend_filter_fuzz FuzzSpringBlendFilter.cxx)
target_link_options(springblend_filter_fuzz PRIVATE -fsanitize=fuzzer)
target_include_directories(springblend_filter_fuzz PRIVATE "${PROJECT_SOURCE_DIR}/tests/filters")
target_link_libraries(springblend_filter_fuzz PRIVATE
  springblend_testing_vtk SpringBlend::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOPLY)
