// Headless rendering (docs/renderer.md): the renderer draws into an offscreen image that is copied to
// a host buffer and returned as opaque RGBA8 pixels. Driven by frame count, never by the wall clock,
// so the same scene gives the same pixels.
#pragma once

#include "renderer.h"
#include "vk/device.h"
#include "vk/resources.h"

#include <cstdint>
#include <vector>

namespace engine {

class OffscreenTarget {
public:
    // The colour image is R8G8B8A8_UNORM holding sRGB-encoded values (the shaders encode them,
    // shaders/common.glsl), so its bytes are what a PNG holds; depth is D32.
    OffscreenTarget(const Device& device, uint32_t width, uint32_t height);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }

    // Records, submits and waits for one frame; with `readback`, copies the image into pixels()
    // (alpha forced to 255). Returns the renderer's statistics for the frame.
    FrameStats renderFrame(Renderer& renderer, const Camera& camera, bool readback);

    const std::vector<uint8_t>& pixels() const { return pixels_; }

private:
    const Device& device_;
    uint32_t width_, height_;
    GpuImage color_, depth_;
    Buffer readback_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    std::vector<uint8_t> pixels_;
};

} // namespace engine
