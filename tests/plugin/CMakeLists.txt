# SPDX-License-Identifier: BSD-3-Clause
# Headless checks of the ParaView plugin, label "plugin": pvpython loads it and checks the blend
# and its time steps, and plays a channels CSV through the Channels input; pvbatch under Xvfb
# renders it coloured by Strain and plays the example animation. Skipped when the plugin is not
# built (PARAVIEW_PLUGIN_ENABLE_SpringBlend=OFF) or the tools are missing.
if (NOT TARGET SpringBlend)
  return ()
endif ()

find_program(SPRINGBLEND_PVPYTHON NAMES pvpython DOC "ParaView's Python client")
find_program(SPRINGBLEND_PVBATCH NAMES pvbatch DOC "ParaView's batch Python")
find_program(SPRINGBLEND_XVFB_RUN NAMES xvfb-run DOC "runs pvbatch on a virtual X display")
mark_as_advanced(SPRINGBLEND_PVPYTHON SPRINGBLEND_PVBATCH SPRINGBLEND_XVFB_RUN)

set(springblend_plugin_file "$<TARGET_FILE:SpringBlend>")
set(springblend_plugin_data "${PROJECT_SOURCE_DIR}/examples/data/finger")
# pvbatch aborts without an X display; a 24-bit screen gives Mesa's GLX the visual it wants.
# Each test starts its own Xvfb through tests/xvfb-run-once-more.sh: distinct first display
# numbers keep concurrent xvfb-run calls from racing for :99, and an X server that would not
# start is tried once more.

if (SPRINGBLEND_PVPYTHON)
  add_test(NAME plugin_load
    COMMAND "${SPRINGBLEND_PVPYTHON}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin.py"
            "${springblend_plugin_file}" "${springblend_plugin_data}")
  # A channels CSV through ParaView's CSV Reader on the Channels input: frames as time steps.
  add_test(NAME plugin_channels
    COMMAND "${SPRINGBLEND_PVPYTHON}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/test_channels.py"
            "${springblend_plugin_file}" "${springblend_plugin_data}")
  # Spring Network -> a saved .vtu -> ParaView's reader -> Spring Blend, against the network
  # filter's output and against the shapes straight into Spring Blend.
  add_test(NAME plugin_network
    COMMAND "${SPRINGBLEND_PVPYTHON}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/test_network.py"
            "${springblend_plugin_file}" "${springblend_plugin_data}"
            "${CMAKE_CURRENT_BINARY_DIR}/network")
  # A Spring Blend animation written as a USD point cache from pvpython (springblend.usd).
  add_test(NAME plugin_usd
    COMMAND "${SPRINGBLEND_PVPYTHON}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/test_usd.py"
            "${springblend_plugin_file}" "${springblend_plugin_data}"
            "${CMAKE_CURRENT_BINARY_DIR}/usd")
  set_tests_properties(plugin_usd PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SPRINGBLEND_PYTHON_DESTINATION}")
  set_tests_properties(plugin_load plugin_channels plugin_network plugin_usd PROPERTIES
    LABELS "plugin" TIMEOUT 300)
endif ()

if (SPRINGBLEND_PVBATCH AND SPRINGBLEND_XVFB_RUN)
  add_test(NAME plugin_render
    COMMAND "${PROJECT_SOURCE_DIR}/tests/xvfb-run-once-more.sh" 111 "${SPRINGBLEND_PVBATCH}"
            "${CMAKE_CURRENT_SOURCE_DIR}/test_render.py"
            "${springblend_plugin_file}" "${springblend_plugin_data}"
            "${CMAKE_CURRENT_BINARY_DIR}/plugin_render.png")
  add_test(NAME plugin_example_animation
    COMMAND "${PROJECT_SOURCE_DIR}/tests/xvfb-run-once-more.sh" 131 "${SPRINGBLEND_PVBATCH}"
            "${PROJECT_SOURCE_DIR}/examples/paraview/blend_animation.py"
            --plugin "${springblend_plugin_file}" --data "${springblend_plugin_data}"
            --steps 3 --size 320 240 -o "${CMAKE_CURRENT_BINARY_DIR}/blend_animation")
  set_tests_properties(plugin_render plugin_example_animation PROPERTIES
    LABELS "plugin" TIMEOUT 300
    # Each run starts its own Xvfb (-a picks a free display); keep them apart anyway.
    RESOURCE_LOCK "xvfb")
endif ()

# examples/paraview/animate_frames.py (one chunk of frames per rank under pvbatch --sym):
# 3 frames of the finger serially and, where mpirun is installed, on 2 ranks.
find_program(SPRINGBLEND_MPIRUN NAMES mpirun DOC "MPI launcher for the pvbatch --sym example")
mark_as_advanced(SPRINGBLEND_MPIRUN)
if (SPRINGBLEND_PVPYTHON AND SPRINGBLEND_PVBATCH AND SPRINGBLEND_XVFB_RUN)
  set(springblend_mpirun "")
  if (SPRINGBLEND_MPIRUN)
    set(springblend_mpirun "${SPRINGBLEND_MPIRUN}")
  endif ()
  add_test(NAME plugin_animate_frames
    COMMAND "${SPRINGBLEND_PVPYTHON}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/test_animate_frames.py"
            "${PROJECT_SOURCE_DIR}/tests/xvfb-run-once-more.sh" "${SPRINGBLEND_PVBATCH}"
            "${PROJECT_SOURCE_DIR}/examples/paraview/animate_frames.py"
            "${springblend_plugin_file}" "${springblend_plugin_data}"
            "${CMAKE_CURRENT_BINARY_DIR}/animate_frames" "${springblend_mpirun}")
  set_tests_properties(plugin_animate_frames PROPERTIES
    LABELS "plugin" TIMEOUT 300 RESOURCE_LOCK "xvfb")
endif ()
