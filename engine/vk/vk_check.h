// How engine/ checks Vulkan calls. The rule, for every call that returns a VkResult, in every build
// type (none of this depends on NDEBUG):
//
// - VK_CHECK(call) throws engine::VulkanError when the result is not VK_SUCCESS. The message names the
//   call as written and the result by name, then where it is:
//     vkQueueSubmit2(device.queue, 1, &submit, fence) failed: VK_ERROR_DEVICE_LOST (engine/vk/device.cpp:LINE)
//   The program's edge (tools/main.cpp) prints it as "sylva: Vulkan error: ..." and exits with 1.
//   Throwing rather than aborting: a failed call is an internal error or a lost device, not bad input,
//   and an exception lets the caller report it in one place, run the destructors that release the
//   device (so the validation layer's leak check stays quiet) and exit with a code; tests can catch it.
// - VK_CHECK_SWAPCHAIN(call), for acquire and present only: SUBOPTIMAL and OUT_OF_DATE are outcomes the
//   caller handles (it returns the result), anything else throws as VK_CHECK does.
// - VK_CHECK_TEARDOWN(call), only in destructors: they cannot throw (they may run while a VulkanError
//   unwinds the stack), so a failure is written to stderr in the same words and teardown goes on.
//
// - VK_ERROR_DEVICE_LOST from any of them (a submit, a present, a wait) throws DeviceLostError, a
//   VulkanError whose message goes on to say that the device was lost (the GPU was reset or its driver
//   failed: nothing the program can retry). It ends the program the same way, with exit code 1.
//
// Bad input is not a VulkanError: a `--device` that names no device throws DeviceChoiceError
// (device_choice.h).
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace engine {

class VulkanError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class DeviceLostError : public VulkanError {
public:
    using VulkanError::VulkanError;
};

// The enumerant's name, e.g. "VK_ERROR_DEVICE_LOST"; "VkResult(N)" for one this list does not know.
std::string resultName(VkResult result);

// "CALL failed: RESULT (FILE:LINE)", FILE relative to the repository's root.
std::string vulkanErrorMessage(VkResult result, const char* call, const char* file, int line);

// Throws DeviceLostError for VK_ERROR_DEVICE_LOST, else VulkanError.
[[noreturn]] void throwVulkanError(VkResult result, const char* call, const char* file, int line);
// Writes vulkanErrorMessage to stderr (VK_CHECK_TEARDOWN).
void reportTeardownError(VkResult result, const char* call, const char* file, int line) noexcept;

} // namespace engine

// The check behind VK_CHECK and VK_CHECK_TEARDOWN: `text` is the call as written (stringized by them,
// before its macros such as UINT64_MAX expand), `onFailure` throwVulkanError or reportTeardownError.
#define SYLVA_VK_CHECK_WITH(call, text, onFailure)                                                                     \
    do {                                                                                                               \
        VkResult vkCheckResult_ = (call);                                                                              \
        if (vkCheckResult_ != VK_SUCCESS)                                                                              \
            onFailure(vkCheckResult_, text, __FILE__, __LINE__);                                                       \
    } while (0)

#define VK_CHECK(call) SYLVA_VK_CHECK_WITH(call, #call, ::engine::throwVulkanError)
#define VK_CHECK_TEARDOWN(call) SYLVA_VK_CHECK_WITH(call, #call, ::engine::reportTeardownError)

#define VK_CHECK_SWAPCHAIN(call)                                                                                       \
    [&]() {                                                                                                            \
        VkResult vkCheckResult_ = (call);                                                                              \
        if (vkCheckResult_ != VK_SUCCESS && vkCheckResult_ != VK_SUBOPTIMAL_KHR &&                                     \
            vkCheckResult_ != VK_ERROR_OUT_OF_DATE_KHR)                                                                \
            ::engine::throwVulkanError(vkCheckResult_, #call, __FILE__, __LINE__);                                     \
        return vkCheckResult_;                                                                                         \
    }()
