// Dynamic rendering (no render pass objects): beginning a pass over colour and depth images, and the
// dynamic viewport every pipeline takes (vk/pipeline.h).
#pragma once

#include <vulkan/vulkan.h>

namespace engine {

// The images a pass draws into, in COLOR_ATTACHMENT_OPTIMAL and DEPTH_ATTACHMENT_OPTIMAL.
struct RenderingTargets {
    VkImageView color = VK_NULL_HANDLE; // null: depth only
    bool clearColor = false;            // to transparent black; otherwise the pass covers every pixel
    VkImageView depth = VK_NULL_HANDLE; // always cleared to 1
    bool storeDepth = false;            // kept for later reading (a shadow map); otherwise discarded
    VkExtent2D extent{};
};

void beginRendering(VkCommandBuffer cmd, const RenderingTargets& targets);

// Viewport (depth 0 to 1) and scissor over the same rectangle.
void setViewportAndScissor(VkCommandBuffer cmd, VkRect2D area);

} // namespace engine
