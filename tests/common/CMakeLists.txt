# Shapes shared by the C++ tests of every layer (VTK-free).
add_library(springblend_test_shapes STATIC TestShapes.cpp)
target_include_directories(springblend_test_shapes PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(springblend_test_shapes PUBLIC SpringBlend::Solver)
