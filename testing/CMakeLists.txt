# SPDX-License-Identifier: BSD-3-Clause
# Support code shared by the tests and the benchmark (as VTK's Testing/): not installed.
# springblend_testing: generated shapes and a PLY reader on the solver's types, VTK-free, so the
# solver's tests stay VTK-free too.
add_library(springblend_testing STATIC TestShapes.cpp)
target_include_directories(springblend_testing PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(springblend_testing PUBLIC SpringBlend::Solver)

# springblend_testing_vtk: the same shapes as vtkPolyData, PLY reading through VTK, field data.
add_library(springblend_testing_vtk STATIC TestPolyData.cxx)
target_link_libraries(springblend_testing_vtk
  PUBLIC springblend_testing VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::IOPLY VTK::IOXML SpringBlend::Filters SpringBlend::IO)
