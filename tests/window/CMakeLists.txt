# The window under Xvfb: keys and mouse from xdotool, screenshots with ImageMagick, the camera pose the
# program prints on exit, and zero validation errors.
function(sylva_window_test name script)
  add_test(NAME window.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:sylva>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(window.${name} PROPERTIES LABELS "vulkan;no-sanitizer" TIMEOUT 240 SKIP_RETURN_CODE 77)
endfunction()

sylva_window_test(view_fly_through view_test.sh)
sylva_window_test(view_live_edit edit_test.sh)
sylva_window_test(view_draw_volume draw_test.sh)
sylva_window_test(view_volume_handles handles_test.sh)
sylva_window_test(view_sketch sketch_test.sh)
sylva_window_test(view_sketch_volume sketch_volume_test.sh)
sylva_window_test(view_ecosystem ecosystem_test.sh)
sylva_window_test(view_weather_look weather_look_test.sh)
sylva_window_test(view_recovery recovery_test.sh)
# The soak test: two minutes of scripted edits, saves and exports with the resident memory sampled
# (SOAK_SECONDS=1800 bash tests/window/soak_test.sh build/release/tools/sylva is the half-hour run,
# docs/build.md). Labelled soak so that `ctest -LE soak` leaves it out.
sylva_window_test(view_soak soak_test.sh)
set_tests_properties(window.view_soak PROPERTIES LABELS "vulkan;no-sanitizer;soak" TIMEOUT 420)
