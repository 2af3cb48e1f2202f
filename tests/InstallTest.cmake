# SPDX-License-Identifier: BSD-3-Clause
# Installs the build into a fresh prefix, then builds the standalone C++ example
# (examples/cpp) against the installed CMake package and runs it on the finger pair; with the
# Python package (WITH_PYTHON), checks that the installed package imports in /usr/bin/python3,
# that the installed launcher runs the demo, and writes USD with the installed usd-core.
#   cmake -DBUILD=... -DPREFIX=... -DSOURCE=... [-DGENERATOR=... -DCXX_COMPILER=...
#         -DBUILD_TYPE=... -DWITH_PYTHON=ON|OFF] -P InstallTest.cmake
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}"
  OUTPUT_QUIET RESULT_VARIABLE result)
if (result)
  message(FATAL_ERROR "install failed: ${result}")
endif ()

# find_package(SpringBlend) from the prefix alone: a fresh build folder outside it.
set(example_build "${PREFIX}-example")
file(REMOVE_RECURSE "${example_build}")
set(configure_args -S "${SOURCE}/examples/cpp" -B "${example_build}"
  "-DCMAKE_PREFIX_PATH=${PREFIX}")
if (GENERATOR)
  list(APPEND configure_args -G "${GENERATOR}")
endif ()
if (CXX_COMPILER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif ()
if (BUILD_TYPE)
  list(APPEND configure_args "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" ${configure_args}
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (result)
  message(FATAL_ERROR "examples/cpp did not configure against ${PREFIX}: ${result}\n${out}\n${err}")
endif ()
file(STRINGS "${example_build}/CMakeCache.txt" package_dir REGEX "^SpringBlend_DIR:")
if (NOT package_dir STREQUAL "SpringBlend_DIR:PATH=${PREFIX}/lib/cmake/SpringBlend")
  message(FATAL_ERROR "examples/cpp found SpringBlend elsewhere than the prefix: ${package_dir}")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${example_build}"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (result)
  message(FATAL_ERROR "examples/cpp did not build against ${PREFIX}: ${result}\n${out}\n${err}")
endif ()
set(finger "${SOURCE}/examples/data/finger")
execute_process(
  COMMAND "${example_build}/springblend_example_pipeline" "${finger}/finger0.ply"
          "${finger}/finger1.ply" "${example_build}/blend.vtu"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (result OR NOT out MATCHES "converged: 1" OR NOT EXISTS "${example_build}/blend.vtu")
  message(FATAL_ERROR "the example built against the prefix failed: ${result}\n${out}\n${err}")
endif ()
message(STATUS "examples/cpp builds against ${PREFIX} and runs: ${out}")

if (NOT WITH_PYTHON)
  return ()
endif ()
execute_process(
  COMMAND "${CMAKE_COMMAND}" -E env "PYTHONPATH=${PREFIX}/lib/python3/dist-packages"
          /usr/bin/python3 -c "import springblend, os; f = springblend.vtkSpringBlendFilter(); print(os.path.dirname(springblend.__file__))"
  OUTPUT_VARIABLE where RESULT_VARIABLE result)
if (result OR NOT where MATCHES "^${PREFIX}")
  message(FATAL_ERROR "the installed package did not import from the prefix: ${result} ${where}")
endif ()
execute_process(COMMAND "${PREFIX}/bin/springblend" demo --steps 1 -o "${PREFIX}/demo"
  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (result OR NOT EXISTS "${PREFIX}/demo/blend.pvd")
  message(FATAL_ERROR "the installed springblend demo failed: ${result}\n${out}\n${err}")
endif ()
# The USD output's package (usd-core), installed beside the package where the build has it.
if (EXISTS "${BUILD}/python-packages/pxr")
  set(finger "${SOURCE}/examples/data/finger")
  execute_process(COMMAND "${PREFIX}/bin/springblend" blend "${finger}/finger0.ply"
            "${finger}/finger1.ply" --alpha 0.5 -o "${PREFIX}/blend.usda"
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (result OR NOT EXISTS "${PREFIX}/blend.usda")
    message(FATAL_ERROR "the installed springblend did not write USD: ${result}\n${out}\n${err}")
  endif ()
endif ()
message(STATUS "installed package and launcher work from ${PREFIX}")
