#include "renderer.h"

#include "textures/texture_gen.h"
#include "vk/pipeline.h"
#include "vk/vk_check.h"

#include "interop.h"

#include "bark_frag.spv.h"
#include "bark_vert.spv.h"
#include "leaf_frag.spv.h"
#include "leaf_shadow_frag.spv.h"
#include "leaf_vert.spv.h"
#include "lines_frag.spv.h"
#include "lines_vert.spv.h"
#include "sky_frag.spv.h"
#include "sky_vert.spv.h"
#include "terrain_frag.spv.h"
#include "terrain_vert.spv.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace engine {

// The std140/std430 layouts the shaders expect (shaders/interop.h).
static_assert(sizeof(shader::FrameUniforms) == 3 * 64 + 8 * 16);
static_assert(offsetof(shader::FrameUniforms, cameraPosition) == 192);
static_assert(offsetof(shader::FrameUniforms, shadowParams) == 192 + 7 * 16);
static_assert(sizeof(shader::TreeInstance) == 48);
static_assert(sizeof(shader::DrawConstants) == 16);
static_assert(sizeof(LeafCard) == shader::kLeafWords * 4);

namespace {

constexpr VkBufferUsageFlags kArena = VK_BUFFER_USAGE_TRANSFER_DST_BIT;

template <size_t N>
std::span<const uint32_t> spirv(const uint32_t (&code)[N])
{
    return {code, N};
}

VkPipelineStageFlags2 kFragmentTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

// A device-local arena of at least 16 bytes (Vulkan has no empty buffers), filled by uploads.
Buffer makeArena(const Device& device, VkDeviceSize bytes, VkBufferUsageFlags usage)
{
    return createBuffer(device, std::max<VkDeviceSize>(bytes, 16), usage | kArena, MemoryUse::Device);
}

} // namespace

glm::mat4 Renderer::viewProjection(const Camera& c, float aspect)
{
    glm::mat4 view = glm::lookAt(c.position, c.position + c.forward, c.up);
    glm::mat4 proj = glm::perspective(c.fovY, aspect, c.nearPlane, c.farPlane);
    proj[1][1] *= -1.0f; // Vulkan's framebuffer y points down
    return proj * view;
}

