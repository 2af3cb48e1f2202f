# SPDX-License-Identifier: BSD-3-Clause
# SpringBlend: one configure builds the VTK-free solver, the VTK modules SpringBlend::Filters
# and SpringBlend::IO with their Python package `springblend`, the ParaView plugin, the viewer and the tests. The
# plugin, the viewer and the Python package are each skipped, with a message, where their
# dependency is missing; the solver and the module install a CMake package (SpringBlendConfig).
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
option(SPRINGBLEND_BUILD_PLUGIN "Build the ParaView plugin (needs ParaView's Remoting modules)" ON)
option(SPRINGBLEND_BUILD_VIEWER "Build the interactive viewer (needs GLFW 3.3)" ON)
option(SPRINGBLEND_BUILD_PYTHON "Build the Python package (needs VTK's Python wrapping)" ON)
option(SPRINGBLEND_USE_CHOLMOD "Factor with CHOLMOD where found (else Eigen's SimplicialLLT)" ON)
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
# to wrap the module for ParaView's client-server layer and embed the XML. They are optional
# components, so that a ParaView without them skips the plugin instead of failing here.
set(springblend_paraview_components
  RemotingCore RemotingServerManager RemotingClientServerStream WrapClientServer ProcessXML)
set(SPRINGBLEND_PLUGIN_ENABLED OFF)
if (SPRINGBLEND_BUILD_PLUGIN)
  find_package(ParaView QUIET OPTIONAL_COMPONENTS ${springblend_paraview_components})
  set(springblend_paraview_missing)
  foreach (component IN LISTS springblend_paraview_components)
    if (NOT ParaView_${component}_FOUND)
      list(APPEND springblend_paraview_missing ${component})
    endif ()
  endforeach ()
  if (NOT ParaView_FOUND)
    message(STATUS "SpringBlend: skipping the ParaView plugin: ParaView was not found "
      "(set ParaView_DIR; Debian: paraview-dev)")
  elseif (springblend_paraview_missing)
    list(JOIN springblend_paraview_missing ", " springblend_paraview_missing)
    message(STATUS "SpringBlend: skipping the ParaView plugin: ParaView ${ParaView_VERSION} "
      "lacks the components ${springblend_paraview_missing}")
  else ()
    set(SPRINGBLEND_PLUGIN_ENABLED ON)
  endif ()
endif ()
# VTK, without the plugin too. Debian 12 has VTK 9 only inside ParaView's SDK
# (<ParaView_DIR>/vtk; libvtk9-dev conflicts with python3-paraview), and ParaView's package
# finds that VTK first, whatever components it is asked for, and sets VTK_DIR. So without the
# plugin, ParaView is found for one light component (VTKExtensionsCore: VTK's core modules
# only) just to reach its VTK; find_package(ParaView) without components would ask for every
# VTK module and fail on missing -dev packages (HDF5, ...). Where no ParaView is installed, or
# VTK_DIR is given, the find_package(VTK) below finds a standalone VTK 9 instead.
if (NOT SPRINGBLEND_PLUGIN_ENABLED AND NOT VTK_DIR)
  find_package(ParaView QUIET OPTIONAL_COMPONENTS VTKExtensionsCore)
