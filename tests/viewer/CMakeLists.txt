# The viewer opens a real GLFW window under Xvfb, renders the finger blend and writes a PNG.
find_program(SPRINGBLEND_XVFB_RUN NAMES xvfb-run)
if (NOT SPRINGBLEND_XVFB_RUN OR NOT TARGET springblend-viewer)
  return ()
endif ()
set(finger "${PROJECT_SOURCE_DIR}/examples/data/finger")
set(shot "${CMAKE_CURRENT_BINARY_DIR}/viewer.png")
add_test(NAME viewer_screenshot
  COMMAND "${PROJECT_SOURCE_DIR}/tests/xvfb-run-once-more.sh" 151
          $<TARGET_FILE:springblend-viewer> "${finger}/finger0.ply" "${finger}/finger1.ply"
          --alpha 0.5 --screenshot "${shot}")
add_test(NAME viewer_screenshot_check
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/check_screenshot.py" "${shot}")
add_test(NAME viewer_obstacle_screenshot
  COMMAND "${PROJECT_SOURCE_DIR}/tests/xvfb-run-once-more.sh" 171
          $<TARGET_FILE:springblend-viewer> "${finger}/finger0.ply" "${finger}/finger1.ply"
          --obstacle sphere --alpha 0.9 --screenshot "${CMAKE_CURRENT_BINARY_DIR}/viewer-obstacle.png")
set_tests_properties(viewer_screenshot viewer_obstacle_screenshot PROPERTIES
  LABELS "viewer" TIMEOUT 300 RESOURCE_LOCK "xvfb")
set_tests_properties(viewer_screenshot_check PROPERTIES
  LABELS "viewer" DEPENDS viewer_screenshot FIXTURES_REQUIRED viewer_shot)
set_tests_properties(viewer_screenshot PROPERTIES FIXTURES_SETUP viewer_shot)
