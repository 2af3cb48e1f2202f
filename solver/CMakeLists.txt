# The VTK-free numerical core. Static and position independent: it is linked into the VTK
# module's shared library (and so into the Python package and the plugin) and into the tests.
add_library(springblend_solver STATIC
  src/Blend.cpp
  src/ConjugateGradient.cpp
  src/Contact.cpp
  src/ContactContinuation.cpp
  src/Embedding.cpp
  src/EquilibriumSolver.cpp
  src/Geometry.cpp
  src/HessianAssembly.cpp
  src/LineSearch.cpp
  src/RigidMotion.cpp
  src/ShapeValidation.cpp
  src/SparseCholesky.cpp
  src/SpringBlender.cpp
  src/SpringEnergy.cpp
  src/SpringNetwork.cpp
  src/Tetrahedralize.cpp
  src/WarmStarts.cpp)
add_library(SpringBlend::Solver ALIAS springblend_solver)
set_target_properties(springblend_solver PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(springblend_solver PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>")
target_link_libraries(springblend_solver
  PUBLIC Eigen3::Eigen
  PRIVATE TetGen::TetGen CHOLMOD::CHOLMOD)
target_compile_options(springblend_solver PRIVATE -Wall -Wextra)
target_compile_definitions(springblend_solver PRIVATE SPRINGBLEND_HAVE_CHOLMOD)
