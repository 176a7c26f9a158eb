#include "renderer.h"
#include "renderer_internal.h"

#include "lod.h"
#include "look_at.h"
#include "textures/texture_gen.h"
#include "vk/pipeline.h"
#include "vk/vk_check.h"


#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace engine {

using namespace detail;

// The std140/std430 layouts the shaders expect (shaders/interop.h).
static_assert(sizeof(shader::FrameUniforms) == 3 * 64 + 18 * 16);
static_assert(offsetof(shader::FrameUniforms, cameraPosition) == 192);
static_assert(offsetof(shader::FrameUniforms, atlasParams) == 192 + 8 * 16);
static_assert(sizeof(shader::TreeInstance) == 64);
static_assert(sizeof(shader::MeshInfo) == 192);
static_assert(shader::kLeafBladeStations == kLeafBladeStations);
static_assert(sizeof(shader::DrawConstants) == 80 && offsetof(shader::DrawConstants, captureViewProj) == 16);
static_assert(sizeof(LeafCard) == shader::kLeafWords * 4);


glm::mat4 Renderer::viewProjection(const Camera& c, float aspect)
{
    glm::mat4 view = lookAlong(c.position, c.forward, c.up);
    glm::mat4 proj = glm::perspective(c.fovY, aspect, c.nearPlane, c.farPlane);
    proj[1][1] *= -1.0f; // Vulkan's framebuffer y points down
    return proj * view;
}

