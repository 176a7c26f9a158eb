// A lost device (engine/vk/vk_check.h): VK_ERROR_DEVICE_LOST from a submit, a wait or a present throws
// DeviceLostError, a VulkanError (so tools/main.cpp prints it and exits with 1) whose message names the
// call and says what happened; other failures stay plain VulkanErrors.
#include "vk/vk_check.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace {

VkResult fakeQueueSubmit2(VkResult result) { return result; }
VkResult fakeWaitForFences(VkResult result, uint64_t) { return result; }
VkResult fakeQueuePresent(VkResult result) { return result; }

const char* const kExplained = "the Vulkan device was lost (the GPU was reset or its driver failed)";

TEST(DeviceLost, ASubmitThatLosesTheDeviceThrowsDeviceLostError)
{
    try {
        VK_CHECK(fakeQueueSubmit2(VK_ERROR_DEVICE_LOST));
        FAIL() << "no exception";
    } catch (const engine::DeviceLostError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind("fakeQueueSubmit2(VK_ERROR_DEVICE_LOST) failed: VK_ERROR_DEVICE_LOST (", 0), 0u)
            << message;
        EXPECT_NE(message.find("(tests/engine/device_lost_test.cpp:"), std::string::npos) << message;
        EXPECT_NE(message.find(kExplained), std::string::npos) << message;
    }
}

TEST(DeviceLost, IsAVulkanErrorForTheProgramsEdge)
{
    // tools/main.cpp catches engine::VulkanError and exits with 1: a lost device must be one.
    try {
        VK_CHECK(fakeWaitForFences(VK_ERROR_DEVICE_LOST, UINT64_MAX));
        FAIL() << "no exception";
    } catch (const engine::VulkanError& e) {
        EXPECT_NE(dynamic_cast<const engine::DeviceLostError*>(&e), nullptr);
        EXPECT_EQ(std::string(e.what()).rfind("fakeWaitForFences(VK_ERROR_DEVICE_LOST, UINT64_MAX) failed: ", 0), 0u)
            << e.what();
    }
}

TEST(DeviceLost, APresentThatLosesTheDeviceThrowsToo)
{
    // Acquire and present return SUBOPTIMAL and OUT_OF_DATE to the caller, never a lost device.
    EXPECT_THROW(VK_CHECK_SWAPCHAIN(fakeQueuePresent(VK_ERROR_DEVICE_LOST)), engine::DeviceLostError);
}

TEST(DeviceLost, OtherFailuresAreNotALostDevice)
{
    for (VkResult r : {VK_ERROR_OUT_OF_DEVICE_MEMORY, VK_ERROR_INITIALIZATION_FAILED, VK_ERROR_SURFACE_LOST_KHR}) {
        try {
            VK_CHECK_SWAPCHAIN(fakeQueuePresent(r));
            ADD_FAILURE() << "no exception for " << engine::resultName(r);
        } catch (const engine::DeviceLostError& e) {
            ADD_FAILURE() << "a lost device for " << engine::resultName(r) << ": " << e.what();
        } catch (const engine::VulkanError& e) {
            EXPECT_EQ(std::string(e.what()).find("device was lost"), std::string::npos) << e.what();
        }
    }
}

TEST(DeviceLost, TeardownReportsItWithoutThrowing)
{
    // Destructors may run while a DeviceLostError unwinds: their own waits report and go on.
    testing::internal::CaptureStderr();
    EXPECT_NO_THROW(VK_CHECK_TEARDOWN(fakeQueueSubmit2(VK_ERROR_DEVICE_LOST)));
    const std::string printed = testing::internal::GetCapturedStderr();
    EXPECT_NE(printed.find("sylva: Vulkan error during teardown: "), std::string::npos) << printed;
}

} // namespace
