# SPDX-License-Identifier: BSD-3-Clause
if (NOT TARGET springblend-viewer)
  return ()
endif ()
set(finger "${PROJECT_SOURCE_DIR}/examples/data/finger")
set(check_error /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_error.py")

# A bad command line stops before any window opens: a value that is not a number exits 1 with
# a message naming the option and the value; an unknown option or a missing value exits 2.
add_test(NAME viewer_bad_number
  COMMAND ${check_error} 1 "springblend-viewer: error: --alpha expects a number, got 'abc'"
          $<TARGET_FILE:springblend-viewer> "${finger}/finger0.ply" "${finger}/finger1.ply"
          --alpha abc)
add_test(NAME viewer_missing_value
  COMMAND ${check_error} 2 "springblend-viewer: error: --size expects two values, W H"
          $<TARGET_FILE:springblend-viewer> "${finger}/finger0.ply" "${finger}/finger1.ply"
          --size 10)
add_test(NAME viewer_unknown_option
  COMMAND ${check_error} 2 "springblend-viewer: error: unknown option '--frobnicate'"
          $<TARGET_FILE:springblend-viewer> "${finger}/finger0.ply" "${finger}/finger1.ply"
          --frobnicate)
# A file the viewer cannot blend is refused with the reason, before any window opens.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/shape.stl" "solid shape\nendsolid shape\n")
add_test(NAME viewer_stl_refused
  COMMAND ${check_error} 1 "shape.stl: STL files cannot carry a vertex correspondence"
          $<TARGET_FILE:springblend-viewer> "${finger}/finger0.ply" "${CMAKE_CURRENT_BINARY_DIR}/shape.stl")
add_test(NAME viewer_folder_refused
  COMMAND ${check_error} 1 "springblend-viewer: error: ${finger}: is a folder, not a surface file"
          $<TARGET_FILE:springblend-viewer> "${finger}/finger0.ply" "${finger}")
add_test(NAME viewer_unknown_format_refused
  COMMAND ${check_error} 1 "springblend-viewer: error: ${finger}/README.md: not a surface format SpringBlend reads ('.md'"
          $<TARGET_FILE:springblend-viewer> "${finger}/finger0.ply" "${finger}/README.md")
set_tests_properties(viewer_bad_number viewer_missing_value viewer_unknown_option
  viewer_stl_refused viewer_folder_refused viewer_unknown_format_refused PROPERTIES
  LABELS "viewer")

# The viewer opens a real GLFW window under Xvfb, renders the finger blend and writes a PNG.
find_program(SPRINGBLEND_XVFB_RUN NAMES xvfb-run)
if (NOT SPRINGBLEND_XVFB_RUN)
  return ()
endif ()
# NAME runs the viewer with ARGN and --screenshot NAME.png under Xvfb (DISPLAY: the first X
# display number to try); NAME_check checks the picture: the shape in frame, clear of the
# colour bar.
function (springblend_viewer_screenshot_test name display)
  set(shot "${CMAKE_CURRENT_BINARY_DIR}/${name}.png")
  add_test(NAME ${name}
    COMMAND "${PROJECT_SOURCE_DIR}/tests/xvfb-run-once-more.sh" ${display}
            $<TARGET_FILE:springblend-viewer> ${ARGN} --screenshot "${shot}")
  add_test(NAME ${name}_check
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_screenshot.py" "${shot}"
            --in-frame)
  set_tests_properties(${name} PROPERTIES
    LABELS "viewer" TIMEOUT 300 RESOURCE_LOCK "xvfb" FIXTURES_SETUP ${name})
  set_tests_properties(${name}_check PROPERTIES LABELS "viewer" FIXTURES_REQUIRED ${name})
endfunction ()

springblend_viewer_screenshot_test(viewer_screenshot 151
  "${finger}/finger0.ply" "${finger}/finger1.ply" --alpha 0.5)
# At Alpha 0 (the straight finger, the widest blend) the shape stays in frame.
springblend_viewer_screenshot_test(viewer_alpha0_screenshot 161
  "${finger}/finger0.ply" "${finger}/finger1.ply" --alpha 0)
springblend_viewer_screenshot_test(viewer_obstacle_screenshot 171
  "${finger}/finger0.ply" "${finger}/finger1.ply" --obstacle sphere --alpha 0.9)

# The same blend from OBJ files whose corners are v/vt (the viewer keeps the v list), and from
# OFF files.
set(obj "${CMAKE_CURRENT_BINARY_DIR}/obj")
add_test(NAME viewer_obj_files
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/write_obj.py" "${obj}"
          "${finger}/finger0.ply" "${finger}/finger1.ply")
set_tests_properties(viewer_obj_files PROPERTIES LABELS "viewer" FIXTURES_SETUP viewer_obj)
springblend_viewer_screenshot_test(viewer_obj_screenshot 191
  "${obj}/finger0.obj" "${obj}/finger1.obj" --alpha 0.5)
springblend_viewer_screenshot_test(viewer_off_screenshot 201
  "${obj}/finger0.off" "${obj}/finger1.off" --alpha 0.5)
set_tests_properties(viewer_obj_screenshot viewer_off_screenshot PROPERTIES
  FIXTURES_REQUIRED viewer_obj)
