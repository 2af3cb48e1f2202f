# SPDX-License-Identifier: BSD-3-Clause
# The C++ example, built with the project (and run by the tests); examples/cpp is also a
# standalone project against an installed SpringBlend (the install test builds it that way).
add_subdirectory(cpp)
