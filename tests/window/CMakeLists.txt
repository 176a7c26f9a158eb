# The window under Xvfb: keys and mouse from xdotool, screenshots with ImageMagick, the camera pose the
# program prints on exit, and zero validation errors.
add_test(NAME window.view_fly_through COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(window.view_fly_through PROPERTIES LABELS "vulkan;no-sanitizer" TIMEOUT 240 SKIP_RETURN_CODE 77)
add_test(NAME window.view_live_edit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/edit_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(window.view_live_edit PROPERTIES LABELS "vulkan;no-sanitizer" TIMEOUT 240 SKIP_RETURN_CODE 77)
add_test(NAME window.view_draw_volume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/draw_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(window.view_draw_volume PROPERTIES LABELS "vulkan;no-sanitizer" TIMEOUT 240 SKIP_RETURN_CODE 77)
add_test(NAME window.view_volume_handles COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/handles_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(window.view_volume_handles PROPERTIES LABELS "vulkan;no-sanitizer" TIMEOUT 240 SKIP_RETURN_CODE 77)
