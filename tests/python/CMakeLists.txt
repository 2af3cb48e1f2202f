# SPDX-License-Identifier: BSD-3-Clause
# The pytest suite, run by /usr/bin/python3 (Debian's, which sees VTK) on the build tree.
set(springblend_pythonpath "${CMAKE_BINARY_DIR}/${SPRINGBLEND_PYTHON_DESTINATION}")
add_test(NAME python
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(python PROPERTIES
  LABELS "python"
  ENVIRONMENT "PYTHONPATH=${springblend_pythonpath};SPRINGBLEND_SOURCE_DIR=${PROJECT_SOURCE_DIR};SPRINGBLEND_BINARY_DIR=${CMAKE_BINARY_DIR};SPRINGBLEND_SHARED_DATA=${SPRINGBLEND_SHARED_DATA}")
