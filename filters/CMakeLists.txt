# SPDX-License-Identifier: BSD-3-Clause
vtk_module_add_module(SpringBlend::Filters
  CLASSES
    vtkSpringBlendFilter
    vtkBlendDistortionFilter
  PRIVATE_CLASSES
    vtkSpringBlendChannels
    vtkSpringBlendConversion
    vtkSpringBlendObstacles
    vtkSpringBlendOutputs
    vtkSpringBlendRig
  SOURCES
    vtkSpringBlendFilterProperties.cxx
  PRIVATE_HEADERS
    vtkSpringBlendFilterInternals.h
    vtkSpringBlendWeights.h)
vtk_module_link(SpringBlend::Filters PRIVATE SpringBlend::Solver)
