# engine/ without a device: the `--device` choice, VK_CHECK's errors, a lost device and the view's up vector
# (engine/look_at.h), also under the sanitizers.
add_executable(engine_tests device_choice_test.cpp vk_check_test.cpp device_lost_test.cpp look_at_test.cpp)
target_link_libraries(engine_tests PRIVATE sylva_engine GTest::gtest_main)
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60)
