# SPDX-License-Identifier: BSD-3-Clause
vtk_module_add_module(SpringBlend::Filters
  CLASSES
    vtkSpringBlendFilter
    vtkBlendDistortionFilter
    vtkSpringNetworkFilter
  PRIVATE_CLASSES
    vtkSpringBlendChannels
    vtkSpringBlendConversion
    vtkSpringBlendObstacles
    vtkSpringBlendOutputs
    vtkSpringBlendRig
    vtkSpringNetworkData
  SOURCES
    vtkSpringBlendFilterProperties.cxx
  PRIVATE_HEADERS
    vtkSpringBlendFilterInternals.h
    vtkSpringBlendWeights.h)
vtk_module_link(SpringBlend::Filters PRIVATE SpringBlend::Solver)
