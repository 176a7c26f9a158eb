// The renderer's pipelines, from the SPIR-V compiled at build time.
#include "renderer_internal.h"
#include "vk/pipeline.h"

#include "bark_frag.spv.h"
#include "bark_vert.spv.h"
#include "backdrop_frag.spv.h"
#include "backdrop_vert.spv.h"
#include "impostor_frag.spv.h"
#include "impostor_vert.spv.h"
#include "leaf_frag.spv.h"
#include "leaf_shadow_frag.spv.h"
#include "leaf_shadow_vert.spv.h"
#include "leaf_vert.spv.h"
#include "lines_frag.spv.h"
#include "lines_vert.spv.h"
#include "sky_frag.spv.h"
#include "sky_vert.spv.h"
#include "terrain_frag.spv.h"
#include "terrain_vert.spv.h"

#include <cstddef>
#include <iterator>
#include <map>

namespace engine {

using namespace detail;

namespace {

template <size_t N>
std::span<const uint32_t> spirv(const uint32_t (&code)[N])
{
    return {code, N};
}

// What a pipeline draws into: the colour target (main), an impostor cell (capture: colour with the
// D32 depth of its own image) or the shadow map (depth only, with depth bias).
enum class Target { Main, Capture, Shadow };
enum class Vertices { Pulled, Tree, Mesh, Lines }; // pulled: the vertex shader reads storage buffers

// One row a pipeline: its shaders and what differs from GraphicsPipelineInfo's defaults (triangles,
// back faces culled, depth tested LESS and written, no blending).
struct PipelineDesc {
    uint32_t id; // Renderer::PipelineId
    std::span<const uint32_t> vertex, fragment; // no fragment: depth only
    Target target = Target::Main;
    Vertices vertices = Vertices::Pulled;
    VkCullModeFlags cull = VK_CULL_MODE_NONE;
    bool depthWrite = true;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    bool blend = false;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
};

const VertexLayout& meshLayout()
{
    static const VertexLayout layout{{{0, sizeof(MeshVertex), VK_VERTEX_INPUT_RATE_VERTEX}},
                                     {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(MeshVertex, position)},
                                      {1, 0, VK_FORMAT_R8G8B8A8_SNORM, offsetof(MeshVertex, normal)},
                                      {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(MeshVertex, uv)}}};
    return layout;
}

// A tree mesh's compact vertex (TreeVertex): unorm16 position and flag, octahedral snorm16 normal, half uv.
const VertexLayout& treeLayout()
{
    static const VertexLayout layout{{{0, sizeof(TreeVertex), VK_VERTEX_INPUT_RATE_VERTEX}},
                                     {{0, 0, VK_FORMAT_R16G16B16A16_UNORM, offsetof(TreeVertex, position)},
                                      {1, 0, VK_FORMAT_R16G16_SNORM, offsetof(TreeVertex, normal)},
                                      {2, 0, VK_FORMAT_R16G16_SFLOAT, offsetof(TreeVertex, uv)}}};
    return layout;
}

const VertexLayout& lineLayout()
{
    static const VertexLayout layout{{{0, sizeof(LineVertex), VK_VERTEX_INPUT_RATE_VERTEX}},
                                     {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(LineVertex, position)},
                                      {1, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(LineVertex, color)}}};
    return layout;
}

} // namespace

