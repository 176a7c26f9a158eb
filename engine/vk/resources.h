// Buffers and images: plain structs with create/destroy functions, one allocation each (Sylva keeps
// few, large resources: arenas, not one buffer per tree).
#pragma once

#include "device.h"

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>

namespace engine {

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    void* mapped = nullptr; // host-visible buffers (and host-visible device-local ones) stay mapped for their lifetime
};

enum class MemoryUse {
    Device,   // device-local; filled through uploads (mapped too when the host sees that memory)
    Upload,   // host-visible and coherent: staging, per-frame uniforms
    Readback, // host-visible, cached where possible: image readback
};

Buffer createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use);
void destroyBuffer(const Device& device, Buffer& buffer);

// Copies `size` bytes into `dst` at `offset`: straight into a mapped buffer (host-visible memory, device-
// local ones included; the caller makes sure the device is not using that range), otherwise through a
// staging buffer, waiting for the copy.
void uploadBuffer(const Device& device, const Buffer& dst, VkDeviceSize offset, const void* data, VkDeviceSize size);

struct GpuImage {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0, height = 0, mipLevels = 1;
    uint32_t layers = 1; // more than one: an array image, viewed as a 2D array
};

struct GpuImageCreateInfo {
    uint32_t width = 1;
    uint32_t height = 1;
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    uint32_t mipLevels = 1;
    uint32_t layers = 1;
};

GpuImage createImage(const Device& device, const GpuImageCreateInfo& info);
void destroyImage(const Device& device, GpuImage& image);

// Uploads RGBA8 pixels (the layers one after the other) into mip 0, generates the other mips by blitting, and leaves the image in
// SHADER_READ_ONLY_OPTIMAL. The image needs TRANSFER_SRC | TRANSFER_DST | SAMPLED usage.
void uploadTexture(const Device& device, const GpuImage& image, const uint8_t* rgba);

// Records the mip chain of a colour image whose level 0 was just written (in `level0Layout`, by
// `srcStage`/`srcAccess`) by successive linear blits, leaving every level SHADER_READ_ONLY_OPTIMAL
// for the fragment stage. The image needs TRANSFER_SRC | TRANSFER_DST usage.
void recordMipChain(VkCommandBuffer cmd, const GpuImage& image, VkImageLayout level0Layout,
                    VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess);

// A synchronization2 image barrier over all mips of a colour or depth image.
VkImageMemoryBarrier2 imageBarrier(VkImage image, VkImageAspectFlags aspect, VkPipelineStageFlags2 srcStage,
                                   VkAccessFlags2 srcAccess, VkImageLayout oldLayout, VkPipelineStageFlags2 dstStage,
                                   VkAccessFlags2 dstAccess, VkImageLayout newLayout, uint32_t mipLevels = 1);
void pipelineBarrier(VkCommandBuffer cmd, const VkImageMemoryBarrier2* barriers, uint32_t count);

} // namespace engine
