# engine/ without a device: the `--device` choice and VK_CHECK's errors (also under the sanitizers).
add_executable(engine_tests device_choice_test.cpp vk_check_test.cpp)
target_link_libraries(engine_tests PRIVATE sylva_engine GTest::gtest_main)
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60)