void Renderer::createPipelines()
{
    constexpr VkCullModeFlags back = VK_CULL_MODE_BACK_BIT;
    constexpr VkCompareOp lessEqual = VK_COMPARE_OP_LESS_OR_EQUAL;
    const auto barkVert = spirv(kSpirv_bark_vert), barkFrag = spirv(kSpirv_bark_frag);
    const auto leafVert = spirv(kSpirv_leaf_vert), leafFrag = spirv(kSpirv_leaf_frag);
    // Sky, lines and backdrop test depth without writing it; the sky and the lines draw on the far
    // plane and on surfaces, hence LESS_OR_EQUAL.
    const PipelineDesc table[] = {
        {.id = kBarkPipeline, .vertex = barkVert, .fragment = barkFrag, .vertices = Vertices::Tree, .cull = back},
        {.id = kBarkCapturePipeline, .vertex = barkVert, .fragment = barkFrag, .target = Target::Capture,
         .vertices = Vertices::Tree, .cull = back},
        {.id = kBarkShadowPipeline, .vertex = barkVert, .target = Target::Shadow, .vertices = Vertices::Tree},
        {.id = kLeafPipeline, .vertex = leafVert, .fragment = leafFrag},
        {.id = kLeafCapturePipeline, .vertex = leafVert, .fragment = leafFrag, .target = Target::Capture},
        {.id = kLeafShadowPipeline, .vertex = spirv(kSpirv_leaf_shadow_vert),
         .fragment = spirv(kSpirv_leaf_shadow_frag), .target = Target::Shadow},
        {.id = kTerrainPipeline, .vertex = spirv(kSpirv_terrain_vert), .fragment = spirv(kSpirv_terrain_frag),
         .vertices = Vertices::Mesh, .cull = back},
        {.id = kImpostorPipeline, .vertex = spirv(kSpirv_impostor_vert), .fragment = spirv(kSpirv_impostor_frag)},
        {.id = kSkyPipeline, .vertex = spirv(kSpirv_sky_vert), .fragment = spirv(kSpirv_sky_frag), .depthWrite = false,
         .depthCompare = lessEqual},
        {.id = kLinePipeline, .vertex = spirv(kSpirv_lines_vert), .fragment = spirv(kSpirv_lines_frag),
         .vertices = Vertices::Lines, .depthWrite = false, .depthCompare = lessEqual, .blend = true,
         .topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST},
        {.id = kBackdropPipeline, .vertex = spirv(kSpirv_backdrop_vert), .fragment = spirv(kSpirv_backdrop_frag),
         .depthWrite = false, .blend = true},
    };
    static_assert(std::size(table) == kPipelineCount);

    VkDevice dev = device_.device;
    std::map<const uint32_t*, VkShaderModule> modules; // a module per SPIR-V array, shared by its rows
    auto module = [&](std::span<const uint32_t> code) {
        if (code.empty())
            return VkShaderModule(VK_NULL_HANDLE);
        auto [at, added] = modules.try_emplace(code.data(), VK_NULL_HANDLE);
        if (added)
            at->second = createShaderModule(dev, code);
        return at->second;
    };
    for (const PipelineDesc& d : table) {
        GraphicsPipelineInfo info;
        info.layout = pipelineLayout_;
        info.vertex = module(d.vertex);
        info.fragment = module(d.fragment);
        info.vertexLayout = d.vertices == Vertices::Tree ? &treeLayout()
                            : d.vertices == Vertices::Mesh ? &meshLayout()
                            : d.vertices == Vertices::Lines ? &lineLayout() : nullptr;
        info.topology = d.topology;
        info.cull = d.cull;
        info.depthWrite = d.depthWrite;
        info.depthCompare = d.depthCompare;
        info.depthBias = d.target == Target::Shadow;
        info.blend = d.blend;
        info.colorFormat = d.target == Target::Shadow ? VK_FORMAT_UNDEFINED : options_.colorFormat;
        info.depthFormat = d.target == Target::Main ? options_.depthFormat : VK_FORMAT_D32_SFLOAT;
        pipelines_[d.id] = createGraphicsPipeline(dev, info);
    }
    for (const auto& [code, m] : modules)
        vkDestroyShaderModule(dev, m, nullptr);
}

void Renderer::destroyPipelines()
{
    for (VkPipeline& p : pipelines_) {
        vkDestroyPipeline(device_.device, p, nullptr);
        p = VK_NULL_HANDLE;
    }
}

void Renderer::bindPipeline(VkCommandBuffer cmd, PipelineId id) const
{
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_[id]);
}

} // namespace engine
