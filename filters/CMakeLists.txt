vtk_module_add_module(SpringBlend::Filters
  CLASSES
    vtkSpringBlendFilter
    vtkBlendDistortionFilter
    vtkSpringBlendOBJReader
    vtkSpringBlendOBJWriter
  PRIVATE_CLASSES
    vtkSpringBlendConversion
    vtkSpringBlendObstacles)
vtk_module_link(SpringBlend::Filters PRIVATE SpringBlend::Solver)
