# SPDX-License-Identifier: BSD-3-Clause
# The pure-Python part of the `springblend` package, next to the wrapped module
# (springblend/SpringBlendFilters*.so, springblend/SpringBlendIO*.so) in the build tree and under the install prefix.
set(springblend_python_files
  __init__.py
  __main__.py
  analysis.py
  cli.py
  runs.py
  meshio.py
  messages.py
  animate.py
  bake.py
  peers.py
  rig.py
  usd.py)
set(springblend_python_outputs)
foreach (file IN LISTS springblend_python_files)
  set(output "${CMAKE_BINARY_DIR}/${SPRINGBLEND_PYTHON_DESTINATION}/springblend/${file}")
  add_custom_command(
    OUTPUT  "${output}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different
            "${CMAKE_CURRENT_SOURCE_DIR}/springblend/${file}" "${output}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/springblend/${file}"
    COMMENT "Copying springblend/${file}")
  list(APPEND springblend_python_outputs "${output}")
  install(FILES "springblend/${file}"
    DESTINATION "${SPRINGBLEND_PYTHON_DESTINATION}/springblend")
endforeach ()
add_custom_target(springblend_python_files ALL DEPENDS ${springblend_python_outputs})

# The example shape pair used by `springblend demo`, installed with the package data.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/examples/data/finger"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/springblend/data")

# A `springblend` launcher for /usr/bin/python3, in the build tree and installed.
set(SPRINGBLEND_LAUNCHER_PYTHONPATH "${CMAKE_BINARY_DIR}/${SPRINGBLEND_PYTHON_DESTINATION}")
configure_file(springblend-launcher.in "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/springblend" @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(SPRINGBLEND_LAUNCHER_PYTHONPATH "\${prefix}/${SPRINGBLEND_PYTHON_DESTINATION}")
configure_file(springblend-launcher.in "${CMAKE_CURRENT_BINARY_DIR}/springblend-installed" @ONLY)
install(PROGRAMS "${CMAKE_CURRENT_BINARY_DIR}/springblend-installed"
  DESTINATION "${CMAKE_INSTALL_BINDIR}" RENAME springblend)

# The Python packages of optional outputs from PyPI (usd-core: OpenUSD for the USD output), which
# `./run build` installs there with `pip install --target`; springblend.usd imports them from
# there (or from _packages next to it in an install) only when USD is asked for.
set(SPRINGBLEND_PYTHON_PACKAGES_DIR "${CMAKE_BINARY_DIR}/python-packages" CACHE PATH
  "Folder of the PyPI packages of optional outputs (usd-core), installed there by ./run")
install(DIRECTORY "${SPRINGBLEND_PYTHON_PACKAGES_DIR}/" OPTIONAL USE_SOURCE_PERMISSIONS
  DESTINATION "${SPRINGBLEND_PYTHON_DESTINATION}/springblend/_packages")

# _paths.py: the bundled data's folders, installed share/ first, then the source tree, the
# version and the packages' folder.
set(SPRINGBLEND_DATA_DIRS
  "\"${CMAKE_INSTALL_FULL_DATADIR}/springblend/data/finger\", \"${PROJECT_SOURCE_DIR}/examples/data/finger\"")
configure_file(springblend/_paths.py.in
  "${CMAKE_BINARY_DIR}/${SPRINGBLEND_PYTHON_DESTINATION}/springblend/_paths.py" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/${SPRINGBLEND_PYTHON_DESTINATION}/springblend/_paths.py"
  DESTINATION "${SPRINGBLEND_PYTHON_DESTINATION}/springblend")