Renderer::Renderer(const Device& device, const RendererOptions& options) : device_(device), options_(options)
{
    VkDevice dev = device_.device;

    VkDescriptorSetLayoutBinding bindings[] = {
        {shader::kBindingFrame, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kAllGraphics, nullptr},
        {shader::kBindingInstances, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
        {shader::kBindingLeaves, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
        {shader::kBindingBarkTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {shader::kBindingShadowMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, kAllGraphics, nullptr},
        {shader::kBindingMeshes, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {shader::kBindingImpostors, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {shader::kBindingBackdrop, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    };
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = uint32_t(std::size(bindings));
    setInfo.pBindings = bindings;
    VK_CHECK(vkCreateDescriptorSetLayout(dev, &setInfo, nullptr, &setLayout_));

    VkPushConstantRange push{kAllGraphics, 0, sizeof(shader::DrawConstants)};
    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(dev, &layoutInfo, nullptr, &pipelineLayout_));

    // Sets: per frame slot one for the main pass and one for the shadow pass, then one for impostor
    // captures.
    const uint32_t setCount = 2 * options_.framesInFlight + 1;
    VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 4 * setCount},
                                    {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4 * setCount}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = setCount;
    poolInfo.poolSizeCount = uint32_t(std::size(sizes));
    poolInfo.pPoolSizes = sizes;
    VK_CHECK(vkCreateDescriptorPool(dev, &poolInfo, nullptr, &descriptorPool_));
    std::vector<VkDescriptorSetLayout> layouts(setCount, setLayout_);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = descriptorPool_;
    alloc.descriptorSetCount = setCount;
    alloc.pSetLayouts = layouts.data();
    sets_.resize(setCount);
    VK_CHECK(vkAllocateDescriptorSets(dev, &alloc, sets_.data()));

    // The barks, generated once (no asset files): one array layer per look, its relief height in alpha
    // (what bark.frag.glsl bumps from). Leaves need none: shaders/leaf_blade.glsl draws the blade.
    {
        constexpr int kBarkSize = 256;
        std::vector<uint8_t> layers;
        for (uint32_t look = 0; look < kBarkLookCount; ++look) {
            Image bark = makeBarkTexture(kBarkSize, TreeLook(look));
            std::vector<float> height = makeBarkHeight(kBarkSize, TreeLook(look));
            for (size_t i = 0; i < height.size(); ++i)
                bark.rgba[i * 4 + 3] = uint8_t(std::lround(std::clamp(height[i], 0.0f, 1.0f) * 255.0f));
            layers.insert(layers.end(), bark.rgba.begin(), bark.rgba.end());
        }
        uint32_t mips = uint32_t(std::floor(std::log2(double(kBarkSize)))) + 1;
        barkTexture_ = createImage(device_, {uint32_t(kBarkSize), uint32_t(kBarkSize), VK_FORMAT_R8G8B8A8_SRGB,
                                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                                 VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                             mips, kBarkLookCount});
        uploadTexture(device_, barkTexture_, layers.data());
    }
    VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler.magFilter = VK_FILTER_LINEAR;
    sampler.minFilter = VK_FILTER_LINEAR;
    sampler.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    sampler.addressModeU = sampler.addressModeV = sampler.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    sampler.maxLod = VK_LOD_CLAMP_NONE;
    VK_CHECK(vkCreateSampler(dev, &sampler, nullptr, &textureSampler_));
    VkSamplerCreateInfo clamped = sampler;
    clamped.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    clamped.addressModeU = clamped.addressModeV = clamped.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VK_CHECK(vkCreateSampler(dev, &clamped, nullptr, &atlasSampler_)); // the atlas's mips; one level for the photo
    VkSamplerCreateInfo shadow = clamped;
    shadow.maxLod = 0;
    shadow.compareEnable = VK_TRUE;
    shadow.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    VK_CHECK(vkCreateSampler(dev, &shadow, nullptr, &shadowSampler_));

    shadowMap_ = createImage(device_, {options_.shadowMapSize, options_.shadowMapSize, VK_FORMAT_D32_SFLOAT,
                                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                           VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                       1});
    // Every pipeline's descriptor set names the shadow map, so it starts cleared and readable.
    submitAndWait(device_, [&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier2 toClear = imageBarrier(shadowMap_.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_PIPELINE_STAGE_2_NONE,
                                                     0, VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                                                     VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
        pipelineBarrier(cmd, &toClear, 1);
        VkClearDepthStencilValue one{1.0f, 0};
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
        vkCmdClearDepthStencilImage(cmd, shadowMap_.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &one, 1, &range);
        VkImageMemoryBarrier2 toRead = imageBarrier(shadowMap_.image, VK_IMAGE_ASPECT_DEPTH_BIT,
                                                    VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                                    kShadowReaders,
                                                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                                    VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
        pipelineBarrier(cmd, &toRead, 1);
    });
    shadowInitialized_ = true;

    slots_.resize(options_.framesInFlight);
    for (SlotBuffers& s : slots_) {
        s.uniforms = createBuffer(device_, sizeof(shader::FrameUniforms), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                  MemoryUse::Upload);
        ensureHostBuffer(device_, s.instances, sizeof(shader::TreeInstance), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
        ensureHostBuffer(device_, s.barkCommands, sizeof(VkDrawIndexedIndirectCommand), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
        ensureHostBuffer(device_, s.leafCommands, sizeof(VkDrawIndexedIndirectCommand), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    }
    captureUniforms_ = createBuffer(device_, sizeof(shader::FrameUniforms), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                    MemoryUse::Upload);
    // Two capture instances: a tree's level 1 (a quarter of the leaves, twice as large), and ground
    // cover's every leaf at its size (a tuft has few leaves; thinning them would change its shape).
    captureInstance_ = createBuffer(device_, 2 * sizeof(shader::TreeInstance), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                    MemoryUse::Upload);
    shader::TreeInstance identity[2] = {};
    for (shader::TreeInstance& c : identity) {
        c.positionScale = glm::vec4(0, 0, 0, 1);
        c.rotation = glm::vec4(0, 0, 0, 1);
        c.barkColor = glm::vec4(0.35f, 0.28f, 0.22f, 0);
        c.params = glm::vec4(1.0f, 0, 0, 0);
    }
    identity[0].params.x = kLod1LeafScale;
    std::memcpy(captureInstance_.mapped, identity, sizeof(identity));

    createPipelines();
    const uint8_t clear[4] = {0, 0, 0, 0};
    backdrop_ = createImage(device_, {1, 1, VK_FORMAT_R8G8B8A8_SRGB,
                                      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1});
    uploadTexture(device_, backdrop_, clear);
    setTreeMeshes({});
}

void Renderer::writeAllDescriptors()
{
    for (uint32_t slot = 0; slot < slots_.size(); ++slot) {
        writeDescriptors(slot, slots_[slot].uniforms, slots_[slot].instances);
        if (slots_[slot].shadowSetWritten)
            writeDescriptors(options_.framesInFlight + slot, slots_[slot].uniforms, slots_[slot].shadowInstances);
    }
}

void Renderer::setBackdrop(const uint8_t* rgba, uint32_t width, uint32_t height)
{
    VK_CHECK(vkDeviceWaitIdle(device_.device));
    destroyImage(device_, backdrop_);
    const uint8_t clear[4] = {0, 0, 0, 0};
    if (!rgba) {
        width = height = 1;
        rgba = clear;
    }
    backdrop_ = createImage(device_, {width, height, VK_FORMAT_R8G8B8A8_SRGB,
                                      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1});
    uploadTexture(device_, backdrop_, rgba);
    backdropVisible_ = rgba != clear;
    writeAllDescriptors();
}

void Renderer::placeBackdrop(const glm::vec3 corners[4], float opacity)
{
    for (int i = 0; i < 4; ++i)
        backdropCorners_[i] = glm::vec4(corners[i], i == 0 ? opacity : 0.0f);
}

Renderer::~Renderer()
{
    VkDevice dev = device_.device;
    VK_CHECK_TEARDOWN(vkDeviceWaitIdle(dev));
    destroyPipelines();
    for (Buffer* b : {&barkVertices_, &barkIndices_, &leafCards_, &meshInfos_, &captureUniforms_, &captureInstance_,
                      &terrainVertices_, &terrainIndices_})
        destroyBuffer(device_, *b);
    for (SlotBuffers& s : slots_) {
        for (Buffer* b : {&s.uniforms, &s.instances, &s.barkCommands, &s.leafCommands, &s.lines, &s.shadowInstances,
                          &s.shadowBarkCommands, &s.shadowLeafCommands})
            destroyBuffer(device_, *b);
        for (Buffer& b : s.retired)
            destroyBuffer(device_, b);
    }
    for (PendingUpload& p : pendingUploads_)
        destroyBuffer(device_, p.staging);
    for (RetiredArena& r : retiredArenas_)
        destroyBuffer(device_, r.buffer);
    for (GpuImage* i : {&barkTexture_, &shadowMap_, &impostorAtlas_, &backdrop_})
        destroyImage(device_, *i);
    for (VkSampler s : {textureSampler_, shadowSampler_, atlasSampler_})
        vkDestroySampler(dev, s, nullptr);
    vkDestroyDescriptorPool(dev, descriptorPool_, nullptr);
    vkDestroyPipelineLayout(dev, pipelineLayout_, nullptr);
    vkDestroyDescriptorSetLayout(dev, setLayout_, nullptr);
}

void Renderer::writeDescriptors(uint32_t set, const Buffer& uniforms, const Buffer& instances)
{
    VkDescriptorBufferInfo frame{uniforms.buffer, 0, sizeof(shader::FrameUniforms)};
    VkDescriptorBufferInfo inst{instances.buffer, 0, VK_WHOLE_SIZE};
    VkDescriptorBufferInfo leaves{leafCards_.buffer, 0, VK_WHOLE_SIZE};
    VkDescriptorBufferInfo meshInfo{meshInfos_.buffer, 0, VK_WHOLE_SIZE};
    VkDescriptorImageInfo barkTex{textureSampler_, barkTexture_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorImageInfo shadow{shadowSampler_, shadowMap_.view, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL};
    VkDescriptorImageInfo atlas{atlasSampler_, impostorAtlas_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkDescriptorImageInfo backdrop{atlasSampler_, backdrop_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    struct Binding {
        uint32_t slot;
        VkDescriptorType type;
        const VkDescriptorBufferInfo* buffer;
        const VkDescriptorImageInfo* image;
    } bindings[] = {
        {shader::kBindingFrame, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &frame, nullptr},
        {shader::kBindingInstances, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &inst, nullptr},
        {shader::kBindingLeaves, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &leaves, nullptr},
        {shader::kBindingMeshes, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &meshInfo, nullptr},
        {shader::kBindingBarkTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nullptr, &barkTex},
        {shader::kBindingShadowMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nullptr, &shadow},
        {shader::kBindingImpostors, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nullptr, &atlas},
        {shader::kBindingBackdrop, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nullptr, &backdrop},
    };
    VkWriteDescriptorSet writes[std::size(bindings)] = {};
    for (size_t i = 0; i < std::size(bindings); ++i) {
        writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        writes[i].dstSet = sets_[set];
        writes[i].dstBinding = bindings[i].slot;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = bindings[i].type;
        writes[i].pBufferInfo = bindings[i].buffer;
        writes[i].pImageInfo = bindings[i].image;
    }
    vkUpdateDescriptorSets(device_.device, uint32_t(std::size(writes)), writes, 0, nullptr);
}

Renderer::MeshRange Renderer::placeMesh(const TreeMeshDesc& d, const SimplifiedBark& simplified, size_t firstVertex,
                                        size_t indexBase, size_t firstLeaf, uint32_t* indices)
{
    MeshRange r;
    r.vertexOffset = int32_t(firstVertex);
    r.vertexCount = uint32_t(d.vertices.size());
    std::span<const uint32_t> levels[3] = {d.indices, simplified.near, simplified.reduced};
    for (int level = 0; level < 3; ++level) {
        const size_t count = level == 0 ? d.indexCount() : levels[level].size();
        r.firstIndex[level] = uint32_t(indexBase);
        r.indexCount[level] = uint32_t(count);
        if (level == 0 && d.writeIndices)
            d.writeIndices(indices);
        else
            std::copy(levels[level].begin(), levels[level].end(), indices);
        indices += count;
        indexBase += count;
    }
    r.firstLeaf = uint32_t(firstLeaf);
    r.leafCount[0] = uint32_t(d.leaves.size());
    r.leafCount[1] = uint32_t((d.leaves.size() + kLod1LeafDivisor - 1) / kLod1LeafDivisor);
    r.leafSize = meanLeafSize(d.leaves);
    r.boundsMin = d.boundsMin;
    r.vertexBox = d.vertexBox;
    r.leafBox = d.leafBox;
    r.boundsMax = d.boundsMax;
    r.impostorCell = -1;
    r.hasLeafBlade = d.leafBlade.size() == kLeafBladeStations;
    r.look = d.look;
    for (size_t i = 0; i < kLeafBladeStations; ++i)
        r.leafBlade[i] = r.hasLeafBlade ? std::clamp(d.leafBlade[i], 0.0f, 0.37f) : 0.0f;
    return r;
}

shader::MeshInfo Renderer::meshInfo(const MeshRange& r)
{
    shader::MeshInfo info{};
    info.boundsMin = glm::vec4(r.boundsMin, float(r.impostorCell));
    info.boundsMax = glm::vec4(r.boundsMax, r.hasLeafBlade ? 1.0f : 0.0f);
    for (size_t i = 0; i < kLeafBladeStations; ++i)
        info.leafBlade[i / 4][int(i % 4)] = r.leafBlade[i];
    const LookTraits& traits = lookTraits(r.look);
    info.look = glm::vec4(float(uint32_t(r.look)), traits.evergreen ? 1.0f : 0.0f, 0, 0);
    info.autumn = glm::vec4(traits.autumn, 0);
    info.vertexOrigin = glm::vec4(r.vertexBox.origin, 0);
    info.vertexExtent = glm::vec4(r.vertexBox.extent, 0);
    info.leafOrigin = glm::vec4(r.leafBox.origin, 0);
    info.leafExtent = glm::vec4(r.leafBox.extent, 0);
    return info;
}

void Renderer::setGroundCover(std::span<const GroundCoverMeshDesc> meshes, std::span<const TreeInstanceDesc> instances)
{
    VK_CHECK(vkDeviceWaitIdle(device_.device));
    for (const TreeInstanceDesc& d : instances)
        if (d.mesh >= meshes.size())
            throw std::invalid_argument("ground-cover instance names mesh " + std::to_string(d.mesh) + " of " +
                                        std::to_string(meshes.size()));
    coverMeshes_.clear();
    for (const GroundCoverMeshDesc& g : meshes) {
        const TreeMeshDesc& m = g.mesh;
        coverMeshes_.push_back({{m.vertices.begin(), m.vertices.end()}, m.vertexBox, {m.indices.begin(), m.indices.end()},
                                {m.leaves.begin(), m.leaves.end()}, m.leafBox, {m.leafBlade.begin(), m.leafBlade.end()},
                                m.boundsMin, m.boundsMax, g.castsShadows});
    }
    setCoverInstances(instances);
    coverPlaced_ = false;
    std::vector<TreeInstanceDesc> trees(instanceDescs_.begin(), instanceDescs_.begin() + treeInstanceCount_);
    setInstances(trees);
}

bool Renderer::updateGroundCover(std::span<const GroundCoverMeshDesc> meshes, std::span<const TreeInstanceDesc> instances)
{
    auto same = [](const auto& a, const auto& b) {
        return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size_bytes()) == 0);
    };
    if (meshes.size() != coverMeshes_.size())
        return false;
    for (size_t m = 0; m < meshes.size(); ++m) {
        const TreeMeshDesc& d = meshes[m].mesh;
        const OwnedMesh& o = coverMeshes_[m];
        if (!same(d.vertices, std::span(o.vertices)) || !same(d.indices, std::span(o.indices)) ||
            !same(d.leaves, std::span(o.leaves)) || !same(d.leafBlade, std::span(o.leafBlade)) ||
            d.boundsMin != o.boundsMin || d.boundsMax != o.boundsMax || meshes[m].castsShadows != o.castsShadows)
            return false;
    }
    for (const TreeInstanceDesc& d : instances)
        if (d.mesh >= meshes.size())
            return false;
    // The per-slot instance buffers are written when each frame is recorded, so only the CPU lists change.
    setCoverInstances(instances);
    std::vector<TreeInstanceDesc> trees(instanceDescs_.begin(), instanceDescs_.begin() + treeInstanceCount_);
    assignInstances(trees);
    shadowsStale_ = true; // shrubs' shadows and the scene's bounds wait for edits to settle, as after updateInstances
    return true;
}

void Renderer::setCoverInstances(std::span<const TreeInstanceDesc> instances)
{
    coverInstances_.assign(instances.begin(), instances.end());
    // A fixed hashed rank per tuft, from its position, so thinning keeps the same tufts frame to frame
    // and a tuft keeps its rank when the cover is placed again after an edit elsewhere.
    coverRank_.resize(coverInstances_.size());
    for (size_t i = 0; i < coverRank_.size(); ++i) {
        uint32_t x, z;
        std::memcpy(&x, &coverInstances_[i].position.x, 4);
        std::memcpy(&z, &coverInstances_[i].position.z, 4);
        uint64_t h = ((uint64_t(x) << 32 | z) + 0x9e3779b97f4a7c15ull) * 0xbf58476d1ce4e5b9ull;
        h = (h ^ (h >> 31)) * 0x94d049bb133111ebull;
        coverRank_[i] = float(double((h ^ (h >> 29)) >> 40) / double(1ull << 24));
    }
    coverTilesStale_ = true;
}

void Renderer::buildCoverTiles()
{
    // Square tiles of kCoverTile metres over the tufts' extent; each tile's tufts in rank order.
    coverTiles_.clear();
    coverTileOrder_.clear();
    coverTilesStale_ = false;
    const uint32_t first = treeInstanceCount_, n = uint32_t(coverInstances_.size());
    if (!coverPlaced_ || n == 0)
        return;
    glm::vec2 lo(INFINITY), hi(-INFINITY);
    for (uint32_t c = 0; c < n; ++c) {
        lo = glm::min(lo, glm::vec2(instanceSpheres_[first + c].x, instanceSpheres_[first + c].z));
        hi = glm::max(hi, glm::vec2(instanceSpheres_[first + c].x, instanceSpheres_[first + c].z));
    }
    const glm::uvec2 cells = glm::uvec2(glm::min(glm::floor((hi - lo) / kCoverTile), glm::vec2(4095))) + 1u;
    std::vector<uint32_t> tileOf(n), start(size_t(cells.x) * cells.y + 1, 0);
    for (uint32_t c = 0; c < n; ++c) {
        glm::uvec2 cell = glm::min(glm::uvec2((glm::vec2(instanceSpheres_[first + c].x, instanceSpheres_[first + c].z) - lo) /
                                              kCoverTile),
                                   cells - 1u);
        tileOf[c] = cell.y * cells.x + cell.x;
        ++start[tileOf[c] + 1];
    }
    for (size_t t = 1; t < start.size(); ++t)
        start[t] += start[t - 1];
    coverTileOrder_.resize(n);
    std::vector<uint32_t> next(start.begin(), start.end() - 1);
    for (uint32_t c = 0; c < n; ++c)
        coverTileOrder_[next[tileOf[c]]++] = c;
    for (size_t t = 0; t + 1 < start.size(); ++t) {
        if (start[t] == start[t + 1])
            continue;
        auto b = coverTileOrder_.begin() + start[t], e = coverTileOrder_.begin() + start[t + 1];
        std::sort(b, e, [&](uint32_t a, uint32_t c) { return coverRank_[a] < coverRank_[c] || (coverRank_[a] == coverRank_[c] && a < c); });
        glm::vec3 bmin(INFINITY), bmax(-INFINITY);
        float height = 0;
        for (auto it = b; it != e; ++it) {
            const glm::vec4& sp = instanceSpheres_[first + *it];
            bmin = glm::min(bmin, glm::vec3(sp) - sp.w);
            bmax = glm::max(bmax, glm::vec3(sp) + sp.w);
            height = std::max(height, instanceHeights_[first + *it]);
        }
        coverTiles_.push_back({glm::vec4(0.5f * (bmin + bmax), 0.5f * glm::length(bmax - bmin)), height, start[t],
                               start[t + 1] - start[t]});
    }
}

// New, empty arenas for a whole rebuild (setTreeMeshes; the GPU is idle), with headroom for regrown
// trees: updateTreeMesh appends, and replaced ranges are reclaimed at the next rebuild.
void Renderer::replaceArenas(size_t vertexBytes, size_t indexBytes, size_t leafBytes, size_t meshCount)
{
    for (Buffer* b : {&barkVertices_, &barkIndices_, &leafCards_, &meshInfos_})
        destroyBuffer(device_, *b);
    for (PendingUpload& p : pendingUploads_)
        destroyBuffer(device_, p.staging);
    pendingUploads_.clear();
    for (RetiredArena& r : retiredArenas_)
        destroyBuffer(device_, r.buffer);
    retiredArenas_.clear();
    setsStale_.clear(); // setInstances rewrites every main set
    // Half as much again, and at least dozens of big trees' worth.
    auto headroom = [](size_t bytes) { return bytes + bytes / 2 + (32u << 20); };
    barkVertices_ = makeArena(device_, headroom(vertexBytes), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    barkIndices_ = makeArena(device_, headroom(indexBytes), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    leafCards_ = makeArena(device_, headroom(leafBytes), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    // Room for meshes added live (addTreeMesh): twice as many again, and some.
    meshInfos_ = makeArena(device_, (2 * meshCount + 256) * sizeof(shader::MeshInfo), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
}

void Renderer::setTreeMeshes(std::span<const TreeMeshDesc> treeMeshes)
{
    VK_CHECK(vkDeviceWaitIdle(device_.device));
    // The ground cover's meshes after the trees'.
    std::vector<TreeMeshDesc> meshes(treeMeshes.begin(), treeMeshes.end());
    for (const OwnedMesh& c : coverMeshes_)
        meshes.push_back({c.vertices, c.vertexBox, c.indices, c.leaves, c.leafBox, c.leafBlade, c.boundsMin, c.boundsMax});
    treeMeshCount_ = uint32_t(treeMeshes.size());

    // The simplified bark levels of every mesh, in parallel: simplification is the expensive step here.
    std::vector<SimplifiedBark> simplified(meshes.size());
    tbb::parallel_for(size_t(0), meshes.size(), [&](size_t m) {
        simplified[m] = simplifiedBark(meshes[m]);
    });

    // Counts, offsets, then one upload per arena. Bytes are copied, not elements, so callers may pass
    // any layout-identical vertex type through a byte-reinterpreting span.
    size_t vertexCount = 0, indexCount = 0, leafCount = 0, maxLeaves = 0;
    for (size_t m = 0; m < meshes.size(); ++m) {
        vertexCount += meshes[m].vertices.size();
        indexCount += barkIndexCount(meshes[m], simplified[m]);
        leafCount += meshes[m].leaves.size();
        maxLeaves = std::max(maxLeaves, meshes[m].leaves.size());
    }
    // The leaf quads' and triangles' indices, after the bark's: room for regrown trees twice the largest
    // one's leaves.
    quadFirstIndex_ = uint32_t(indexCount);
    quadCapacity_ = uint32_t(std::max<size_t>(2 * maxLeaves, 4096));
    const size_t totalIndices = indexCount + kLeafListIndices * size_t(quadCapacity_);
    std::vector<shader::MeshInfo> infos(std::max<size_t>(meshes.size(), 1));
    replaceArenas(vertexCount * sizeof(TreeVertex), totalIndices * sizeof(uint32_t), leafCount * sizeof(LeafCard),
                  infos.size());
    // Vertices, indices and leaves are written once, straight into their arenas where those are mapped
    // (lavapipe, integrated GPUs), else into arrays uploaded after.
    std::vector<std::byte> stagedVertices;
    std::vector<uint32_t> stagedIndices;
    std::vector<LeafCard> stagedLeaves;
    std::byte* vertices = barkVertices_.mapped ? static_cast<std::byte*>(barkVertices_.mapped)
                                               : (stagedVertices.resize(vertexCount * sizeof(TreeVertex)), stagedVertices.data());
    LeafCard* leaves = leafCards_.mapped ? static_cast<LeafCard*>(leafCards_.mapped)
                                         : (stagedLeaves.resize(leafCount), stagedLeaves.data());
    uint32_t* indices = barkIndices_.mapped ? static_cast<uint32_t*>(barkIndices_.mapped)
                                            : (stagedIndices.resize(totalIndices), stagedIndices.data());
    meshes_.clear();
    size_t v = 0, l = 0, i = 0;
    for (size_t m = 0; m < meshes.size(); ++m) {
        const TreeMeshDesc& d = meshes[m];
        meshes_.push_back(placeMesh(d, simplified[m], v, i, l, indices + i));
        i += barkIndexCount(d, simplified[m]);
        if (m >= treeMeshCount_) {
            meshes_.back().groundCover = true;
            meshes_.back().look = TreeLook::GroundCover;
            meshes_.back().castsShadows = coverMeshes_[m - treeMeshCount_].castsShadows;
        }
        if (!d.vertices.empty())
            std::memcpy(vertices + v * sizeof(TreeVertex), d.vertices.data(), d.vertices.size_bytes());
        spreadLeaves(d.leaves, leaves + l);
        v += d.vertices.size();
        l += d.leaves.size();
    }

    assert(i == quadFirstIndex_);
    uint32_t* quads = indices + quadFirstIndex_;
    uint32_t* triangles = quads + 6 * size_t(quadCapacity_);
    for (uint32_t k = 0; k < quadCapacity_; ++k) {
        const uint32_t corner[6] = {0, 1, 2, 0, 2, 3};
        for (uint32_t c = 0; c < 6; ++c)
            quads[6 * k + c] = 4 * k + corner[c];
        for (uint32_t c = 0; c < 3; ++c)
            triangles[3 * k + c] = 4 * k + c;
    }

    // Impostor atlas: one cell per mesh, as many as fit in an 8192-pixel square.
    destroyImage(device_, impostorAtlas_);
    cellWidth_ = options_.impostorWidth;
    cellHeight_ = options_.impostorHeight;
    for (int halvings = 0; halvings < 2 && (kMaxAtlasSide / cellWidth_) * (kMaxAtlasSide / cellHeight_) < meshes.size();
         ++halvings) {
        cellWidth_ /= 2;
        cellHeight_ /= 2;
    }
    uint32_t perRow = std::max(1u, kMaxAtlasSide / cellWidth_);
    uint32_t maxRows = kMaxAtlasSide / cellHeight_;
    uint32_t cells = std::min<uint32_t>(uint32_t(meshes.size()), perRow * maxRows);
    atlasPerRow_ = std::max(1u, std::min(perRow, cells));
    atlasRows_ = std::max(1u, (cells + atlasPerRow_ - 1) / atlasPerRow_);
    // Mips down to cells 8 pixels wide, for far trees (without them the minified atlas aliases and
    // its scattered fetches miss the caches).
    uint32_t atlasMips = 1;
    while ((cellWidth_ >> atlasMips) >= 8)
        ++atlasMips;
    impostorAtlas_ = createImage(device_, {atlasPerRow_ * cellWidth_, atlasRows_ * cellHeight_, options_.colorFormat,
                                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                               VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                           atlasMips});
    for (uint32_t m = 0; m < meshes_.size(); ++m) {
        if (options_.lod1Pixels > 0 && m < cells)
            meshes_[m].impostorCell = int32_t(m);
        infos[m] = meshInfo(meshes_[m]);
    }

    vertexUsed_ = vertexCount;
    indexUsed_ = totalIndices; // the quads included
    leafUsed_ = leafCount;
    shadowsStale_ = false;
    uploadBuffer(device_, barkVertices_, 0, stagedVertices.data(), stagedVertices.size()); // empty when written in place
    uploadBuffer(device_, barkIndices_, 0, stagedIndices.data(), stagedIndices.size() * sizeof(uint32_t));
    uploadBuffer(device_, leafCards_, 0, stagedLeaves.data(), stagedLeaves.size() * sizeof(LeafCard));
    uploadBuffer(device_, meshInfos_, 0, infos.data(), infos.size() * sizeof(shader::MeshInfo));

    // Every set naming the old arenas is rewritten: the main sets by setInstances, the capture set by
    // captureImpostors, the shadow sets when the shadow pass next builds its draws.
    for (SlotBuffers& sb : slots_)
        sb.shadowSetWritten = false;
    shadowDirty_ = true;
    instanceDescs_.clear();
    treeInstanceCount_ = 0;
    coverPlaced_ = true;
    coverTilesStale_ = true;
    setInstances({});
    captureImpostors();
}

void Renderer::setInstances(std::span<const TreeInstanceDesc> instances)
{
    VK_CHECK(vkDeviceWaitIdle(device_.device));
    assignInstances(instances);
    for (uint32_t slot = 0; slot < slots_.size(); ++slot)
        writeDescriptors(slot, slots_[slot].uniforms, slots_[slot].instances);
    updateSceneBounds();
    shadowDirty_ = true;
}

void Renderer::assignInstances(std::span<const TreeInstanceDesc> instances)
{
    std::vector<TreeInstanceDesc> trees(instances.begin(), instances.end()); // may alias instanceDescs_
    for (const TreeInstanceDesc& d : trees)
        if (d.mesh >= treeMeshCount_)
            throw std::invalid_argument("tree instance names mesh " + std::to_string(d.mesh) + " of " +
                                        std::to_string(treeMeshCount_));
    instanceDescs_ = std::move(trees);
    treeInstanceCount_ = uint32_t(instanceDescs_.size());
    if (coverPlaced_)
        for (TreeInstanceDesc d : coverInstances_) {
            d.mesh += treeMeshCount_;
            d.highlighted = false;
            instanceDescs_.push_back(d);
        }
    // Instances grouped by mesh (stable, so the order within a mesh is the caller's).
    instanceOrder_.resize(instanceDescs_.size());
    for (uint32_t i = 0; i < instanceOrder_.size(); ++i)
        instanceOrder_[i] = i;
    std::stable_sort(instanceOrder_.begin(), instanceOrder_.end(),
                     [&](uint32_t a, uint32_t b) { return instanceDescs_[a].mesh < instanceDescs_[b].mesh; });
    updateInstanceBounds();
    if (coverTilesStale_)
        buildCoverTiles(); // tiles name ground-cover instances, so only a new cover moves them
}

void Renderer::updateInstanceBounds()
{
    instanceSpheres_.resize(instanceDescs_.size());
    instanceHeights_.resize(instanceDescs_.size());
    for (size_t i = 0; i < instanceDescs_.size(); ++i) {
        const TreeInstanceDesc& d = instanceDescs_[i];
        const MeshRange& r = meshes_[d.mesh];
        glm::quat q(d.rotation.w, d.rotation.x, d.rotation.y, d.rotation.z);
        glm::vec3 centre = d.position + q * (0.5f * (r.boundsMin + r.boundsMax) * d.scale);
        instanceSpheres_[i] = glm::vec4(centre, 0.5f * glm::length(r.boundsMax - r.boundsMin) * d.scale);
        instanceHeights_[i] = (r.boundsMax.y - r.boundsMin.y) * d.scale;
    }
}

bool Renderer::updateTreeMesh(uint32_t mesh, const TreeMeshDesc& d, const SimplifiedBark& simplified)
{
    if (mesh >= treeMeshCount_)
        throw std::invalid_argument("updateTreeMesh: no tree mesh " + std::to_string(mesh));
    return stageMesh(mesh, d, simplified);
}

std::optional<uint32_t> Renderer::addTreeMesh(const TreeMeshDesc& d, const SimplifiedBark& simplified)
{
    if (meshes_.size() >= meshInfos_.size / sizeof(shader::MeshInfo))
        return std::nullopt;
    // Tree meshes come before the ground cover's: the new one goes at treeMeshCount_ and the ground
    // cover's meshes (their infos, their instances' indices) move up by one.
    const uint32_t mesh = treeMeshCount_;
    meshes_.insert(meshes_.begin() + mesh, MeshRange{});
    meshes_[mesh].impostorCell = -1; // level 1 when far, until the next setTreeMeshes captures it
    ++treeMeshCount_;
    if (!stageMesh(mesh, d, simplified)) {
        meshes_.erase(meshes_.begin() + mesh);
        --treeMeshCount_;
        return std::nullopt;
    }
    for (uint32_t m = mesh + 1; m < meshes_.size(); ++m)
        stageMeshInfo(m);
    std::vector<TreeInstanceDesc> trees(instanceDescs_.begin(), instanceDescs_.begin() + treeInstanceCount_);
    assignInstances(trees);
    return mesh;
}

bool Renderer::setTreeMeshLook(uint32_t mesh, TreeLook look)
{
    if (mesh >= treeMeshCount_)
        throw std::invalid_argument("setTreeMeshLook: no tree mesh " + std::to_string(mesh));
    if (meshes_[mesh].look == look)
        return false;
    meshes_[mesh].look = look;
    stageMeshInfo(mesh);
    shadowsStale_ = true; // the impostor is captured again (and a bare winter look casts less shadow)
    return true;
}

void Renderer::updateInstances(std::span<const TreeInstanceDesc> instances)
{
    // The per-slot instance buffers are written when each frame is recorded, so only the CPU lists change.
    assignInstances(instances);
    shadowsStale_ = true; // the shadow map waits for edits to settle, as after updateTreeMesh
}

void Renderer::stageMeshInfo(uint32_t mesh)
{
    // A mesh updated twice before a frame records: only the newest info is copied (two copies into one
    // range would race). The other ranges are fresh arena space, never written twice.
    std::erase_if(pendingUploads_, [&](PendingUpload& p) {
        const bool old = p.destination == meshInfos_.buffer && p.offset == mesh * sizeof(shader::MeshInfo);
        if (old)
            destroyBuffer(device_, p.staging);
        return old;
    });
    const shader::MeshInfo info = meshInfo(meshes_[mesh]);
    PendingUpload p{createBuffer(device_, sizeof(info), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload),
                    meshInfos_.buffer, mesh * sizeof(shader::MeshInfo)};
    std::memcpy(p.staging.mapped, &info, sizeof(info));
    pendingUploads_.push_back(std::move(p));
}

bool Renderer::stageMesh(uint32_t mesh, const TreeMeshDesc& d, const SimplifiedBark& simplified)
{
    const size_t indexCount = barkIndexCount(d, simplified);
    if (d.leaves.size() > quadCapacity_)
        return false; // the shared quad indices are too few: a rebuild sizes them
    auto fits = [&] {
        return (vertexUsed_ + d.vertices.size()) * sizeof(TreeVertex) <= barkVertices_.size &&
               (indexUsed_ + indexCount) * sizeof(uint32_t) <= barkIndices_.size &&
               (leafUsed_ + d.leaves.size()) * sizeof(LeafCard) <= leafCards_.size;
    };
    if (!fits())
        growArenas(d.vertices.size(), indexCount, d.leaves.size());

    auto stage = [&](VkBuffer destination, VkDeviceSize offset, const void* data, size_t bytes) {
        if (bytes == 0)
            return;
        PendingUpload p{createBuffer(device_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload), destination,
                        offset};
        std::memcpy(p.staging.mapped, data, bytes);
        pendingUploads_.push_back(p);
    };
    MeshRange& r = meshes_[mesh];
    std::vector<uint32_t> indices(indexCount);
    const int32_t cell = r.impostorCell;
    r = placeMesh(d, simplified, vertexUsed_, indexUsed_, leafUsed_, indices.data());
    r.impostorCell = cell;

    stage(barkVertices_.buffer, vertexUsed_ * sizeof(TreeVertex), d.vertices.data(), d.vertices.size_bytes());
    stage(barkIndices_.buffer, indexUsed_ * sizeof(uint32_t), indices.data(), indices.size() * sizeof(uint32_t));
    std::vector<LeafCard> leaves(d.leaves.size());
    spreadLeaves(d.leaves, leaves.data());
    stage(leafCards_.buffer, leafUsed_ * sizeof(LeafCard), leaves.data(), leaves.size() * sizeof(LeafCard));
    stageMeshInfo(mesh);
    vertexUsed_ += d.vertices.size();
    indexUsed_ += indexCount;
    leafUsed_ += d.leaves.size();
    updateInstanceBounds();
    shadowsStale_ = true;
    return true;
}

bool Renderer::refreshShadowsAndImpostors()
{
    if (!shadowsStale_)
        return false;
    VK_CHECK(vkDeviceWaitIdle(device_.device));
    // The regrown meshes' uploads first, in case no frame has recorded them yet (the capture reads them).
    std::vector<Buffer> staging;
    submitAndWait(device_, [&](VkCommandBuffer cmd) { staging = recordPendingUploads(cmd); });
    for (Buffer& b : staging)
        destroyBuffer(device_, b);
    updateSceneBounds();
    captureImpostors();
    shadowDirty_ = true;
    shadowsStale_ = false;
    return true;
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
    glm::vec3 sun = glm::normalize(lighting.sunDirection);
    bool changed = sun != lighting_.sunDirection || lighting.shadows != lighting_.shadows ||
                   lighting.leafMode != lighting_.leafMode || lighting.sunColor != lighting_.sunColor;
    if (lighting.wind != lighting_.wind && options_.windShadowHz > 0)
        shadowDirty_ = true; // the map may hold a swayed pose
    lighting_ = lighting;
    lighting_.sunDirection = sun;
    if (changed) {
        shadowDirty_ = true;
        if (!meshes_.empty())
            captureImpostors(); // impostors carry the sun's lighting
    }
}

void Renderer::setSeason(float season)
{
    const SeasonState next = seasonState(season);
    if (next.value == season_.value)
        return;
    season_ = next;
    shadowDirty_ = true;
    if (!meshes_.empty())
        captureImpostors(); // impostors carry the leaves' colours and shedding
}

void Renderer::setLines(uint32_t slot, std::span<const LineVertex> vertices)
{
    SlotBuffers& s = slots_[slot];
    ensureHostBuffer(device_, s.lines, std::max<VkDeviceSize>(vertices.size_bytes(), 16), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    if (!vertices.empty())
        std::memcpy(s.lines.mapped, vertices.data(), vertices.size_bytes());
    s.lineCount = uint32_t(vertices.size());
}

void Renderer::updateSceneBounds()
{
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec4& s : instanceSpheres_) {
        lo = glm::min(lo, glm::vec3(s) - glm::vec3(s.w));
        hi = glm::max(hi, glm::vec3(s) + glm::vec3(s.w));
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

} // namespace engine
