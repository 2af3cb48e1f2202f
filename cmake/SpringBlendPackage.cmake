# SPDX-License-Identifier: BSD-3-Clause
# SpringBlend's CMake package: SpringBlendConfig.cmake, its version file and the Find modules
# next to the export (SpringBlend-targets.cmake) that vtk_module_build installs into
# <prefix>/lib/cmake/SpringBlend. Included by the top level after vtk_module_build.
include(CMakePackageConfigHelpers)
set(springblend_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/SpringBlend")
set(springblend_package_dir "${CMAKE_BINARY_DIR}/CMakeFiles/SpringBlendPackage")

# The VTK modules the exported SpringBlend::Filters and SpringBlend::IO link (their vtk.module's
# DEPENDS and PRIVATE_DEPENDS), for the config's find_dependency(VTK).
set(SPRINGBLEND_VTK_COMPONENTS)
foreach (springblend_module IN ITEMS SpringBlend::Filters SpringBlend::IO)
  get_target_property(springblend_vtk_depends ${springblend_module}
    INTERFACE_vtk_module_depends)
  get_target_property(springblend_vtk_private_depends ${springblend_module}
    INTERFACE_vtk_module_private_depends)
  list(APPEND SPRINGBLEND_VTK_COMPONENTS
    ${springblend_vtk_depends} ${springblend_vtk_private_depends})
endforeach ()
list(FILTER SPRINGBLEND_VTK_COMPONENTS INCLUDE REGEX "^VTK::")
list(TRANSFORM SPRINGBLEND_VTK_COMPONENTS REPLACE "^VTK::" "")
list(REMOVE_DUPLICATES SPRINGBLEND_VTK_COMPONENTS)
list(JOIN SPRINGBLEND_VTK_COMPONENTS " " SPRINGBLEND_VTK_COMPONENTS)

configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/SpringBlendConfig.cmake.in"
  "${springblend_package_dir}/SpringBlendConfig.cmake"
  INSTALL_DESTINATION "${springblend_cmake_destination}")
write_basic_package_version_file("${springblend_package_dir}/SpringBlendConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(
  FILES
    "${springblend_package_dir}/SpringBlendConfig.cmake"
    "${springblend_package_dir}/SpringBlendConfigVersion.cmake"
    "${CMAKE_CURRENT_LIST_DIR}/FindTetGen.cmake"
    "${CMAKE_CURRENT_LIST_DIR}/FindCHOLMOD.cmake"
  DESTINATION "${springblend_cmake_destination}"
  COMPONENT development)
