add_executable(springblend_bench SpringBlendBenchmark.cxx)
target_link_libraries(springblend_bench PRIVATE SpringBlend::Filters VTK::IOPLY)
