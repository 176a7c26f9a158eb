// VK_CHECK: every Vulkan call is checked, in every build type. A failure throws engine::VulkanError
// naming the file, line, call and result; callers at the program's edge report it (exit code 1).
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace engine {

class VulkanError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The enumerant's name, e.g. "VK_ERROR_DEVICE_LOST".
const char* resultName(VkResult result);

[[noreturn]] void throwVulkanError(VkResult result, const char* call, const char* file, int line);

} // namespace engine

#define VK_CHECK(call)                                                                                                 \
    do {                                                                                                               \
        VkResult vkCheckResult_ = (call);                                                                              \
        if (vkCheckResult_ != VK_SUCCESS)                                                                              \
            ::engine::throwVulkanError(vkCheckResult_, #call, __FILE__, __LINE__);                                     \
    } while (0)

// For presentation calls: SUBOPTIMAL and OUT_OF_DATE are outcomes the caller handles, not errors.
#define VK_CHECK_SWAPCHAIN(call)                                                                                       \
    [&]() {                                                                                                            \
        VkResult vkCheckResult_ = (call);                                                                              \
        if (vkCheckResult_ != VK_SUCCESS && vkCheckResult_ != VK_SUBOPTIMAL_KHR &&                                     \
            vkCheckResult_ != VK_ERROR_OUT_OF_DATE_KHR)                                                                \
            ::engine::throwVulkanError(vkCheckResult_, #call, __FILE__, __LINE__);                                     \
        return vkCheckResult_;                                                                                         \
    }()
