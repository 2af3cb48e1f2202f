# SpringBlend: one configure builds the VTK-free solver, the VTK module SpringBlend::Filters
# with its Python package `springblend`, the ParaView plugin, the viewer and the tests.
cmake_minimum_required(VERSION 3.16)
project(SpringBlend VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries (the ParaView plugin must be a loadable .so)" ON)
option(BUILD_TESTING "Build the tests" ON)
# The benchmark needs no GoogleTest, only testing/; by default it comes with the tests, as before.
option(SPRINGBLEND_BUILD_BENCHMARKS "Build the benchmark bench/springblend_bench" ${BUILD_TESTING})
option(SPRINGBLEND_ENABLE_SANITIZERS "Build with AddressSanitizer and UBSan" OFF)
option(SPRINGBLEND_ENABLE_FUZZING "Build the libFuzzer target (needs clang)" OFF)

if (SPRINGBLEND_ENABLE_FUZZING)
  # Coverage instrumentation for libFuzzer everywhere; the fuzz target links the fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()
if (SPRINGBLEND_ENABLE_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()

# ParaView's CMake package needs MPI's C component found first, and GNUInstallDirs before
# vtk_module_build (its destinations must be relative).
find_package(MPI COMPONENTS C)
# Only the components SpringBlend uses: asking for all of ParaView would require the
# development packages of every third-party library ParaView's VTK was built with (HDF5, ...).
# RemotingClientServerStream, WrapClientServer and ProcessXML are what paraview_add_plugin uses
# to wrap the module for ParaView's client-server layer and embed the XML.
find_package(ParaView REQUIRED COMPONENTS
  RemotingCore RemotingServerManager RemotingClientServerStream WrapClientServer ProcessXML)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc FiltersCore FiltersSources IOCore
  IOImage IOPLY IOXML IOLegacy RenderingCore RenderingOpenGL2 RenderingFreeType
  RenderingAnnotation
  Python PythonInterpreter WrapPython)
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Installed binaries find the installed libraries wherever the prefix is: bin/, lib/ and the
# Python package (lib/python3/dist-packages/springblend/).
set(CMAKE_INSTALL_RPATH "$ORIGIN" "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}" "$ORIGIN/../../..")
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TetGen REQUIRED)
find_package(CHOLMOD REQUIRED)

if (BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
endif ()

# Layer 1: the numerical core, no VTK.
add_subdirectory(solver)

# Layer 2: the VTK module and its Python wrapping.
vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/filters/vtk.module"
  REQUEST_MODULES  SpringBlend::Filters
  PROVIDES_MODULES springblend_modules
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES             ${springblend_modules}
  INSTALL_EXPORT      SpringBlend
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/SpringBlend"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/springblend"
  VERSION             "${PROJECT_VERSION}")

find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Debian's layout, so that /usr/bin/python3 finds an installed package under the prefix.
set(SPRINGBLEND_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
vtk_module_wrap_python(
  MODULES             ${springblend_modules}
  PYTHON_PACKAGE      springblend
  MODULE_DESTINATION  "${SPRINGBLEND_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF
  TARGET              SpringBlend::Python)
add_subdirectory(python)

# Layer 3: the ParaView plugin (XML over the same module: ComplexPluginArchitecture).
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin"
  PROVIDES_PLUGINS  springblend_plugins
  REQUIRES_MODULES  springblend_plugin_modules
  ENABLE_BY_DEFAULT ON)
foreach (springblend_module IN LISTS springblend_plugin_modules)
  if (NOT TARGET "${springblend_module}")
    message(FATAL_ERROR "The SpringBlend plugin needs the ${springblend_module} module.")
  endif ()
endforeach ()
# This ParaView is built with Qt, so paraview_add_plugin also compiles the XML documentation
# into the plugin (ParaView's Help shows it), which needs xmlpatterns (qtxmlpatterns5-dev-tools)
# and Qt5 Help's qhelpgenerator (qttools5-dev). Without them, build the plugin without it.
find_package(Qt5 QUIET COMPONENTS Help)
find_program(SPRINGBLEND_XMLPATTERNS NAMES xmlpatterns-qt5 xmlpatterns
  HINTS "${Qt5_DIR}/../../../bin" "${Qt5_DIR}/../../../libexec/qt5/bin")
mark_as_advanced(SPRINGBLEND_XMLPATTERNS)
if (PARAVIEW_USE_QT AND Qt5Help_FOUND AND SPRINGBLEND_XMLPATTERNS)
  set(springblend_plugin_no_docs OFF)
else ()
  set(springblend_plugin_no_docs ON)
endif ()
# Install: <prefix>/lib/paraview-plugins/SpringBlend/SpringBlend.so, with an RPATH to <prefix>/lib
# (ADD_INSTALL_RPATHS, on by default). Build tree: plugin/CMakeLists.txt sets the plugin's
# LIBRARY_OUTPUT_DIRECTORY to build/paraview-plugins/SpringBlend/ (ParaView alone would put it
# under build/lib/paraview-plugins/SpringBlend/, the install layout).
paraview_plugin_build(
  PLUGINS                   ${springblend_plugins}
  RUNTIME_DESTINATION       "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION       "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY      "paraview-plugins"
  DISABLE_XML_DOCUMENTATION ${springblend_plugin_no_docs})

# Layer 4: the interactive viewer.
add_subdirectory(viewer)

add_subdirectory(examples)

# testing/: the shapes and VTK helpers that the tests and the benchmark share.
if (BUILD_TESTING OR SPRINGBLEND_BUILD_BENCHMARKS)
  add_subdirectory(testing)
endif ()
if (BUILD_TESTING)
  add_subdirectory(tests)
endif ()
if (SPRINGBLEND_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif ()
