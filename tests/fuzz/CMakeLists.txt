# libFuzzer target (clang only: cmake -DCMAKE_CXX_COMPILER=clang++ -DSPRINGBLEND_ENABLE_FUZZING=ON).
if (NOT SPRINGBLEND_ENABLE_FUZZING)
  return ()
endif ()
add_executable(springblend_fuzz FuzzSpringBlender.cpp)
target_link_options(springblend_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(springblend_fuzz PRIVATE springblend_test_shapes)
