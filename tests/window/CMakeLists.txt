# tests/window: `facet view` in a real X window (Xvfb, xdotool: scripts/setup.sh), label `window`.
# Only when the window is built (SDL2 found, frontends/CMakeLists.txt).
if(TARGET facet_window)
  add_test(NAME window_view_matches_render_and_follows_the_mouse
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_view_window.sh $<TARGET_FILE:facet>
      ${PROJECT_SOURCE_DIR}/samples/bracket.stl ${CMAKE_BINARY_DIR}/test-output/window)
  set_tests_properties(window_view_matches_render_and_follows_the_mouse PROPERTIES
    LABELS window TIMEOUT 120 PASS_REGULAR_EXPRESSION "PASSED" FAIL_REGULAR_EXPRESSION "FAILED")
endif()

# The session behind the window without a display: menus applied to the models, the status line,
# the window's composition (frontends/window/view_session.h).
if(TARGET facet_window)
  facet_add_gtest(test_view_session unit
    SOURCES test_view_session.cpp test_view_keys_session.cpp
    LIBS facet_window facet_test_cli)
endif()

# The --script file of `facet view` (frontends/window/view_script.h) and the measure mode of the
# session (frontends/window/view_measure.h), without a display.
if(TARGET facet_window)
  facet_add_gtest(test_view_script unit
    SOURCES test_view_script.cpp test_view_measure.cpp
    LIBS facet_window facet_test_cli)
endif()

# `facet view --script` on SDL's dummy video driver: no display and no Xvfb, label `headless`
# (tests/window/test_view_script.sh: drags, wheel, keys, drops, resize, the menus, measuring).
if(TARGET facet_window)
  add_test(NAME headless_view_script_replays_real_sdl_events
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_view_script.sh $<TARGET_FILE:facet>
      ${PROJECT_SOURCE_DIR}/samples/bracket.stl ${CMAKE_BINARY_DIR}/test-output/view_script)
  set_tests_properties(headless_view_script_replays_real_sdl_events PROPERTIES
    LABELS headless TIMEOUT 120 PASS_REGULAR_EXPRESSION "PASSED" FAIL_REGULAR_EXPRESSION "FAILED")
endif()
# The render thread and the loader thread of the window (frontends/window/frame_worker.h,
# model_loader.h): jobs in, the same frames out, input folded, files and coarse meshes loaded.
if(TARGET facet_window)
  facet_add_gtest(test_frame_worker unit
    SOURCES test_frame_worker.cpp
    LIBS facet_window facet_test_cli)
endif()
