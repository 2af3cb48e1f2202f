# SPDX-License-Identifier: BSD-3-Clause
# The VTK-free numerical core. Static and position independent: it is linked into the VTK
# module's shared library (and so into the Python package and the plugin) and into the tests.
add_library(springblend_solver STATIC
  src/Blend.cpp
  src/BoundingVolumeHierarchy.cpp
  src/ConjugateGradient.cpp
  src/Contact.cpp
  src/ContactContinuation.cpp
  src/Embedding.cpp
  src/FastWindingNumber.cpp
  src/EquilibriumSolver.cpp
  src/Geometry.cpp
  src/HessianAssembly.cpp
  src/InversionBarrier.cpp
  src/HessianInverse.cpp
  src/LineSearch.cpp
  src/Multigrid.cpp
  src/NetworkBuild.cpp
  src/NewtonIterations.cpp
  src/QuasiNewton.cpp
  src/RigWeights.cpp
  src/RigidMotion.cpp
  src/SelfContact.cpp
  src/SelfIntersection.cpp
  src/ShapeValidation.cpp
  src/SparseCholesky.cpp
  src/SpringBlender.cpp
  src/SpringEnergy.cpp
  src/SpringLaplacian.cpp
  src/ShellNetwork.cpp
  src/SpringNetwork.cpp
  src/Tetrahedralize.cpp
  src/TetrahedronDerivatives.cpp
  src/VolumeTerm.cpp
  src/WarmStarts.cpp)
add_library(SpringBlend::Solver ALIAS springblend_solver)
# Exported as SpringBlend::Solver, in the export set that vtk_module_build installs.
set_target_properties(springblend_solver PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME Solver)
target_include_directories(springblend_solver PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(springblend_solver
  PUBLIC Eigen3::Eigen
  PRIVATE TetGen::TetGen ${CMAKE_DL_LIBS} # dlsym: OpenBLAS's thread count (SparseCholesky.cpp)
  Threads::Threads) # the multigrid's Galerkin products on two threads (Multigrid.cpp)
# CHOLMOD where the top level found it and SPRINGBLEND_USE_CHOLMOD is on; else Eigen's
# SimplicialLLT.
if (SPRINGBLEND_CHOLMOD_ENABLED)
  target_compile_definitions(springblend_solver PRIVATE SPRINGBLEND_HAVE_CHOLMOD)
  target_link_libraries(springblend_solver PRIVATE CHOLMOD::CHOLMOD)
  # The single-precision factor on CHOLMOD's analysis (LAPACK's spotrf, BLAS's strsm/ssyrk).
  target_sources(springblend_solver PRIVATE src/SingleSupernodal.cpp)
endif ()
target_compile_options(springblend_solver PRIVATE -Wall -Wextra)

# <prefix>/lib/libspringblend_solver.a and <prefix>/include/springblend/*.h. A static library
# passes its private dependencies on: SpringBlendConfig.cmake finds TetGen (and CHOLMOD).
install(TARGETS springblend_solver
  EXPORT SpringBlend
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT development)
install(DIRECTORY include/springblend
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
  COMPONENT development
  FILES_MATCHING PATTERN "*.h")
