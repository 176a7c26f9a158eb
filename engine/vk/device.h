// Vulkan instance and device: Vulkan 1.3 with dynamic rendering and synchronization2, the device the
// user chose (device_choice.h) or else the best one (a discrete GPU first, lavapipe as the fallback),
// and the validation layer with synchronization validation and a messenger that counts errors.
#pragma once

#include "device_choice.h"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

namespace engine {

struct DeviceOptions {
    bool validation = false;                     // VK_LAYER_KHRONOS_validation + sync validation
    std::string choice;                          // "" = the best; else chooseDevice (device_choice.h)
    std::vector<const char*> instanceExtensions; // e.g. GLFW's surface extensions
    bool swapchain = false;                      // enable VK_KHR_swapchain on the device
};

struct Device {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    VkQueue queue = VK_NULL_HANDLE;
    VkCommandPool commandPool = VK_NULL_HANDLE; // resettable buffers, for one-off uploads and frames
    VkPhysicalDeviceProperties properties{};
    VkPhysicalDeviceMemoryProperties memory{};
    std::string name;   // e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string driver; // driver name and info, e.g. "llvmpipe Mesa 22.3.6"
    bool validation = false;
};

// Creates the instance and device. A choice that names no device throws DeviceChoiceError
// (device_choice.h: bad input, whose message lists the devices); anything else that fails (no
// suitable device, missing features or layers, a failed call) throws VulkanError.
Device createDevice(const DeviceOptions& options);
void destroyDevice(Device& device);

// Names of the physical devices, in enumeration order, for `--device` help and errors.
std::vector<std::string> listDevices(VkInstance instance);

// Validation messages of error severity seen by any device's messenger since the process started
// (or the last reset). Leak errors arrive at vkDestroyDevice: read this after teardown too.
uint32_t validationErrorCount();
void resetValidationErrorCount();

// Primary command buffers from the device's pool, and fences.
void allocateCommandBuffers(const Device& device, uint32_t count, VkCommandBuffer* buffers);
VkFence createFence(const Device& device, bool signaled);
// Resets `cmd` and begins it for one submission.
void beginCommands(VkCommandBuffer cmd);

// Semaphores a submission waits on and signals (either may be null).
struct SubmitSemaphores {
    const VkSemaphoreSubmitInfo* wait = nullptr;
    const VkSemaphoreSubmitInfo* signal = nullptr;
};
// Submits one recorded command buffer to the device's queue, signalling `fence` (may be null).
void submitCommands(const Device& device, VkCommandBuffer cmd, VkFence fence, const SubmitSemaphores& semaphores = {});

// Runs `record` on a one-off command buffer and waits for it to finish.
template <typename F>
void submitAndWait(const Device& device, F&& record);

VkCommandBuffer beginOneOff(const Device& device);
void endOneOffAndWait(const Device& device, VkCommandBuffer cmd);

template <typename F>
void submitAndWait(const Device& device, F&& record)
{
    VkCommandBuffer cmd = beginOneOff(device);
    record(cmd);
    endOneOffAndWait(device, cmd);
}

} // namespace engine
