add_executable(scene_tests
  load_errors_test.cpp
  look_test.cpp
  robustness_test.cpp
  round_trip_test.cpp
  volume_form_test.cpp
  atomic_save_test.cpp
  expand_test.cpp
  param_table_test.cpp
  terrain_edit_test.cpp
  understory_test.cpp
  seed_name_test.cpp
  paint_test.cpp
  write_destination_test.cpp
  bounded_read_test.cpp
  work_estimate_test.cpp
  recovery_file_test.cpp
  weather_test.cpp
  tile_test.cpp
)
target_link_libraries(scene_tests PRIVATE sylva_scene GTest::gtest_main)
# The tests find the shipped scenes and the bad fixtures through the source folder.
target_compile_definitions(scene_tests PRIVATE SYLVA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(scene_tests DISCOVERY_TIMEOUT 60)

if(TARGET sylva)
  file(GLOB_RECURSE SYLVA_SHIPPED_SCENES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenes/*.json")
  # scenes/scripts holds edit scripts (sylva replay), checked by tests/edit and tests/cli.
  list(FILTER SYLVA_SHIPPED_SCENES EXCLUDE REGEX "/scenes/scripts/")
  # Every shipped scene and species preset passes `sylva validate`.
  add_test(NAME scene.validate_shipped COMMAND $<TARGET_FILE:sylva> validate ${SYLVA_SHIPPED_SCENES})
  # A bad file gives exit code 2 ...
  add_test(NAME scene.validate_bad_exit_code
           COMMAND ${CMAKE_COMMAND} -DEXPECTED=2
                   "-DCOMMAND=$<TARGET_FILE:sylva>;validate;${PROJECT_SOURCE_DIR}/tests/scenes/bad/dangling_parent.json"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit_code.cmake)
  # ... and one "FILE: POINTER: reason" line per problem.
  add_test(NAME scene.validate_bad_message
           COMMAND $<TARGET_FILE:sylva> validate "${PROJECT_SOURCE_DIR}/tests/scenes/bad/dangling_parent.json")
  set_tests_properties(scene.validate_bad_message PROPERTIES
    PASS_REGULAR_EXPRESSION "dangling_parent\\.json: /trees/0/volumes/1/parent: dangling parent 5")
endif()
