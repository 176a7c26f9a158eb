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

namespace engine {

using namespace detail;

namespace {

template <size_t N>
std::span<const uint32_t> spirv(const uint32_t (&code)[N])
{
    return {code, N};
}

} // namespace

void Renderer::createPipelines()
{
    VkDevice dev = device_.device;
    VkShaderModule barkVert = createShaderModule(dev, spirv(kSpirv_bark_vert));
    VkShaderModule barkFrag = createShaderModule(dev, spirv(kSpirv_bark_frag));
    VkShaderModule leafVert = createShaderModule(dev, spirv(kSpirv_leaf_vert));
    VkShaderModule leafFrag = createShaderModule(dev, spirv(kSpirv_leaf_frag));
    VkShaderModule leafShadowVert = createShaderModule(dev, spirv(kSpirv_leaf_shadow_vert));
    VkShaderModule leafShadowFrag = createShaderModule(dev, spirv(kSpirv_leaf_shadow_frag));
    VkShaderModule terrainVert = createShaderModule(dev, spirv(kSpirv_terrain_vert));
    VkShaderModule terrainFrag = createShaderModule(dev, spirv(kSpirv_terrain_frag));
    VkShaderModule skyVert = createShaderModule(dev, spirv(kSpirv_sky_vert));
    VkShaderModule skyFrag = createShaderModule(dev, spirv(kSpirv_sky_frag));
    VkShaderModule lineVert = createShaderModule(dev, spirv(kSpirv_lines_vert));
    VkShaderModule lineFrag = createShaderModule(dev, spirv(kSpirv_lines_frag));
    VkShaderModule impostorVert = createShaderModule(dev, spirv(kSpirv_impostor_vert));
    VkShaderModule impostorFrag = createShaderModule(dev, spirv(kSpirv_impostor_frag));
    VkShaderModule backdropVert = createShaderModule(dev, spirv(kSpirv_backdrop_vert));
    VkShaderModule backdropFrag = createShaderModule(dev, spirv(kSpirv_backdrop_frag));

    VertexLayout meshLayout;
    meshLayout.bindings = {{0, sizeof(MeshVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    meshLayout.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(MeshVertex, position)},
                             {1, 0, VK_FORMAT_R8G8B8A8_SNORM, offsetof(MeshVertex, normal)},
                             {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(MeshVertex, uv)}};
    VertexLayout lineLayout;
    lineLayout.bindings = {{0, sizeof(LineVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    lineLayout.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(LineVertex, position)},
                             {1, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(LineVertex, color)}};

    GraphicsPipelineInfo main;
    main.layout = pipelineLayout_;
    main.colorFormat = options_.colorFormat;
    main.depthFormat = options_.depthFormat;

    GraphicsPipelineInfo bark = main;
    bark.vertex = barkVert;
    bark.fragment = barkFrag;
    bark.vertexLayout = &meshLayout;
    barkPipeline_ = createGraphicsPipeline(dev, bark);
    GraphicsPipelineInfo barkCapture = bark;
    barkCapture.depthFormat = VK_FORMAT_D32_SFLOAT;
    barkCapturePipeline_ = createGraphicsPipeline(dev, barkCapture);

    GraphicsPipelineInfo barkShadow = bark;
    barkShadow.fragment = VK_NULL_HANDLE;
    barkShadow.colorFormat = VK_FORMAT_UNDEFINED;
    barkShadow.depthFormat = VK_FORMAT_D32_SFLOAT;
    barkShadow.cull = VK_CULL_MODE_NONE;
    barkShadow.depthBias = true;
    barkShadowPipeline_ = createGraphicsPipeline(dev, barkShadow);

    GraphicsPipelineInfo leaf = main;
    leaf.vertex = leafVert;
    leaf.fragment = leafFrag;
    leaf.cull = VK_CULL_MODE_NONE;
    leafPipeline_ = createGraphicsPipeline(dev, leaf);
    GraphicsPipelineInfo leafCapture = leaf;
    leafCapture.depthFormat = VK_FORMAT_D32_SFLOAT;
    leafCapturePipeline_ = createGraphicsPipeline(dev, leafCapture);

    GraphicsPipelineInfo leafShadow = leaf;
    leafShadow.vertex = leafShadowVert;
    leafShadow.fragment = leafShadowFrag;
    leafShadow.colorFormat = VK_FORMAT_UNDEFINED;
    leafShadow.depthFormat = VK_FORMAT_D32_SFLOAT;
    leafShadow.depthBias = true;
    leafShadowPipeline_ = createGraphicsPipeline(dev, leafShadow);

    GraphicsPipelineInfo terrain = main;
    terrain.vertex = terrainVert;
    terrain.fragment = terrainFrag;
    terrain.vertexLayout = &meshLayout;
    terrainPipeline_ = createGraphicsPipeline(dev, terrain);

    GraphicsPipelineInfo impostor = main;
    impostor.vertex = impostorVert;
    impostor.fragment = impostorFrag;
    impostor.cull = VK_CULL_MODE_NONE;
    impostorPipeline_ = createGraphicsPipeline(dev, impostor);

    GraphicsPipelineInfo sky = main;
    sky.vertex = skyVert;
    sky.fragment = skyFrag;
    sky.cull = VK_CULL_MODE_NONE;
    sky.depthWrite = false;
    sky.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    skyPipeline_ = createGraphicsPipeline(dev, sky);

    GraphicsPipelineInfo lines = main;
    lines.vertex = lineVert;
    lines.fragment = lineFrag;
    lines.vertexLayout = &lineLayout;
    lines.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    lines.cull = VK_CULL_MODE_NONE;
    lines.depthWrite = false;
    lines.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    lines.blend = true;
    linePipeline_ = createGraphicsPipeline(dev, lines);

    GraphicsPipelineInfo backdrop = main;
    backdrop.vertex = backdropVert;
    backdrop.fragment = backdropFrag;
    backdrop.cull = VK_CULL_MODE_NONE;
    backdrop.depthWrite = false;
    backdrop.blend = true;
    backdropPipeline_ = createGraphicsPipeline(dev, backdrop);

    for (VkShaderModule m : {barkVert, barkFrag, leafVert, leafFrag, leafShadowVert, leafShadowFrag, terrainVert, terrainFrag, skyVert,
                             skyFrag, lineVert, lineFrag, impostorVert, impostorFrag, backdropVert, backdropFrag})
        vkDestroyShaderModule(dev, m, nullptr);
}

} // namespace engine
