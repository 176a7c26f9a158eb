# Edit commands on the scene Document, undo/redo, edit scripts and the expansion of one tree.
add_executable(edit_tests edit_test.cpp paper_scripts_test.cpp terrain_command_test.cpp species_edit_test.cpp
                          understory_command_test.cpp brush_test.cpp)
target_link_libraries(edit_tests PRIVATE sylva_scene GTest::gtest_main)
target_compile_definitions(edit_tests PRIVATE SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(edit_tests DISCOVERY_TIMEOUT 60)
