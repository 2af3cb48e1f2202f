# Installs the build into a fresh prefix and checks that the installed package imports in
# /usr/bin/python3 and that the installed launcher runs the demo.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}"
  OUTPUT_QUIET RESULT_VARIABLE result)
if (result)
  message(FATAL_ERROR "install failed: ${result}")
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
message(STATUS "installed package and launcher work from ${PREFIX}")
