# The C++ example, built with the project (and run by the tests).
add_executable(springblend_example_pipeline cpp/BlendPipeline.cxx)
target_link_libraries(springblend_example_pipeline PRIVATE
  SpringBlend::Filters VTK::IOPLY VTK::IOXML)