Renderer::Renderer(const Device& device, const RendererOptions& options) : device_(device), options_(options)
{
    VkDevice dev = device_.device;

    VkDescriptorSetLayoutBinding bindings[] = {
        {shader::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
         VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {shader::kBindingInstances, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
        {shader::kBindingLeaves, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
        {shader::kBindingLeafTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {shader::kBindingBarkTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {shader::kBindingShadowMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    };
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = uint32_t(std::size(bindings));
    setInfo.pBindings = bindings;
    VK_CHECK(vkCreateDescriptorSetLayout(dev, &setInfo, nullptr, &setLayout_));

    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                             sizeof(shader::DrawConstants)};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(dev, &layoutInfo, nullptr, &pipelineLayout_));

    const uint32_t slots = options_.framesInFlight;
    VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, slots},
                                    {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * slots},
                                    {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 3 * slots}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = slots;
    poolInfo.poolSizeCount = uint32_t(std::size(sizes));
    poolInfo.pPoolSizes = sizes;
    VK_CHECK(vkCreateDescriptorPool(dev, &poolInfo, nullptr, &descriptorPool_));
    std::vector<VkDescriptorSetLayout> layouts(slots, setLayout_);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = descriptorPool_;
    alloc.descriptorSetCount = slots;
    alloc.pSetLayouts = layouts.data();
    sets_.resize(slots);
    VK_CHECK(vkAllocateDescriptorSets(dev, &alloc, sets_.data()));

    // Textures Sylva generates itself, once (no asset files).
    for (auto [image, pixels] : {std::pair{&leafTexture_, makeLeafTexture(256)}, std::pair{&barkTexture_, makeBarkTexture(256)}}) {
        uint32_t mips = uint32_t(std::floor(std::log2(double(std::max(pixels.width, pixels.height))))) + 1;
        *image = createImage(device_, {uint32_t(pixels.width), uint32_t(pixels.height), VK_FORMAT_R8G8B8A8_SRGB,
                                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                           VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                       mips});
        uploadTexture(device_, *image, pixels.rgba.data());
    }
    VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler.magFilter = VK_FILTER_LINEAR;
    sampler.minFilter = VK_FILTER_LINEAR;
    sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    sampler.addressModeU = sampler.addressModeV = sampler.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    sampler.maxLod = VK_LOD_CLAMP_NONE;
    VK_CHECK(vkCreateSampler(dev, &sampler, nullptr, &textureSampler_));
    VkSamplerCreateInfo shadow = sampler;
    shadow.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    shadow.addressModeU = shadow.addressModeV = shadow.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    shadow.compareEnable = VK_TRUE;
    shadow.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    shadow.maxLod = 0;
    VK_CHECK(vkCreateSampler(dev, &shadow, nullptr, &shadowSampler_));

    shadowMap_ = createImage(device_, {options_.shadowMapSize, options_.shadowMapSize, VK_FORMAT_D32_SFLOAT,
                                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT, 1});

    frameUniforms_.resize(slots);
    lineBuffers_.resize(slots);
    lineCounts_.assign(slots, 0);
    for (uint32_t i = 0; i < slots; ++i)
        frameUniforms_[i] = createBuffer(device_, sizeof(shader::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                         MemoryUse::Upload);

    setTreeMeshes({});
    setInstances({});
    createPipelines();
}

Renderer::~Renderer()
{
    VkDevice dev = device_.device;
    vkDeviceWaitIdle(dev);
    for (VkPipeline p : {barkPipeline_, barkShadowPipeline_, leafPipeline_, leafShadowPipeline_, terrainPipeline_,
                         skyPipeline_, linePipeline_})
        vkDestroyPipeline(dev, p, nullptr);
    for (Buffer* b : {&barkVertices_, &barkIndices_, &leafCards_, &instances_, &barkCommands_, &leafCommands_,
                      &terrainVertices_, &terrainIndices_})
        destroyBuffer(device_, *b);
    for (Buffer& b : frameUniforms_)
        destroyBuffer(device_, b);
    for (Buffer& b : lineBuffers_)
        destroyBuffer(device_, b);
    destroyImage(device_, leafTexture_);
    destroyImage(device_, barkTexture_);
    destroyImage(device_, shadowMap_);
    vkDestroySampler(dev, textureSampler_, nullptr);
    vkDestroySampler(dev, shadowSampler_, nullptr);
    vkDestroyDescriptorPool(dev, descriptorPool_, nullptr);
    vkDestroyPipelineLayout(dev, pipelineLayout_, nullptr);
    vkDestroyDescriptorSetLayout(dev, setLayout_, nullptr);
}

void Renderer::createPipelines()
{
    VkDevice dev = device_.device;
    VkShaderModule barkVert = createShaderModule(dev, spirv(kSpirv_bark_vert));
    VkShaderModule barkFrag = createShaderModule(dev, spirv(kSpirv_bark_frag));
    VkShaderModule leafVert = createShaderModule(dev, spirv(kSpirv_leaf_vert));
    VkShaderModule leafFrag = createShaderModule(dev, spirv(kSpirv_leaf_frag));
    VkShaderModule leafShadowFrag = createShaderModule(dev, spirv(kSpirv_leaf_shadow_frag));
    VkShaderModule terrainVert = createShaderModule(dev, spirv(kSpirv_terrain_vert));
    VkShaderModule terrainFrag = createShaderModule(dev, spirv(kSpirv_terrain_frag));
    VkShaderModule skyVert = createShaderModule(dev, spirv(kSpirv_sky_vert));
    VkShaderModule skyFrag = createShaderModule(dev, spirv(kSpirv_sky_frag));
    VkShaderModule lineVert = createShaderModule(dev, spirv(kSpirv_lines_vert));
    VkShaderModule lineFrag = createShaderModule(dev, spirv(kSpirv_lines_frag));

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

    GraphicsPipelineInfo leafShadow = leaf;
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

    for (VkShaderModule m : {barkVert, barkFrag, leafVert, leafFrag, leafShadowFrag, terrainVert, terrainFrag, skyVert,
                             skyFrag, lineVert, lineFrag})
        vkDestroyShaderModule(dev, m, nullptr);
}

void Renderer::writeDescriptors()
{
    for (size_t slot = 0; slot < sets_.size(); ++slot) {
        VkDescriptorBufferInfo frame{frameUniforms_[slot].buffer, 0, sizeof(shader::FrameUniforms)};
        VkDescriptorBufferInfo inst{instances_.buffer, 0, VK_WHOLE_SIZE};
        VkDescriptorBufferInfo leaves{leafCards_.buffer, 0, VK_WHOLE_SIZE};
        VkDescriptorImageInfo leafTex{textureSampler_, leafTexture_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkDescriptorImageInfo barkTex{textureSampler_, barkTexture_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkDescriptorImageInfo shadow{shadowSampler_, shadowMap_.view, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL};
        VkWriteDescriptorSet w[6] = {};
        for (VkWriteDescriptorSet& x : w) {
            x.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
            x.dstSet = sets_[slot];
            x.descriptorCount = 1;
        }
        w[0].dstBinding = shader::kBindingFrame;
        w[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        w[0].pBufferInfo = &frame;
        w[1].dstBinding = shader::kBindingInstances;
        w[1].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        w[1].pBufferInfo = &inst;
        w[2].dstBinding = shader::kBindingLeaves;
        w[2].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        w[2].pBufferInfo = &leaves;
        w[3].dstBinding = shader::kBindingLeafTexture;
        w[3].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w[3].pImageInfo = &leafTex;
        w[4].dstBinding = shader::kBindingBarkTexture;
        w[4].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w[4].pImageInfo = &barkTex;
        w[5].dstBinding = shader::kBindingShadowMap;
        w[5].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w[5].pImageInfo = &shadow;
        vkUpdateDescriptorSets(device_.device, 6, w, 0, nullptr);
    }
}

void Renderer::setTreeMeshes(std::span<const TreeMeshDesc> meshes)
{
    VK_CHECK(vkDeviceWaitIdle(device_.device));
    size_t vertexCount = 0, indexCount = 0, leafCount = 0;
    for (const TreeMeshDesc& m : meshes) {
        vertexCount += m.vertices.size();
        indexCount += m.indices.size();
        leafCount += m.leaves.size();
    }
    // Counts, offsets, then one upload per arena. Bytes are copied, not elements, so callers may pass
    // any layout-identical vertex type through a byte-reinterpreting span.
    std::vector<std::byte> vertices(vertexCount * sizeof(MeshVertex)), indices(indexCount * sizeof(uint32_t)),
        leaves(leafCount * sizeof(LeafCard));
    meshes_.clear();
    size_t v = 0, i = 0, l = 0;
    for (const TreeMeshDesc& m : meshes) {
        MeshRange r;
        r.firstIndex = uint32_t(i);
        r.indexCount = uint32_t(m.indices.size());
        r.vertexOffset = int32_t(v);
        r.firstLeaf = uint32_t(l);
        r.leafCount = uint32_t(m.leaves.size());
        r.boundsMin = m.boundsMin;
        r.boundsMax = m.boundsMax;
        meshes_.push_back(r);
        if (!m.vertices.empty())
            std::memcpy(vertices.data() + v * sizeof(MeshVertex), m.vertices.data(), m.vertices.size_bytes());
        if (!m.indices.empty())
            std::memcpy(indices.data() + i * sizeof(uint32_t), m.indices.data(), m.indices.size_bytes());
        if (!m.leaves.empty())
            std::memcpy(leaves.data() + l * sizeof(LeafCard), m.leaves.data(), m.leaves.size_bytes());
        v += m.vertices.size();
        i += m.indices.size();
        l += m.leaves.size();
    }
    destroyBuffer(device_, barkVertices_);
    destroyBuffer(device_, barkIndices_);
    destroyBuffer(device_, leafCards_);
    barkVertices_ = makeArena(device_, vertices.size(), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    barkIndices_ = makeArena(device_, indices.size(), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    leafCards_ = makeArena(device_, leaves.size(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    uploadBuffer(device_, barkVertices_, 0, vertices.data(), vertices.size());
    uploadBuffer(device_, barkIndices_, 0, indices.data(), indices.size());
    uploadBuffer(device_, leafCards_, 0, leaves.data(), leaves.size());
    instanceDescs_.clear();
    setInstances({});
}

void Renderer::setInstances(std::span<const TreeInstanceDesc> instances)
{
    VK_CHECK(vkDeviceWaitIdle(device_.device));
    instanceDescs_.assign(instances.begin(), instances.end());
    for (const TreeInstanceDesc& d : instanceDescs_)
        if (d.mesh >= meshes_.size())
            throw std::invalid_argument("tree instance names mesh " + std::to_string(d.mesh) + " of " +
                                        std::to_string(meshes_.size()));

    // Instances grouped by mesh (stable, so the order within a mesh is the caller's): each mesh's
    // instances are contiguous and one indirect command draws them all.
    std::vector<uint32_t> order(instanceDescs_.size());
    for (uint32_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t a, uint32_t b) { return instanceDescs_[a].mesh < instanceDescs_[b].mesh; });
    std::vector<shader::TreeInstance> gpu(order.size());
    std::vector<VkDrawIndexedIndirectCommand> bark;
    std::vector<VkDrawIndirectCommand> leaves;
    barkTrianglesPerFrame_ = leafTrianglesPerFrame_ = 0;
    for (uint32_t i = 0; i < order.size();) {
        uint32_t mesh = instanceDescs_[order[i]].mesh;
        uint32_t first = i;
        for (; i < order.size() && instanceDescs_[order[i]].mesh == mesh; ++i) {
            const TreeInstanceDesc& d = instanceDescs_[order[i]];
            gpu[i].positionScale = glm::vec4(d.position, d.scale);
            gpu[i].rotation = d.rotation;
            gpu[i].barkColor = glm::vec4(d.barkColor, d.highlighted ? 1.0f : 0.0f);
        }
        const MeshRange& r = meshes_[mesh];
        uint32_t count = i - first;
        if (r.indexCount > 0)
            bark.push_back({r.indexCount, count, r.firstIndex, r.vertexOffset, first});
        if (r.leafCount > 0)
            leaves.push_back({6 * r.leafCount, count, 6 * r.firstLeaf, first});
        barkTrianglesPerFrame_ += uint64_t(r.indexCount / 3) * count;
        leafTrianglesPerFrame_ += uint64_t(r.leafCount) * 2 * count;
    }
    destroyBuffer(device_, instances_);
    destroyBuffer(device_, barkCommands_);
    destroyBuffer(device_, leafCommands_);
    instances_ = makeArena(device_, gpu.size() * sizeof(shader::TreeInstance), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    barkCommands_ = makeArena(device_, bark.size() * sizeof(bark[0]), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    leafCommands_ = makeArena(device_, leaves.size() * sizeof(leaves[0]), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    uploadBuffer(device_, instances_, 0, gpu.data(), gpu.size() * sizeof(shader::TreeInstance));
    uploadBuffer(device_, barkCommands_, 0, bark.data(), bark.size() * sizeof(bark[0]));
    uploadBuffer(device_, leafCommands_, 0, leaves.data(), leaves.size() * sizeof(leaves[0]));
    drawCommandCount_ = uint32_t(bark.size());
    leafDrawCount_ = uint32_t(leaves.size());
    writeDescriptors();
    updateSceneBounds();
    shadowDirty_ = true;
}

void Renderer::setTerrain(const TerrainDesc& terrain)
{
    VK_CHECK(vkDeviceWaitIdle(device_.device));
    destroyBuffer(device_, terrainVertices_);
    destroyBuffer(device_, terrainIndices_);
    terrainVertices_ = makeArena(device_, terrain.vertices.size_bytes(), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    terrainIndices_ = makeArena(device_, terrain.indices.size_bytes(), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    uploadBuffer(device_, terrainVertices_, 0, terrain.vertices.data(), terrain.vertices.size_bytes());
    uploadBuffer(device_, terrainIndices_, 0, terrain.indices.data(), terrain.indices.size_bytes());
    terrainIndexCount_ = uint32_t(terrain.indices.size());
    terrainMin_ = glm::vec3(INFINITY);
    terrainMax_ = glm::vec3(-INFINITY);
    for (const MeshVertex& v : terrain.vertices) {
        terrainMin_ = glm::min(terrainMin_, v.position);
        terrainMax_ = glm::max(terrainMax_, v.position);
    }
    updateSceneBounds();
    shadowDirty_ = true;
}

void Renderer::setLighting(const Lighting& lighting)
{
    bool sunMoved = glm::normalize(lighting.sunDirection) != glm::normalize(lighting_.sunDirection) ||
                    lighting.shadows != lighting_.shadows || lighting.leafMode != lighting_.leafMode;
    lighting_ = lighting;
    lighting_.sunDirection = glm::normalize(lighting.sunDirection);
    shadowDirty_ = shadowDirty_ || sunMoved;
}

void Renderer::setLines(uint32_t slot, std::span<const LineVertex> vertices)
{
    Buffer& b = lineBuffers_[slot];
    if (b.size < vertices.size_bytes()) {
        destroyBuffer(device_, b);
        b = createBuffer(device_, std::max<VkDeviceSize>(vertices.size_bytes() * 2, 4096),
                         VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, MemoryUse::Upload);
    }
    if (!vertices.empty())
        std::memcpy(b.mapped, vertices.data(), vertices.size_bytes());
    lineCounts_[slot] = uint32_t(vertices.size());
}

void Renderer::updateSceneBounds()
{
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const TreeInstanceDesc& d : instanceDescs_) {
        const MeshRange& r = meshes_[d.mesh];
        // A conservative box around the rotated, scaled mesh bounds.
        glm::vec3 c = 0.5f * (r.boundsMin + r.boundsMax) * d.scale;
        float radius = 0.5f * glm::length(r.boundsMax - r.boundsMin) * d.scale;
        glm::quat q(d.rotation.w, d.rotation.x, d.rotation.y, d.rotation.z);
        glm::vec3 centre = d.position + q * c;
        lo = glm::min(lo, centre - glm::vec3(radius));
        hi = glm::max(hi, centre + glm::vec3(radius));
    }
    if (terrainIndexCount_ > 0) {
        lo = glm::min(lo, terrainMin_);
        hi = glm::max(hi, terrainMax_);
    }
    if (lo.x > hi.x) {
        lo = glm::vec3(-1);
        hi = glm::vec3(1);
    }
    sceneMin_ = lo;
    sceneMax_ = hi;
}

void Renderer::drawTrees(VkCommandBuffer cmd, uint32_t pass, FrameStats* stats)
{
    shader::DrawConstants constants{pass, 0, 0, 0};
    vkCmdPushConstants(cmd, pipelineLayout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(constants), &constants);
    if (drawCommandCount_ > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                          pass == shader::kPassShadow ? barkShadowPipeline_ : barkPipeline_);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &barkVertices_.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, barkIndices_.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexedIndirect(cmd, barkCommands_.buffer, 0, drawCommandCount_, sizeof(VkDrawIndexedIndirectCommand));
        if (stats)
            stats->drawCalls++;
    }
    if (leafDrawCount_ > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                          pass == shader::kPassShadow ? leafShadowPipeline_ : leafPipeline_);
        vkCmdDrawIndirect(cmd, leafCommands_.buffer, 0, leafDrawCount_, sizeof(VkDrawIndirectCommand));
        if (stats)
            stats->drawCalls++;
    }
    if (stats)
        stats->triangles += barkTrianglesPerFrame_ + leafTrianglesPerFrame_;
}

void Renderer::renderShadowMap(VkCommandBuffer cmd)
{
    // An orthographic sun camera around the scene's bounding sphere.
    glm::vec3 centre = 0.5f * (sceneMin_ + sceneMax_);
    float radius = std::max(0.5f * glm::length(sceneMax_ - sceneMin_), 1.0f);
    glm::vec3 sun = lighting_.sunDirection;
    glm::vec3 up = std::fabs(sun.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    glm::mat4 view = glm::lookAt(centre + sun * radius * 2.0f, centre, up);
    glm::mat4 proj = glm::ortho(-radius, radius, -radius, radius, radius * 0.5f, radius * 3.5f);
    lightViewProj_ = proj * view;

    VkImageMemoryBarrier2 toWrite = imageBarrier(
        shadowMap_.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
        shadowInitialized_ ? VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL : VK_IMAGE_LAYOUT_UNDEFINED, kFragmentTests,
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
        VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
    pipelineBarrier(cmd, &toWrite, 1);

    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = shadowMap_.view;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {shadowMap_.width, shadowMap_.height}};
    info.layerCount = 1;
    info.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &info);
    if (lighting_.shadows) {
        VkViewport vp{0, 0, float(shadowMap_.width), float(shadowMap_.height), 0, 1};
        VkRect2D scissor{{0, 0}, {shadowMap_.width, shadowMap_.height}};
        vkCmdSetViewport(cmd, 0, 1, &vp);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        vkCmdSetDepthBias(cmd, 1.5f, 0.0f, 2.0f);
        drawTrees(cmd, shader::kPassShadow, nullptr);
    }
    vkCmdEndRendering(cmd);

    VkImageMemoryBarrier2 toRead = imageBarrier(
        shadowMap_.image, VK_IMAGE_ASPECT_DEPTH_BIT, kFragmentTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
        VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
    pipelineBarrier(cmd, &toRead, 1);
    shadowInitialized_ = true;
    shadowDirty_ = false;
}

FrameStats Renderer::record(VkCommandBuffer cmd, const RenderTarget& target, const Camera& camera, uint32_t slot)
{
    FrameStats stats;
    // The shadow pass, when due, sets the light matrix; the uniforms written below (before submission)
    // hold it for both passes.
    bool shadowNow = shadowDirty_ || !shadowInitialized_;

    // Frame uniforms (the light matrix is the one the shadow pass below uses).
    auto writeUniforms = [&] {
        shader::FrameUniforms u{};
        float aspect = float(target.width) / float(std::max(target.height, 1u));
        u.viewProj = viewProjection(camera, aspect);
        u.inverseViewProj = glm::inverse(u.viewProj);
        u.lightViewProj = lightViewProj_;
        glm::vec3 right = glm::normalize(glm::cross(camera.forward, camera.up));
        glm::vec3 up = glm::cross(right, camera.forward);
        u.cameraPosition = glm::vec4(camera.position, 0);
        u.cameraRight = glm::vec4(right, float(uint32_t(lighting_.leafMode)));
        u.cameraUp = glm::vec4(up, 0);
        u.sunDirection = glm::vec4(lighting_.sunDirection, lighting_.shadows ? 1.0f : 0.0f);
        u.sunColor = glm::vec4(lighting_.sunColor, 0);
        u.skyHorizon = glm::vec4(lighting_.skyHorizon, lighting_.fogDensity);
        u.skyZenith = glm::vec4(lighting_.skyZenith, 0);
        u.shadowParams = glm::vec4(1.0f / float(shadowMap_.width), 0.0005f, 0, 0);
        std::memcpy(frameUniforms_[slot].mapped, &u, sizeof(u));
    };
    if (shadowNow) {
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &sets_[slot], 0, nullptr);
        renderShadowMap(cmd);
        stats.shadowRendered = true;
    }
    writeUniforms();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &sets_[slot], 0, nullptr);

    VkImageMemoryBarrier2 before[2] = {
        imageBarrier(target.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
                     target.colorLayoutBefore, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
        imageBarrier(target.depth, VK_IMAGE_ASPECT_DEPTH_BIT, kFragmentTests,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED, kFragmentTests,
                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL)};
    pipelineBarrier(cmd, before, 2);

    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = target.colorView;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {{lighting_.skyHorizon.x, lighting_.skyHorizon.y, lighting_.skyHorizon.z, 1.0f}};
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target.depthView;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {target.width, target.height}};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &color;
    info.pDepthAttachment = &depth;
    vkCmdBeginRendering(cmd, &info);

    VkViewport vp{0, 0, float(target.width), float(target.height), 0, 1};
    VkRect2D scissor{{0, 0}, {target.width, target.height}};
    vkCmdSetViewport(cmd, 0, 1, &vp);
    vkCmdSetScissor(cmd, 0, 1, &scissor);

    shader::DrawConstants constants{shader::kPassMain, 0, 0, 0};
    vkCmdPushConstants(cmd, pipelineLayout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(constants), &constants);
    if (terrainIndexCount_ > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, terrainPipeline_);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &terrainVertices_.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, terrainIndices_.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, terrainIndexCount_, 1, 0, 0, 0);
        stats.drawCalls++;
        stats.triangles += terrainIndexCount_ / 3;
    }
    drawTrees(cmd, shader::kPassMain, &stats);

    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, skyPipeline_);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    stats.drawCalls++;

    if (overlaysVisible_ && lineCounts_[slot] > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, linePipeline_);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &lineBuffers_[slot].buffer, &offset);
        vkCmdDraw(cmd, lineCounts_[slot], 1, 0, 0);
        stats.drawCalls++;
    }
    vkCmdEndRendering(cmd);

    if (target.colorLayoutAfter != VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL) {
        VkPipelineStageFlags2 dstStage = target.colorLayoutAfter == VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL
                                             ? VK_PIPELINE_STAGE_2_TRANSFER_BIT
                                             : VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT;
        VkAccessFlags2 dstAccess =
            target.colorLayoutAfter == VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL ? VK_ACCESS_2_TRANSFER_READ_BIT : 0;
        VkImageMemoryBarrier2 after = imageBarrier(
            target.color, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, dstStage, dstAccess,
            target.colorLayoutAfter);
        pipelineBarrier(cmd, &after, 1);
    }
    return stats;
}

} // namespace engine
