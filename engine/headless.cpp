#include "headless.h"

#include "vk/vk_check.h"

#include <cstring>

namespace engine {

OffscreenTarget::OffscreenTarget(const Device& device, uint32_t width, uint32_t height)
    : device_(device), width_(width), height_(height)
{
    color_ = createImage(device_, {width, height, VK_FORMAT_R8G8B8A8_UNORM, // RendererOptions' default colorFormat
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, 1});
    depth_ = createImage(device_, {width, height, VK_FORMAT_D32_SFLOAT, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 1});
    readback_ = createBuffer(device_, VkDeviceSize(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             MemoryUse::Readback);
    allocateCommandBuffers(device_, 1, &cmd_);
    fence_ = createFence(device_, false);
}

OffscreenTarget::~OffscreenTarget()
{
    VK_CHECK_TEARDOWN(vkDeviceWaitIdle(device_.device));
    vkDestroyFence(device_.device, fence_, nullptr);
    vkFreeCommandBuffers(device_.device, device_.commandPool, 1, &cmd_);
    destroyBuffer(device_, readback_);
    destroyImage(device_, depth_);
    destroyImage(device_, color_);
}

FrameStats OffscreenTarget::renderFrame(Renderer& renderer, const Camera& camera, bool readback)
{
    beginCommands(cmd_);

    RenderTarget target;
    target.color = color_.image;
    target.colorView = color_.view;
    target.depth = depth_.image;
    target.depthView = depth_.view;
    target.width = width_;
    target.height = height_;
    target.colorLayoutBefore = VK_IMAGE_LAYOUT_UNDEFINED;
    target.colorLayoutAfter = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    FrameStats stats = renderer.record(cmd_, target, camera, 0);

    if (readback) {
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {width_, height_, 1};
        vkCmdCopyImageToBuffer(cmd_, color_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer, 1, &region);
        VkBufferMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
        toHost.srcStageMask = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
        toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        toHost.srcQueueFamilyIndex = toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        toHost.buffer = readback_.buffer;
        toHost.size = VK_WHOLE_SIZE;
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dep.bufferMemoryBarrierCount = 1;
        dep.pBufferMemoryBarriers = &toHost;
        vkCmdPipelineBarrier2(cmd_, &dep);
    }
    VK_CHECK(vkEndCommandBuffer(cmd_));

    submitCommands(device_, cmd_, fence_);
    VK_CHECK(vkWaitForFences(device_.device, 1, &fence_, VK_TRUE, UINT64_MAX));
    VK_CHECK(vkResetFences(device_.device, 1, &fence_));

    if (readback) {
        pixels_.resize(size_t(width_) * height_ * 4);
        std::memcpy(pixels_.data(), readback_.mapped, pixels_.size());
        for (size_t i = 3; i < pixels_.size(); i += 4)
            pixels_[i] = 255; // opaque, or viewers show a washed-out PNG
    }
    return stats;
}

} // namespace engine
