# SPDX-License-Identifier: BSD-3-Clause
# The VTK-free numerical core. Static and position independent: it is linked into the VTK
# module's shared library (and so into the Python package and the plugin) and into the tests.
# solver/src in wings, lowest first: each may use the ones before it, never one after it
# (solver/src/README.md; tests/house/solver_wings.py checks the includes).
add_library(springblend_solver STATIC
  src/geometry/BoundingVolumeHierarchy.cpp
  src/geometry/FastWindingNumber.cpp
  src/geometry/Geometry.cpp
  src/geometry/RigidMotion.cpp
  src/geometry/SelfIntersection.cpp
  src/energy/AreaTerm.cpp
  src/energy/Contact.cpp
  src/energy/InversionBarrier.cpp
  src/energy/SelfContact.cpp
  src/energy/SpringEnergy.cpp
  src/energy/SpringNetwork.cpp
  src/energy/TetrahedronDerivatives.cpp
  src/energy/VolumeTerm.cpp
  src/linalg/ConjugateGradient.cpp
  src/linalg/HessianAssembly.cpp
  src/linalg/Multigrid.cpp
  src/linalg/SparseCholesky.cpp
  src/linalg/SpringLaplacian.cpp
  src/equilibrium/EquilibriumSolver.cpp
  src/equilibrium/HessianInverse.cpp
  src/equilibrium/LineSearch.cpp
  src/equilibrium/NewtonIterations.cpp
  src/equilibrium/QuasiNewton.cpp
  src/network/Embedding.cpp
  src/network/Neighbourhood.cpp
  src/network/ShapeValidation.cpp
  src/network/ShellNetwork.cpp
  src/network/Tetrahedralize.cpp
  src/blend/Blend.cpp
  src/blend/BuiltNetwork.cpp
  src/blend/ContactContinuation.cpp
  src/blend/ConsistentRestLengths.cpp
  src/blend/GradientBlend.cpp
  src/blend/NetworkBuild.cpp
  src/blend/RigWeights.cpp
  src/blend/SpringBlender.cpp
  src/blend/WarmStarts.cpp)
add_library(SpringBlend::Solver ALIAS springblend_solver)
# Exported as SpringBlend::Solver, in the export set that vtk_module_build installs.
set_target_properties(springblend_solver PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME Solver)
target_include_directories(springblend_solver PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
# The private headers, named by their wing ("energy/InversionBarrier.h"), for the solver itself
# and for the tests of its units (SpringBlend::SolverInternals: in the build tree only, never
# installed).
add_library(springblend_solver_internals INTERFACE)
add_library(SpringBlend::SolverInternals ALIAS springblend_solver_internals)
target_include_directories(springblend_solver_internals INTERFACE
  "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_include_directories(springblend_solver PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(springblend_solver
  PUBLIC Eigen3::Eigen
  PRIVATE TetGen::TetGen ${CMAKE_DL_LIBS} # dlsym: OpenBLAS's thread count (BlasThreads.h)
  OpenMP::OpenMP_CXX) # every parallel part: one mechanism, sized by the machine's cores
# CHOLMOD where the top level found it and SPRINGBLEND_USE_CHOLMOD is on; else Eigen's
# SimplicialLLT.
if (SPRINGBLEND_CHOLMOD_ENABLED)
  target_compile_definitions(springblend_solver PRIVATE SPRINGBLEND_HAVE_CHOLMOD)
  target_link_libraries(springblend_solver PRIVATE CHOLMOD::CHOLMOD)
  # The single-precision factor on CHOLMOD's analysis (LAPACK's spotrf, BLAS's strsm/ssyrk).
  target_sources(springblend_solver PRIVATE src/linalg/SingleSupernodal.cpp)
endif ()
target_compile_options(springblend_solver PRIVATE -Wall -Wextra)

# <prefix>/lib/libspringblend_solver.a and <prefix>/include/springblend/ (Types.h, a folder per
# wing: springblend/blend/SpringBlender.h). A static library
# passes its private dependencies on: SpringBlendConfig.cmake finds TetGen (and CHOLMOD).
install(TARGETS springblend_solver
  EXPORT SpringBlend
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT development)
install(DIRECTORY include/springblend
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
  COMPONENT development
  FILES_MATCHING PATTERN "*.h")
