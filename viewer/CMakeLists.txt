# SPDX-License-Identifier: BSD-3-Clause
# Layer 4: the interactive viewer (GLFW window, VTK rendering through vtkGenericOpenGLRenderWindow).
find_package(glfw3 3.3 REQUIRED)
add_executable(springblend-viewer
  SpringBlendViewer.cxx
  BlendWorker.cxx
  DragBenchmark.cxx
  GlfwWindow.cxx
  SurfaceReading.cxx
  Viewer.cxx
  ViewerOptions.cxx
  ViewerScene.cxx)
target_link_libraries(springblend-viewer PRIVATE
  SpringBlend::Filters SpringBlend::IO glfw Eigen3::Eigen
  VTK::CommonCore VTK::FiltersSources VTK::IOImage VTK::IOLegacy VTK::IOPLY VTK::IOXML
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingAnnotation)
vtk_module_autoinit(TARGETS springblend-viewer
  MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
install(TARGETS springblend-viewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
