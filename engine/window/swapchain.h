// A swapchain for a window surface (8-bit UNORM in the sRGB colour space, FIFO), recreated on resize.
#pragma once

#include "vk/device.h"
#include "vk/resources.h"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace engine {

struct Swapchain {
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0, height = 0;
    std::vector<VkImage> images;
    std::vector<VkImageView> views;
};

// The colour format the swapchain will use for `surface`: B8G8R8A8_UNORM or R8G8B8A8_UNORM, never an
// _SRGB format (the shaders encode sRGB themselves). Throws VulkanError when the surface offers neither.
VkFormat chooseSwapchainFormat(const Device& device, VkSurfaceKHR surface);

// Creates (or recreates, passing the old one) the swapchain at the surface's current size, or at
// width x height when the surface leaves it to the application. Returns false while the surface has
// no area (a minimized window): the caller waits and tries again.
bool createSwapchain(const Device& device, VkSurfaceKHR surface, VkFormat format, uint32_t width, uint32_t height,
                     Swapchain& swapchain);
void destroySwapchain(const Device& device, Swapchain& swapchain);

} // namespace engine
