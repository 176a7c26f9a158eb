#include "resources.h"

#include "vk_check.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstring>

namespace engine {

namespace {

uint32_t findMemoryType(const Device& device, uint32_t typeBits, VkMemoryPropertyFlags required,
                        VkMemoryPropertyFlags preferred)
{
    for (VkMemoryPropertyFlags want : {required | preferred, required})
        for (uint32_t i = 0; i < device.memory.memoryTypeCount; ++i)
            if ((typeBits & (1u << i)) && (device.memory.memoryTypes[i].propertyFlags & want) == want)
                return i;
    throw VulkanError("no Vulkan memory type fits the resource");
}

// Memory for a buffer or an image with these requirements; `flags` receives its type's properties.
VkDeviceMemory allocateMemory(const Device& device, const VkMemoryRequirements& req, VkMemoryPropertyFlags required,
                              VkMemoryPropertyFlags preferred, VkMemoryPropertyFlags* flags = nullptr)
{
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = findMemoryType(device, req.memoryTypeBits, required, preferred);
    if (flags)
        *flags = device.memory.memoryTypes[alloc.memoryTypeIndex].propertyFlags;
    VkDeviceMemory memory;
    VK_CHECK(vkAllocateMemory(device.device, &alloc, nullptr, &memory));
    return memory;
}

// A large mapping (lavapipe's device memory is the process's own) asks for transparent huge pages
// where the kernel offers them on request: a first touch then faults once per 2 MiB instead of once
// per 4 KiB, and filling an arena was mostly faults. Advice only: ignored where refused.
void adviseHugePages(void* data, VkDeviceSize size)
{
    constexpr uintptr_t kHuge = uintptr_t(2) << 20;
    const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + uintptr_t(size)) & ~(kHuge - 1);
    if (end > begin)
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

} // namespace

Buffer createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use)
{
    Buffer b;
    b.size = std::max<VkDeviceSize>(size, 16);
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = b.size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(device.device, &info, nullptr, &b.buffer));

    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device.device, b.buffer, &req);
    VkMemoryPropertyFlags required = 0, preferred = 0;
    switch (use) {
    case MemoryUse::Device: required = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
    case MemoryUse::Upload:
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        break;
    case MemoryUse::Readback:
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
        break;
    }
    VkMemoryPropertyFlags flags = 0;
    b.memory = allocateMemory(device, req, required, preferred, &flags);
    VK_CHECK(vkBindBufferMemory(device.device, b.buffer, b.memory, 0));
    // Device-local memory that the host sees too (lavapipe's, an integrated GPU's) is mapped as well, so
    // uploadBuffer fills a fresh arena with one copy instead of a staging buffer and a transfer.
    constexpr VkMemoryPropertyFlags kHostWritable = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    if (use != MemoryUse::Device || (flags & kHostWritable) == kHostWritable)
        VK_CHECK(vkMapMemory(device.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
    if (b.mapped)
        adviseHugePages(b.mapped, b.size);
    return b;
}

void destroyBuffer(const Device& device, Buffer& b)
{
    // Null handles are allowed: a buffer never created, or destroyed already.
    vkDestroyBuffer(device.device, b.buffer, nullptr);
    vkFreeMemory(device.device, b.memory, nullptr);
    b = Buffer{};
}

void uploadBuffer(const Device& device, const Buffer& dst, VkDeviceSize offset, const void* data, VkDeviceSize size)
{
    if (size == 0)
        return;
    if (dst.mapped) {
        std::memcpy(static_cast<char*>(dst.mapped) + offset, data, size);
        return;
    }
    Buffer staging = createBuffer(device, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
    std::memcpy(staging.mapped, data, size);
    submitAndWait(device, [&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, offset, size};
        vkCmdCopyBuffer(cmd, staging.buffer, dst.buffer, 1, &region);
    });
    destroyBuffer(device, staging);
}

GpuImage createImage(const Device& device, const GpuImageCreateInfo& ci)
{
    GpuImage img;
    img.format = ci.format;
    img.width = ci.width;
    img.height = ci.height;
    img.mipLevels = ci.mipLevels;
    img.layers = ci.layers;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = ci.format;
    info.extent = {ci.width, ci.height, 1};
    info.mipLevels = ci.mipLevels;
    info.arrayLayers = ci.layers;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = ci.usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VK_CHECK(vkCreateImage(device.device, &info, nullptr, &img.image));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device.device, img.image, &req);
    img.memory = allocateMemory(device, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0);
    VK_CHECK(vkBindImageMemory(device.device, img.image, img.memory, 0));

    bool depth = ci.format == VK_FORMAT_D32_SFLOAT || ci.format == VK_FORMAT_D24_UNORM_S8_UINT ||
                 ci.format == VK_FORMAT_D16_UNORM;
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = img.image;
    view.viewType = ci.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    view.format = ci.format;
    view.subresourceRange = {VkImageAspectFlags(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT), 0,
                             ci.mipLevels, 0, ci.layers};
    VK_CHECK(vkCreateImageView(device.device, &view, nullptr, &img.view));
    return img;
}

