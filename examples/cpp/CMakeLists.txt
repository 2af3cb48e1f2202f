# SPDX-License-Identifier: BSD-3-Clause
# The C++ pipeline example, a standalone project against an installed SpringBlend:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=<prefix>
# The project's own build includes it too (examples/CMakeLists.txt), with its targets.
cmake_minimum_required(VERSION 3.16)
project(SpringBlendExamplePipeline LANGUAGES CXX)

if (NOT TARGET SpringBlend::Filters)
  find_package(SpringBlend REQUIRED)
endif ()
find_package(VTK REQUIRED COMPONENTS IOPLY IOXML)

add_executable(springblend_example_pipeline BlendPipeline.cxx)
target_compile_features(springblend_example_pipeline PRIVATE cxx_std_17)
target_link_libraries(springblend_example_pipeline PRIVATE
  SpringBlend::Filters VTK::IOPLY VTK::IOXML)
