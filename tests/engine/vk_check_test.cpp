// VK_CHECK's rule (engine/vk/vk_check.h): a failed call throws a VulkanError naming the call and the
// result; the presentation and teardown variants.
#include "vk/vk_check.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace {

VkResult fakeQueueSubmit(VkResult result) { return result; }

std::string messageOf(VkResult result)
{
    try {
        VK_CHECK(fakeQueueSubmit(result));
    } catch (const engine::VulkanError& e) {
        return e.what();
    }
    return "(no exception)";
}

TEST(VkCheck, FailureNamesTheCallAndTheResult)
{
    const std::string message = messageOf(VK_ERROR_DEVICE_LOST);
    EXPECT_EQ(message.rfind("fakeQueueSubmit(result) failed: VK_ERROR_DEVICE_LOST (", 0), 0u) << message;
    // The place, from the repository's root.
    EXPECT_NE(message.find("(tests/engine/vk_check_test.cpp:"), std::string::npos) << message;
}

TEST(VkCheck, CallTextIsAsWritten)
{
    // Macros in the call (UINT64_MAX here) stay as written in the message.
    auto fakeWait = [](uint64_t) { return VK_TIMEOUT; };
    try {
        VK_CHECK(fakeWait(UINT64_MAX));
        FAIL() << "no exception";
    } catch (const engine::VulkanError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("fakeWait(UINT64_MAX) failed: VK_TIMEOUT", 0), 0u) << e.what();
    }
}

TEST(VkCheck, SuccessPasses) { EXPECT_NO_THROW(VK_CHECK(fakeQueueSubmit(VK_SUCCESS))); }

TEST(VkCheck, NonSuccessCodesThrowToo)
{
    // VK_CHECK wants VK_SUCCESS: a call that may return VK_INCOMPLETE or VK_TIMEOUT is handled by hand.
    EXPECT_NE(messageOf(VK_TIMEOUT).find("VK_TIMEOUT"), std::string::npos);
    EXPECT_NE(messageOf(VkResult(-12345)).find("VkResult(-12345)"), std::string::npos);
}

TEST(VkCheck, SwapchainOutcomesAreReturned)
{
    EXPECT_EQ(VK_CHECK_SWAPCHAIN(fakeQueueSubmit(VK_SUBOPTIMAL_KHR)), VK_SUBOPTIMAL_KHR);
    EXPECT_EQ(VK_CHECK_SWAPCHAIN(fakeQueueSubmit(VK_ERROR_OUT_OF_DATE_KHR)), VK_ERROR_OUT_OF_DATE_KHR);
    EXPECT_THROW(VK_CHECK_SWAPCHAIN(fakeQueueSubmit(VK_ERROR_SURFACE_LOST_KHR)), engine::VulkanError);
}

TEST(VkCheck, TeardownReportsWithoutThrowing)
{
    testing::internal::CaptureStderr();
    EXPECT_NO_THROW(VK_CHECK_TEARDOWN(fakeQueueSubmit(VK_ERROR_DEVICE_LOST)));
    const std::string printed = testing::internal::GetCapturedStderr();
    EXPECT_NE(printed.find("fakeQueueSubmit(VK_ERROR_DEVICE_LOST) failed: VK_ERROR_DEVICE_LOST"), std::string::npos)
        << printed;
}

} // namespace
