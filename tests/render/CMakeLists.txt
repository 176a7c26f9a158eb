# Render tests on lavapipe under the validation layer: the paper scenes and a small forest against the
# golden PNGs in tests/golden/, and cameras looking straight down and up (vertical_camera_test.cpp).
# Re-bless after an intended change: SYLVA_BLESS=1 ctest -R render (then look at every changed PNG
# before committing it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_executable(render_tests render_test.cpp vertical_camera_test.cpp weather_render_test.cpp image_compare.cpp)
target_link_libraries(render_tests PRIVATE sylva_app GTest::gtest PkgConfig::STB)
target_compile_definitions(render_tests PRIVATE SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                SYLVA_RENDER_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
# One process for all cases: instance and device creation cost ~0.3 s with the layer, so they are shared.
add_test(NAME render.goldens COMMAND render_tests)
set_tests_properties(render.goldens PROPERTIES LABELS "vulkan;no-sanitizer" TIMEOUT 600)

# Level-of-detail geometry without a device (also under the sanitizers).
add_executable(lod_tests lod_test.cpp)
target_link_libraries(lod_tests PRIVATE sylva_engine sylva_growth GTest::gtest_main)
target_include_directories(lod_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(lod_tests DISCOVERY_TIMEOUT 60)

# A windy frame (tests/scenes/render_windy.json: wind and an afternoon sky) is the same in two processes.
add_test(NAME render.wind_same_in_two_processes
         COMMAND ${CMAKE_COMMAND} -DSYLVA=$<TARGET_FILE:sylva> -DSCENE=${PROJECT_SOURCE_DIR}/tests/scenes/render_windy.json
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR} -DFRAMES=4 -DTIME_STEP=0.45
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_in_two_processes.cmake)
set_tests_properties(render.wind_same_in_two_processes PROPERTIES LABELS "vulkan;no-sanitizer" TIMEOUT 120)

# Frames cost no memory: a windy render holds as much after 400 frames as after 2 (the shader rule in
# shaders/common.glsl).
add_test(NAME render.frame_memory COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/frame_memory_test.sh $<TARGET_FILE:sylva>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(render.frame_memory PROPERTIES LABELS "vulkan;no-sanitizer" TIMEOUT 300)
