// Shader modules and graphics pipelines for dynamic rendering (no render pass objects).
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace engine {

VkShaderModule createShaderModule(VkDevice device, std::span<const uint32_t> spirv);

struct VertexLayout {
    std::vector<VkVertexInputBindingDescription> bindings;
    std::vector<VkVertexInputAttributeDescription> attributes;
};

struct GraphicsPipelineInfo {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkShaderModule vertex = VK_NULL_HANDLE;
    VkShaderModule fragment = VK_NULL_HANDLE; // may be null for depth-only passes
    const VertexLayout* vertexLayout = nullptr; // null: vertices are pulled from buffers
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
    bool depthTest = true;
    bool depthWrite = true;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    bool depthBias = false;
    bool blend = false;
    VkFormat colorFormat = VK_FORMAT_UNDEFINED; // UNDEFINED: no colour attachment
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
};

VkPipeline createGraphicsPipeline(VkDevice device, const GraphicsPipelineInfo& info);

} // namespace engine
