// One validated lavapipe device for the whole render_tests binary (instance creation with the layer
// costs ~0.3 s), shared by its files; main() in render_test.cpp installs it.
#pragma once

#include "engine/vk/device.h"

#include <gtest/gtest.h>

namespace sylva::testing {

class VulkanEnvironment : public ::testing::Environment {
public:
    void SetUp() override
    {
        engine::DeviceOptions options;
        options.validation = true;
        options.choice = "lavapipe";
        device = engine::createDevice(options);
    }
    void TearDown() override
    {
        engine::destroyDevice(device);
        EXPECT_EQ(engine::validationErrorCount(), 0u) << "validation errors (leaks are reported at teardown)";
    }
    engine::Device device;
};

inline VulkanEnvironment* gVulkan = nullptr;

} // namespace sylva::testing
