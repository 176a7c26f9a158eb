#include "swapchain.h"

#include "vk/vk_check.h"

#include <algorithm>

namespace engine {

VkFormat chooseSwapchainFormat(const Device& device, VkSurfaceKHR surface)
{
    uint32_t count = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical, surface, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical, surface, &count, formats.data()));
    // UNORM: the shaders write sRGB-encoded colours themselves (shaders/common.glsl), and ImGui's
    // colours are authored encoded.
    for (VkFormat want : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
        for (const VkSurfaceFormatKHR& f : formats)
            if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
                return want;
    throw VulkanError("the window surface offers no 8-bit UNORM format in the sRGB colour space");
}

bool createSwapchain(const Device& device, VkSurfaceKHR surface, VkFormat format, uint32_t width, uint32_t height,
                     Swapchain& sc)
{
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physical, surface, &caps));
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) {
        extent.width = std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height = std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    if (extent.width == 0 || extent.height == 0)
        return false;

    uint32_t imageCount = std::max(caps.minImageCount + 1, 2u);
    if (caps.maxImageCount > 0)
        imageCount = std::min(imageCount, caps.maxImageCount);
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    info.minImageCount = imageCount;
    info.imageFormat = format;
    info.imageColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    // TRANSFER_SRC for screenshots.
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;
    info.clipped = VK_TRUE;
    info.oldSwapchain = sc.swapchain;
    VkSwapchainKHR created;
    VK_CHECK(vkCreateSwapchainKHR(device.device, &info, nullptr, &created));
    destroySwapchain(device, sc);
    sc.swapchain = created;
    sc.format = format;
    sc.width = extent.width;
    sc.height = extent.height;

    uint32_t count = 0;
    VK_CHECK(vkGetSwapchainImagesKHR(device.device, sc.swapchain, &count, nullptr));
    sc.images.resize(count);
    VK_CHECK(vkGetSwapchainImagesKHR(device.device, sc.swapchain, &count, sc.images.data()));
    sc.views.resize(count);
    for (uint32_t i = 0; i < count; ++i) {
        VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        view.image = sc.images[i];
        view.viewType = VK_IMAGE_VIEW_TYPE_2D;
        view.format = format;
        view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VK_CHECK(vkCreateImageView(device.device, &view, nullptr, &sc.views[i]));
    }
    return true;
}

void destroySwapchain(const Device& device, Swapchain& sc)
{
    for (VkImageView v : sc.views)
        vkDestroyImageView(device.device, v, nullptr);
    sc.views.clear();
    sc.images.clear();
    if (sc.swapchain)
        vkDestroySwapchainKHR(device.device, sc.swapchain, nullptr);
    sc.swapchain = VK_NULL_HANDLE;
}

} // namespace engine
