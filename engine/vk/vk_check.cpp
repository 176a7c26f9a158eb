#include "vk_check.h"

#include <cstdio>
#include <string_view>

namespace engine {

std::string resultName(VkResult result)
{
    switch (result) {
#define SYLVA_RESULT_NAME(r) case r: return #r;
        SYLVA_RESULT_NAME(VK_SUCCESS)
        SYLVA_RESULT_NAME(VK_NOT_READY)
        SYLVA_RESULT_NAME(VK_TIMEOUT)
        SYLVA_RESULT_NAME(VK_EVENT_SET)
        SYLVA_RESULT_NAME(VK_EVENT_RESET)
        SYLVA_RESULT_NAME(VK_INCOMPLETE)
        SYLVA_RESULT_NAME(VK_ERROR_OUT_OF_HOST_MEMORY)
        SYLVA_RESULT_NAME(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        SYLVA_RESULT_NAME(VK_ERROR_INITIALIZATION_FAILED)
        SYLVA_RESULT_NAME(VK_ERROR_DEVICE_LOST)
        SYLVA_RESULT_NAME(VK_ERROR_MEMORY_MAP_FAILED)
        SYLVA_RESULT_NAME(VK_ERROR_LAYER_NOT_PRESENT)
        SYLVA_RESULT_NAME(VK_ERROR_EXTENSION_NOT_PRESENT)
        SYLVA_RESULT_NAME(VK_ERROR_FEATURE_NOT_PRESENT)
        SYLVA_RESULT_NAME(VK_ERROR_INCOMPATIBLE_DRIVER)
        SYLVA_RESULT_NAME(VK_ERROR_TOO_MANY_OBJECTS)
        SYLVA_RESULT_NAME(VK_ERROR_FORMAT_NOT_SUPPORTED)
        SYLVA_RESULT_NAME(VK_ERROR_FRAGMENTED_POOL)
        SYLVA_RESULT_NAME(VK_ERROR_UNKNOWN)
        SYLVA_RESULT_NAME(VK_ERROR_OUT_OF_POOL_MEMORY)
        SYLVA_RESULT_NAME(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        SYLVA_RESULT_NAME(VK_ERROR_FRAGMENTATION)
        SYLVA_RESULT_NAME(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        SYLVA_RESULT_NAME(VK_PIPELINE_COMPILE_REQUIRED)
        SYLVA_RESULT_NAME(VK_ERROR_SURFACE_LOST_KHR)
        SYLVA_RESULT_NAME(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        SYLVA_RESULT_NAME(VK_SUBOPTIMAL_KHR)
        SYLVA_RESULT_NAME(VK_ERROR_OUT_OF_DATE_KHR)
        SYLVA_RESULT_NAME(VK_ERROR_INCOMPATIBLE_DISPLAY_KHR)
        SYLVA_RESULT_NAME(VK_ERROR_VALIDATION_FAILED_EXT)
        SYLVA_RESULT_NAME(VK_ERROR_INVALID_SHADER_NV)
        SYLVA_RESULT_NAME(VK_ERROR_NOT_PERMITTED_KHR)
        SYLVA_RESULT_NAME(VK_ERROR_FULL_SCREEN_EXCLUSIVE_MODE_LOST_EXT)
        SYLVA_RESULT_NAME(VK_THREAD_IDLE_KHR)
        SYLVA_RESULT_NAME(VK_THREAD_DONE_KHR)
        SYLVA_RESULT_NAME(VK_OPERATION_DEFERRED_KHR)
        SYLVA_RESULT_NAME(VK_OPERATION_NOT_DEFERRED_KHR)
        SYLVA_RESULT_NAME(VK_ERROR_COMPRESSION_EXHAUSTED_EXT)
#undef SYLVA_RESULT_NAME
    default:
        return "VkResult(" + std::to_string(int(result)) + ")";
    }
}

std::string vulkanErrorMessage(VkResult result, const char* call, const char* file, int line)
{
    // __FILE__ is the path the compiler was given, absolute under CMake: shown from the repository's root.
    std::string_view where(file);
    if (where.starts_with(SYLVA_SOURCE_PREFIX))
        where.remove_prefix(std::string_view(SYLVA_SOURCE_PREFIX).size());
    return std::string(call) + " failed: " + resultName(result) + " (" + std::string(where) + ":" +
           std::to_string(line) + ")";
}

namespace {

const char* const kDeviceLostExplained =
    "the Vulkan device was lost (the GPU was reset or its driver failed); nothing can be drawn any more";

} // namespace

void throwVulkanError(VkResult result, const char* call, const char* file, int line)
{
    if (result == VK_ERROR_DEVICE_LOST)
        throw DeviceLostError(vulkanErrorMessage(result, call, file, line) + ": " + kDeviceLostExplained);
    throw VulkanError(vulkanErrorMessage(result, call, file, line));
}

void reportTeardownError(VkResult result, const char* call, const char* file, int line) noexcept
{
    try {
        std::fprintf(stderr, "sylva: Vulkan error during teardown: %s\n",
                     vulkanErrorMessage(result, call, file, line).c_str());
    } catch (...) {
        std::fputs("sylva: Vulkan error during teardown (no memory left to describe it)\n", stderr);
    }
}

} // namespace engine
