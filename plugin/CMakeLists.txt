# SPDX-License-Identifier: BSD-3-Clause
# The ParaView plugin: server-manager XML over the SpringBlend::Filters and SpringBlend::IO
# modules that the top level already builds (ParaView's ComplexPluginArchitecture pattern).
# Listing the modules under MODULES, without MODULE_FILES, makes paraview_add_plugin wrap those
# same libraries for ParaView's client-server layer instead of building second copies of them.
paraview_add_plugin(SpringBlend
  VERSION             "0.1"
  MODULES             SpringBlend::Filters SpringBlend::IO
  SERVER_MANAGER_XML  SpringBlend.xml)

# ParaView puts the plugin in <library output dir>/paraview-plugins/SpringBlend/. In the build
# tree it goes to build/paraview-plugins/SpringBlend/SpringBlend.so, where the tests and the
# README point; the install keeps ParaView's layout, <prefix>/lib/paraview-plugins/SpringBlend/,
# with an RPATH to <prefix>/lib.
set_target_properties(SpringBlend PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/paraview-plugins/SpringBlend")