void destroyImage(const Device& device, GpuImage& img)
{
    vkDestroyImageView(device.device, img.view, nullptr); // null handles are allowed, as above
    vkDestroyImage(device.device, img.image, nullptr);
    vkFreeMemory(device.device, img.memory, nullptr);
    img = GpuImage{};
}

VkImageMemoryBarrier2 imageBarrier(VkImage image, VkImageAspectFlags aspect, VkPipelineStageFlags2 srcStage,
                                   VkAccessFlags2 srcAccess, VkImageLayout oldLayout, VkPipelineStageFlags2 dstStage,
                                   VkAccessFlags2 dstAccess, VkImageLayout newLayout, uint32_t mipLevels)
{
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.oldLayout = oldLayout;
    b.newLayout = newLayout;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, 0, mipLevels, 0, VK_REMAINING_ARRAY_LAYERS}; // every layer of an array
    return b;
}

void pipelineBarrier(VkCommandBuffer cmd, const VkImageMemoryBarrier2* barriers, uint32_t count)
{
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = count;
    dep.pImageMemoryBarriers = barriers;
    vkCmdPipelineBarrier2(cmd, &dep);
}

void recordMipChain(VkCommandBuffer cmd, const GpuImage& img, VkImageLayout level0Layout,
                    VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess)
{
    // Level i-1 becomes a transfer source, then is blitted down into level i (whose old contents go).
    int32_t w = int32_t(img.width), h = int32_t(img.height);
    VkImageLayout previousLayout = level0Layout;
    VkPipelineStageFlags2 previousStage = srcStage;
    VkAccessFlags2 previousAccess = srcAccess;
    for (uint32_t level = 1; level < img.mipLevels; ++level) {
        VkImageMemoryBarrier2 barriers[2] = {
            imageBarrier(img.image, VK_IMAGE_ASPECT_COLOR_BIT, previousStage, previousAccess, previousLayout,
                         VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL),
            imageBarrier(img.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_NONE, 0, VK_IMAGE_LAYOUT_UNDEFINED,
                         VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL)};
        barriers[0].subresourceRange.baseMipLevel = level - 1;
        barriers[1].subresourceRange.baseMipLevel = level;
        pipelineBarrier(cmd, barriers, 2);
        VkImageBlit blit{};
        blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, img.layers};
        blit.srcOffsets[1] = {w, h, 1};
        w = std::max(w / 2, 1);
        h = std::max(h / 2, 1);
        blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, img.layers};
        blit.dstOffsets[1] = {w, h, 1};
        vkCmdBlitImage(cmd, img.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, img.image,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
        previousLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        previousStage = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
        previousAccess = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    }
    VkImageMemoryBarrier2 done[2];
    uint32_t n = 0;
    if (img.mipLevels > 1) {
        done[n] = imageBarrier(img.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                               VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        done[n].subresourceRange.levelCount = img.mipLevels - 1;
        ++n;
    }
    done[n] = imageBarrier(img.image, VK_IMAGE_ASPECT_COLOR_BIT, previousStage, previousAccess, previousLayout,
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    done[n].subresourceRange.baseMipLevel = img.mipLevels - 1;
    done[n].subresourceRange.levelCount = 1;
    ++n;
    pipelineBarrier(cmd, done, n);
}

void uploadTexture(const Device& device, const GpuImage& img, const uint8_t* rgba)
{
    VkDeviceSize size = VkDeviceSize(img.width) * img.height * 4 * img.layers;
    Buffer staging = createBuffer(device, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
    std::memcpy(staging.mapped, rgba, size);
    submitAndWait(device, [&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier2 toDst = imageBarrier(img.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_NONE, 0,
                                                   VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                                                   VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, img.mipLevels);
        pipelineBarrier(cmd, &toDst, 1);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, img.layers};
        region.imageExtent = {img.width, img.height, 1};
        vkCmdCopyBufferToImage(cmd, staging.buffer, img.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);

        recordMipChain(cmd, img, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                       VK_ACCESS_2_TRANSFER_WRITE_BIT);
    });
    destroyBuffer(device, staging);
}

} // namespace engine
