# SPDX-License-Identifier: BSD-3-Clause
# SpringBlend::IO: the files and messages around the filters, used by the command line, the
# Python package, the plugin, the viewer and the tests; it needs nothing of SpringBlend::Filters.
vtk_module_add_module(SpringBlend::IO
  CLASSES
    vtkSpringBlendOBJReader
    vtkSpringBlendOBJWriter
    vtkSpringBlendOFFReader
    vtkSpringBlendOFFWriter
    vtkSpringBlendOutputWindow
    vtkSpringBlendSurfaceReader
  PRIVATE_CLASSES
    vtkSpringBlendSurfaceFile)