endif ()
# What the module, the tests and the examples need; the viewer's rendering modules and the
# Python wrapping are optional here and checked where they are used.
find_package(VTK REQUIRED
  COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel CommonMisc FiltersCore FiltersSources
    IOCore IOPLY IOXML IOLegacy
  OPTIONAL_COMPONENTS
    IOImage RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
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
# The solver's parallel parts (the factor's subtrees, the winding numbers, the multigrid's
# products) run on OpenMP's threads: GCC's libgomp, which CHOLMOD already brings into the
# process.
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(TetGen REQUIRED)
# CHOLMOD's supernodal Cholesky is the fast path; without it the solver factors with Eigen's
# SimplicialLLT (solver/CMakeLists.txt defines SPRINGBLEND_HAVE_CHOLMOD when it is used).
set(SPRINGBLEND_CHOLMOD_ENABLED OFF)
if (SPRINGBLEND_USE_CHOLMOD)
  find_package(CHOLMOD)
  if (CHOLMOD_FOUND)
    set(SPRINGBLEND_CHOLMOD_ENABLED ON)
  else ()
    message(STATUS "SpringBlend: CHOLMOD not found (Debian: libsuitesparse-dev): the solver "
      "factors with Eigen's SimplicialLLT, which is slower on large networks")
  endif ()
else ()
  message(STATUS "SpringBlend: SPRINGBLEND_USE_CHOLMOD is OFF: the solver factors with "
    "Eigen's SimplicialLLT")
endif ()

if (BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
endif ()

# Layer 1: the numerical core, no VTK.
add_subdirectory(solver)

# Layer 2: the VTK modules and their Python wrapping: SpringBlend::Filters (the filters, on the
# solver) and SpringBlend::IO (surface files and the message window, beside them).
vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/filters/vtk.module"
                   "${CMAKE_CURRENT_SOURCE_DIR}/io/vtk.module"
  REQUEST_MODULES  SpringBlend::Filters SpringBlend::IO
  PROVIDES_MODULES springblend_modules
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES             ${springblend_modules}
  INSTALL_EXPORT      SpringBlend
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/SpringBlend"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/springblend"
  VERSION             "${PROJECT_VERSION}")

# The CMake package: find_package(SpringBlend) gives SpringBlend::Filters, SpringBlend::IO and
# SpringBlend::Solver.
include(cmake/SpringBlendPackage.cmake)

# The Python package wraps the module with VTK's Python wrapping, run by Python 3.
set(SPRINGBLEND_PYTHON_ENABLED OFF)
if (SPRINGBLEND_BUILD_PYTHON)
  find_package(Python3 QUIET COMPONENTS Interpreter)
  set(springblend_python_missing)
  foreach (component IN ITEMS Python PythonInterpreter WrapPython)
    if (NOT VTK_${component}_FOUND)
      list(APPEND springblend_python_missing VTK::${component})
    endif ()
  endforeach ()
  if (NOT Python3_FOUND)
    list(APPEND springblend_python_missing "a Python 3 interpreter")
  endif ()
  if (springblend_python_missing)
    list(JOIN springblend_python_missing ", " springblend_python_missing)
    message(STATUS
      "SpringBlend: skipping the Python package: missing ${springblend_python_missing}")
  else ()
    set(SPRINGBLEND_PYTHON_ENABLED ON)
  endif ()
endif ()
if (SPRINGBLEND_PYTHON_ENABLED)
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
endif ()

# Layer 3: the ParaView plugin (XML over the same module: ComplexPluginArchitecture).
if (SPRINGBLEND_PLUGIN_ENABLED)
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
  # into the plugin (ParaView's Help shows it), which needs xmlpatterns
  # (qtxmlpatterns5-dev-tools) and Qt5 Help's qhelpgenerator (qttools5-dev). Without them,
  # build the plugin without it.
  find_package(Qt5 QUIET COMPONENTS Help)
  find_program(SPRINGBLEND_XMLPATTERNS NAMES xmlpatterns-qt5 xmlpatterns
    HINTS "${Qt5_DIR}/../../../bin" "${Qt5_DIR}/../../../libexec/qt5/bin")
  mark_as_advanced(SPRINGBLEND_XMLPATTERNS)
  if (PARAVIEW_USE_QT AND Qt5Help_FOUND AND SPRINGBLEND_XMLPATTERNS)
    set(springblend_plugin_no_docs OFF)
  else ()
    set(springblend_plugin_no_docs ON)
  endif ()
  # Install: <prefix>/lib/paraview-plugins/SpringBlend/SpringBlend.so, with an RPATH to
  # <prefix>/lib (ADD_INSTALL_RPATHS, on by default). Build tree: plugin/CMakeLists.txt sets the
  # plugin's LIBRARY_OUTPUT_DIRECTORY to build/paraview-plugins/SpringBlend/ (ParaView alone
  # would put it under build/lib/paraview-plugins/SpringBlend/, the install layout).
  paraview_plugin_build(
    PLUGINS                   ${springblend_plugins}
    RUNTIME_DESTINATION       "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION       "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY      "paraview-plugins"
    DISABLE_XML_DOCUMENTATION ${springblend_plugin_no_docs})
endif ()

# Layer 4: the interactive viewer: GLFW 3.3 and VTK's OpenGL rendering.
set(SPRINGBLEND_VIEWER_ENABLED OFF)
if (SPRINGBLEND_BUILD_VIEWER)
  find_package(glfw3 3.3 QUIET)
  set(springblend_viewer_missing)
  if (NOT glfw3_FOUND)
    list(APPEND springblend_viewer_missing "GLFW 3.3 (Debian: libglfw3-dev)")
  endif ()
  foreach (component IN ITEMS IOImage RenderingCore RenderingOpenGL2 RenderingFreeType
      RenderingAnnotation)
    if (NOT VTK_${component}_FOUND)
      list(APPEND springblend_viewer_missing VTK::${component})
    endif ()
  endforeach ()
  if (springblend_viewer_missing)
    list(JOIN springblend_viewer_missing ", " springblend_viewer_missing)
    message(STATUS "SpringBlend: skipping the viewer: missing ${springblend_viewer_missing}")
  else ()
    set(SPRINGBLEND_VIEWER_ENABLED ON)
  endif ()
endif ()
if (SPRINGBLEND_VIEWER_ENABLED)
  add_subdirectory(viewer)
endif ()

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

message(STATUS "SpringBlend: plugin ${SPRINGBLEND_PLUGIN_ENABLED}, viewer "
  "${SPRINGBLEND_VIEWER_ENABLED}, Python package ${SPRINGBLEND_PYTHON_ENABLED}, CHOLMOD "
  "${SPRINGBLEND_CHOLMOD_ENABLED}")
