# The app layer's tables: the window's key bindings and the program's commands.
add_executable(app_tests key_table_test.cpp command_table_test.cpp)
target_link_libraries(app_tests PRIVATE sylva_app GTest::gtest_main)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60)
