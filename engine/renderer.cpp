#include "renderer.h"

#include "lod.h"
#include "textures/texture_gen.h"
#include "vk/pipeline.h"
#include "vk/vk_check.h"

#include "bark_frag.spv.h"
#include "bark_vert.spv.h"
#include "backdrop_frag.spv.h"
#include "backdrop_vert.spv.h"
#include "impostor_frag.spv.h"
#include "impostor_vert.spv.h"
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
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

namespace engine {

// The std140/std430 layouts the shaders expect (shaders/interop.h).
static_assert(sizeof(shader::FrameUniforms) == 3 * 64 + 9 * 16);
static_assert(offsetof(shader::FrameUniforms, cameraPosition) == 192);
static_assert(offsetof(shader::FrameUniforms, atlasParams) == 192 + 8 * 16);
static_assert(sizeof(shader::TreeInstance) == 64);
static_assert(sizeof(shader::MeshInfo) == 32);
static_assert(sizeof(shader::DrawConstants) == 80 && offsetof(shader::DrawConstants, captureViewProj) == 16);
static_assert(sizeof(LeafCard) == shader::kLeafWords * 4);

namespace {

// Level 1: bark simplified to a tenth within 2% of the tree's size; a quarter of the leaves, each
// twice as large (four times the area) so the crown keeps its cover.
constexpr float kLod1BarkFraction = 0.1f;
constexpr float kLod1BarkError = 0.02f;
constexpr uint32_t kLod1LeafDivisor = 4;
constexpr float kLod1LeafScale = 2.0f;
constexpr uint32_t kMaxAtlasSide = 8192;
// Radius of the shadow map's region in a scene larger than it (metres): 2048 texels over 300 m.
constexpr float kShadowRadius = 150.0f;

template <size_t N>
std::span<const uint32_t> spirv(const uint32_t (&code)[N])
{
    return {code, N};
}

const VkPipelineStageFlags2 kFragmentTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
const VkShaderStageFlags kAllGraphics = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

// A device-local arena of at least 16 bytes (Vulkan has no empty buffers), filled by uploads.
Buffer makeArena(const Device& device, VkDeviceSize bytes, VkBufferUsageFlags usage)
{
    return createBuffer(device, std::max<VkDeviceSize>(bytes, 16), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                        MemoryUse::Device);
}

// Grows a host-visible buffer to hold `bytes`; returns true when it was replaced.
bool ensureHostBuffer(const Device& device, Buffer& b, VkDeviceSize bytes, VkBufferUsageFlags usage)
{
    if (b.buffer && b.size >= bytes)
        return false;
    destroyBuffer(device, b);
    b = createBuffer(device, std::max<VkDeviceSize>(bytes + bytes / 2, 256), usage, MemoryUse::Upload);
    return true;
}

// The six planes of a view-projection's frustum (Gribb and Hartmann), normals pointing inward.
void frustumPlanes(const glm::mat4& m, glm::vec4 planes[6])
{
    glm::vec4 r0(m[0][0], m[1][0], m[2][0], m[3][0]), r1(m[0][1], m[1][1], m[2][1], m[3][1]),
        r2(m[0][2], m[1][2], m[2][2], m[3][2]), r3(m[0][3], m[1][3], m[2][3], m[3][3]);
    planes[0] = r3 + r0;
    planes[1] = r3 - r0;
    planes[2] = r3 + r1;
    planes[3] = r3 - r1;
    planes[4] = r2; // depth 0..1
    planes[5] = r3 - r2;
    for (int i = 0; i < 6; ++i)
        planes[i] /= glm::length(glm::vec3(planes[i]));
}

// Sorts commands[start..] by key[start..] (ascending, stable: ties keep mesh order, so frames are
// deterministic).
template <typename Command>
void sortByKey(std::vector<Command>& commands, const std::vector<float>& key, size_t start)
{
    std::vector<size_t> order(commands.size() - start);
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = start + i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key[a] < key[b]; });
    std::vector<Command> sorted(order.size());
    for (size_t i = 0; i < order.size(); ++i)
        sorted[i] = commands[order[i]];
    std::copy(sorted.begin(), sorted.end(), commands.begin() + std::ptrdiff_t(start));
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
        {shader::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kAllGraphics, nullptr},
        {shader::kBindingInstances, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
        {shader::kBindingLeaves, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
        {shader::kBindingLeafTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {shader::kBindingBarkTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {shader::kBindingShadowMap, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {shader::kBindingMeshes, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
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
    VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, setCount},
                                    {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 3 * setCount},
                                    {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 5 * setCount}};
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
    VkSamplerCreateInfo clamped = sampler;
    clamped.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    clamped.addressModeU = clamped.addressModeV = clamped.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    clamped.maxLod = 0;
    VK_CHECK(vkCreateSampler(dev, &clamped, nullptr, &atlasSampler_));
    VkSamplerCreateInfo shadow = clamped;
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
                                                    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                                    VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
        pipelineBarrier(cmd, &toRead, 1);
    });
    shadowInitialized_ = true;

    slots_.resize(options_.framesInFlight);
    for (SlotBuffers& s : slots_) {
        s.uniforms = createBuffer(device_, sizeof(shader::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                  MemoryUse::Upload);
        ensureHostBuffer(device_, s.instances, sizeof(shader::TreeInstance), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
        ensureHostBuffer(device_, s.barkCommands, sizeof(VkDrawIndexedIndirectCommand), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
        ensureHostBuffer(device_, s.leafCommands, sizeof(VkDrawIndirectCommand), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    }
    captureUniforms_ = createBuffer(device_, sizeof(shader::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                    MemoryUse::Upload);
    captureInstance_ = createBuffer(device_, sizeof(shader::TreeInstance), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                    MemoryUse::Upload);
    shader::TreeInstance identity{};
    identity.positionScale = glm::vec4(0, 0, 0, 1);
    identity.rotation = glm::vec4(0, 0, 0, 1);
    identity.barkColor = glm::vec4(0.35f, 0.28f, 0.22f, 0);
    identity.params = glm::vec4(kLod1LeafScale, 0, 0, 0);
    std::memcpy(captureInstance_.mapped, &identity, sizeof(identity));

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
    vkDeviceWaitIdle(dev);
    for (VkPipeline p : {barkPipeline_, barkShadowPipeline_, leafPipeline_, leafShadowPipeline_, barkCapturePipeline_,
                         leafCapturePipeline_, terrainPipeline_, skyPipeline_, linePipeline_, impostorPipeline_,
                         backdropPipeline_})
        vkDestroyPipeline(dev, p, nullptr);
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
    for (GpuImage* i : {&leafTexture_, &barkTexture_, &shadowMap_, &impostorAtlas_, &backdrop_})
        destroyImage(device_, *i);
    for (VkSampler s : {textureSampler_, shadowSampler_, atlasSampler_})
        vkDestroySampler(dev, s, nullptr);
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

    for (VkShaderModule m : {barkVert, barkFrag, leafVert, leafFrag, leafShadowFrag, terrainVert, terrainFrag, skyVert,
                             skyFrag, lineVert, lineFrag, impostorVert, impostorFrag, backdropVert, backdropFrag})
        vkDestroyShaderModule(dev, m, nullptr);
}

void Renderer::writeDescriptors(uint32_t set, const Buffer& uniforms, const Buffer& instances)
{
    VkDescriptorBufferInfo frame{uniforms.buffer, 0, sizeof(shader::FrameUniforms)};
    VkDescriptorBufferInfo inst{instances.buffer, 0, VK_WHOLE_SIZE};
    VkDescriptorBufferInfo leaves{leafCards_.buffer, 0, VK_WHOLE_SIZE};
    VkDescriptorBufferInfo meshInfo{meshInfos_.buffer, 0, VK_WHOLE_SIZE};
    VkDescriptorImageInfo leafTex{textureSampler_, leafTexture_.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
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
        {shader::kBindingFrame, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, &frame, nullptr},
        {shader::kBindingInstances, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &inst, nullptr},
        {shader::kBindingLeaves, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &leaves, nullptr},
        {shader::kBindingMeshes, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, &meshInfo, nullptr},
        {shader::kBindingLeafTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nullptr, &leafTex},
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

void Renderer::setTreeMeshes(std::span<const TreeMeshDesc> meshes)
{
    VK_CHECK(vkDeviceWaitIdle(device_.device));

    // Level 1 bark for every mesh, in parallel: simplification is the expensive step here.
    std::vector<std::vector<uint32_t>> lod1(meshes.size());
    tbb::parallel_for(size_t(0), meshes.size(), [&](size_t m) {
        lod1[m] = simplifyBark(meshes[m].vertices, meshes[m].indices, kLod1BarkFraction, kLod1BarkError);
    });

    // Counts, offsets, then one upload per arena. Bytes are copied, not elements, so callers may pass
    // any layout-identical vertex type through a byte-reinterpreting span.
    size_t vertexCount = 0, indexCount = 0, leafCount = 0;
    for (size_t m = 0; m < meshes.size(); ++m) {
        vertexCount += meshes[m].vertices.size();
        indexCount += meshes[m].indices.size() + lod1[m].size();
        leafCount += meshes[m].leaves.size();
    }
    std::vector<std::byte> vertices(vertexCount * sizeof(MeshVertex));
    std::vector<uint32_t> indices(indexCount);
    std::vector<LeafCard> leaves(leafCount);
    std::vector<shader::MeshInfo> infos(std::max<size_t>(meshes.size(), 1));
    meshes_.clear();
    size_t v = 0, i = 0, l = 0;
    for (size_t m = 0; m < meshes.size(); ++m) {
        const TreeMeshDesc& d = meshes[m];
        MeshRange r;
        r.vertexOffset = int32_t(v);
        r.firstIndex[0] = uint32_t(i);
        r.indexCount[0] = uint32_t(d.indices.size());
        r.firstIndex[1] = uint32_t(i + d.indices.size());
        r.indexCount[1] = uint32_t(lod1[m].size());
        r.firstLeaf = uint32_t(l);
        r.leafCount[0] = uint32_t(d.leaves.size());
        r.leafCount[1] = uint32_t((d.leaves.size() + kLod1LeafDivisor - 1) / kLod1LeafDivisor);
        r.boundsMin = d.boundsMin;
        r.boundsMax = d.boundsMax;
        r.impostorCell = -1;
        meshes_.push_back(r);
        if (!d.vertices.empty())
            std::memcpy(vertices.data() + v * sizeof(MeshVertex), d.vertices.data(), d.vertices.size_bytes());
        if (!d.indices.empty())
            std::memcpy(indices.data() + i, d.indices.data(), d.indices.size_bytes());
        if (!lod1[m].empty())
            std::memcpy(indices.data() + i + d.indices.size(), lod1[m].data(), lod1[m].size() * sizeof(uint32_t));
        spreadLeaves(d.leaves, leaves.data() + l);
        v += d.vertices.size();
        i += d.indices.size() + lod1[m].size();
        l += d.leaves.size();
    }

    // Impostor atlas: one cell per mesh, as many as fit in an 8192-pixel square.
    destroyImage(device_, impostorAtlas_);
    uint32_t perRow = std::max(1u, kMaxAtlasSide / options_.impostorWidth);
    uint32_t maxRows = kMaxAtlasSide / options_.impostorHeight;
    uint32_t cells = std::min<uint32_t>(uint32_t(meshes.size()), perRow * maxRows);
    atlasPerRow_ = std::max(1u, std::min(perRow, cells));
    atlasRows_ = std::max(1u, (cells + atlasPerRow_ - 1) / atlasPerRow_);
    impostorAtlas_ = createImage(device_, {atlasPerRow_ * options_.impostorWidth, atlasRows_ * options_.impostorHeight,
                                           options_.colorFormat,
                                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT, 1});
    for (uint32_t m = 0; m < meshes_.size(); ++m) {
        if (options_.lod1Pixels > 0 && m < cells)
            meshes_[m].impostorCell = int32_t(m);
        infos[m].boundsMin = glm::vec4(meshes_[m].boundsMin, float(meshes_[m].impostorCell));
        infos[m].boundsMax = glm::vec4(meshes_[m].boundsMax, 0);
    }

    for (Buffer* b : {&barkVertices_, &barkIndices_, &leafCards_, &meshInfos_})
        destroyBuffer(device_, *b);
    for (PendingUpload& p : pendingUploads_)
        destroyBuffer(device_, p.staging);
    pendingUploads_.clear();
    // Headroom for regrown trees (updateTreeMesh appends; replaced ranges are reclaimed at the next
    // rebuild): half as much again, and at least dozens of big trees' worth.
    auto headroom = [](size_t bytes) { return bytes + bytes / 2 + (32u << 20); };
    barkVertices_ = makeArena(device_, headroom(vertices.size()), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    barkIndices_ = makeArena(device_, headroom(indices.size() * sizeof(uint32_t)), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    leafCards_ = makeArena(device_, headroom(leaves.size() * sizeof(LeafCard)), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    vertexUsed_ = vertexCount;
    indexUsed_ = indexCount;
    leafUsed_ = leafCount;
    shadowsStale_ = false;
    meshInfos_ = makeArena(device_, infos.size() * sizeof(shader::MeshInfo), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    uploadBuffer(device_, barkVertices_, 0, vertices.data(), vertices.size());
    uploadBuffer(device_, barkIndices_, 0, indices.data(), indices.size() * sizeof(uint32_t));
    uploadBuffer(device_, leafCards_, 0, leaves.data(), leaves.size() * sizeof(LeafCard));
    uploadBuffer(device_, meshInfos_, 0, infos.data(), infos.size() * sizeof(shader::MeshInfo));

    // Every set naming the old arenas is rewritten: the main sets by setInstances, the capture set by
    // captureImpostors, the shadow sets when the shadow pass next builds its draws.
    for (SlotBuffers& sb : slots_)
        sb.shadowSetWritten = false;
    shadowDirty_ = true;
    instanceDescs_.clear();
    setInstances({});
    captureImpostors();
}

void Renderer::captureImpostors()
{
    VK_CHECK(vkDeviceWaitIdle(device_.device)); // frames in flight may sample the atlas
    // Each mesh drawn once, at level 1, with an orthographic side view fitted to its bounds, lit by the
    // sun and without fog or shadows; the background stays transparent.
    shader::FrameUniforms u{};
    u.viewProj = glm::mat4(1);
    u.cameraPosition = glm::vec4(0, 0, -10000, 0);
    u.cameraRight = glm::vec4(-1, 0, 0, float(uint32_t(lighting_.leafMode)));
    u.cameraUp = glm::vec4(0, 1, 0, 0);
    u.sunDirection = glm::vec4(lighting_.sunDirection, 0);
    u.sunColor = glm::vec4(lighting_.sunColor, 0);
    u.skyHorizon = glm::vec4(lighting_.skyHorizon, 0);
    u.skyZenith = glm::vec4(lighting_.skyZenith, 0);
    std::memcpy(captureUniforms_.mapped, &u, sizeof(u));
    const uint32_t captureSet = 2 * options_.framesInFlight;
    writeDescriptors(captureSet, captureUniforms_, captureInstance_);

    GpuImage depth = createImage(device_, {impostorAtlas_.width, impostorAtlas_.height, VK_FORMAT_D32_SFLOAT,
                                           VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 1});
    submitAndWait(device_, [&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier2 before[2] = {
            imageBarrier(impostorAtlas_.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_NONE, 0,
                         VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
            imageBarrier(depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_PIPELINE_STAGE_2_NONE, 0, VK_IMAGE_LAYOUT_UNDEFINED,
                         kFragmentTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                         VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL)};
        pipelineBarrier(cmd, before, 2);
        VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        color.imageView = impostorAtlas_.view;
        color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        color.clearValue.color = {{0, 0, 0, 0}};
        VkRenderingAttachmentInfo depthInfo{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depthInfo.imageView = depth.view;
        depthInfo.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depthInfo.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depthInfo.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        depthInfo.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
        info.renderArea = {{0, 0}, {impostorAtlas_.width, impostorAtlas_.height}};
        info.layerCount = 1;
        info.colorAttachmentCount = 1;
        info.pColorAttachments = &color;
        info.pDepthAttachment = &depthInfo;
        vkCmdBeginRendering(cmd, &info);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &sets_[captureSet], 0,
                                nullptr);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &barkVertices_.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, barkIndices_.buffer, 0, VK_INDEX_TYPE_UINT32);
        for (const MeshRange& r : meshes_) {
            if (r.impostorCell < 0)
                continue;
            uint32_t col = uint32_t(r.impostorCell) % atlasPerRow_, row = uint32_t(r.impostorCell) / atlasPerRow_;
            VkViewport vp{float(col * options_.impostorWidth), float(row * options_.impostorHeight),
                          float(options_.impostorWidth), float(options_.impostorHeight), 0, 1};
            VkRect2D scissor{{int32_t(col * options_.impostorWidth), int32_t(row * options_.impostorHeight)},
                             {options_.impostorWidth, options_.impostorHeight}};
            vkCmdSetViewport(cmd, 0, 1, &vp);
            vkCmdSetScissor(cmd, 0, 1, &scissor);
            // The same framing the impostor card uses: centred on the bounds, as wide as the wider
            // horizontal extent, from the base to the top; seen from -z.
            float halfWidth = 0.5f * std::max(r.boundsMax.x - r.boundsMin.x, r.boundsMax.z - r.boundsMin.z);
            glm::vec3 centre(0.5f * (r.boundsMin.x + r.boundsMax.x), 0, 0.5f * (r.boundsMin.z + r.boundsMax.z));
            float depthRange = 2.0f * halfWidth + 1.0f;
            glm::mat4 view = glm::lookAt(centre - glm::vec3(0, 0, depthRange), centre, glm::vec3(0, 1, 0));
            // Bottom and top swapped: Vulkan's framebuffer y points down (off-centre, so flipping
            // proj[1][1] alone would also need the translation flipped).
            glm::mat4 proj = glm::ortho(-halfWidth, halfWidth, r.boundsMax.y, r.boundsMin.y, 0.0f, 2.0f * depthRange);
            shader::DrawConstants c{shader::kPassCapture, 0, 0, 0, proj * view};
            vkCmdPushConstants(cmd, pipelineLayout_, kAllGraphics, 0, sizeof(c), &c);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, barkCapturePipeline_);
            if (r.indexCount[1] > 0)
                vkCmdDrawIndexed(cmd, r.indexCount[1], 1, r.firstIndex[1], r.vertexOffset, 0);
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, leafCapturePipeline_);
            if (r.leafCount[1] > 0)
                vkCmdDraw(cmd, 6 * r.leafCount[1], 1, 6 * r.firstLeaf, 0);
        }
        vkCmdEndRendering(cmd);
        VkImageMemoryBarrier2 after = imageBarrier(
            impostorAtlas_.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
            VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        pipelineBarrier(cmd, &after, 1);
    });
    destroyImage(device_, depth);
}

void Renderer::setInstances(std::span<const TreeInstanceDesc> instances)
{
    VK_CHECK(vkDeviceWaitIdle(device_.device));
    instanceDescs_.assign(instances.begin(), instances.end());
    for (const TreeInstanceDesc& d : instanceDescs_)
        if (d.mesh >= meshes_.size())
            throw std::invalid_argument("tree instance names mesh " + std::to_string(d.mesh) + " of " +
                                        std::to_string(meshes_.size()));

    // Instances grouped by mesh (stable, so the order within a mesh is the caller's).
    instanceOrder_.resize(instanceDescs_.size());
    for (uint32_t i = 0; i < instanceOrder_.size(); ++i)
        instanceOrder_[i] = i;
    std::stable_sort(instanceOrder_.begin(), instanceOrder_.end(),
                     [&](uint32_t a, uint32_t b) { return instanceDescs_[a].mesh < instanceDescs_[b].mesh; });
    updateInstanceBounds();
    for (uint32_t slot = 0; slot < slots_.size(); ++slot)
        writeDescriptors(slot, slots_[slot].uniforms, slots_[slot].instances);
    updateSceneBounds();
    shadowDirty_ = true;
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

bool Renderer::updateTreeMesh(uint32_t mesh, const TreeMeshDesc& d, std::span<const uint32_t> lod1Indices)
{
    if (mesh >= meshes_.size())
        throw std::invalid_argument("updateTreeMesh: no mesh " + std::to_string(mesh));
    const size_t indexCount = d.indices.size() + lod1Indices.size();
    if ((vertexUsed_ + d.vertices.size()) * sizeof(MeshVertex) > barkVertices_.size ||
        (indexUsed_ + indexCount) * sizeof(uint32_t) > barkIndices_.size ||
        (leafUsed_ + d.leaves.size()) * sizeof(LeafCard) > leafCards_.size)
        return false;

    auto stage = [&](VkBuffer destination, VkDeviceSize offset, const void* data, size_t bytes) {
        if (bytes == 0)
            return;
        PendingUpload p{createBuffer(device_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload), destination,
                        offset};
        std::memcpy(p.staging.mapped, data, bytes);
        pendingUploads_.push_back(p);
    };
    MeshRange& r = meshes_[mesh];
    r.vertexOffset = int32_t(vertexUsed_);
    r.firstIndex[0] = uint32_t(indexUsed_);
    r.indexCount[0] = uint32_t(d.indices.size());
    r.firstIndex[1] = uint32_t(indexUsed_ + d.indices.size());
    r.indexCount[1] = uint32_t(lod1Indices.size());
    r.firstLeaf = uint32_t(leafUsed_);
    r.leafCount[0] = uint32_t(d.leaves.size());
    r.leafCount[1] = uint32_t((d.leaves.size() + kLod1LeafDivisor - 1) / kLod1LeafDivisor);
    r.boundsMin = d.boundsMin;
    r.boundsMax = d.boundsMax;

    stage(barkVertices_.buffer, vertexUsed_ * sizeof(MeshVertex), d.vertices.data(), d.vertices.size_bytes());
    std::vector<uint32_t> indices(indexCount);
    std::copy(d.indices.begin(), d.indices.end(), indices.begin());
    std::copy(lod1Indices.begin(), lod1Indices.end(), indices.begin() + std::ptrdiff_t(d.indices.size()));
    stage(barkIndices_.buffer, indexUsed_ * sizeof(uint32_t), indices.data(), indices.size() * sizeof(uint32_t));
    std::vector<LeafCard> leaves(d.leaves.size());
    spreadLeaves(d.leaves, leaves.data());
    stage(leafCards_.buffer, leafUsed_ * sizeof(LeafCard), leaves.data(), leaves.size() * sizeof(LeafCard));
    shader::MeshInfo info{glm::vec4(r.boundsMin, float(r.impostorCell)), glm::vec4(r.boundsMax, 0)};
    stage(meshInfos_.buffer, mesh * sizeof(shader::MeshInfo), &info, sizeof(info));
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
    updateSceneBounds();
    captureImpostors();
    shadowDirty_ = true;
    shadowsStale_ = false;
    return true;
}

void Renderer::recordUploads(VkCommandBuffer cmd, uint32_t slot)
{
    SlotBuffers& sb = slots_[slot];
    for (Buffer& b : sb.retired) // this slot's previous frame has finished (record()'s contract)
        destroyBuffer(device_, b);
    sb.retired.clear();
    if (pendingUploads_.empty())
        return;
    for (PendingUpload& p : pendingUploads_) {
        VkBufferCopy region{0, p.offset, p.staging.size};
        vkCmdCopyBuffer(cmd, p.staging.buffer, p.destination, 1, &region);
        sb.retired.push_back(p.staging);
    }
    pendingUploads_.clear();
    VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT |
                            VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dep);
}

void Renderer::buildShadowDraws(uint32_t slot)
{
    // Every tree whose bounds reach the shadow region, at level 1, grouped by mesh, into this slot's
    // host-visible buffers (the slot's previous frame has finished).
    std::vector<shader::TreeInstance> gpu;
    std::vector<VkDrawIndexedIndirectCommand> bark;
    std::vector<VkDrawIndirectCommand> leaves;
    for (size_t o = 0; o < instanceOrder_.size();) {
        uint32_t mesh = instanceDescs_[instanceOrder_[o]].mesh;
        uint32_t first = uint32_t(gpu.size());
        for (; o < instanceOrder_.size() && instanceDescs_[instanceOrder_[o]].mesh == mesh; ++o) {
            uint32_t i = instanceOrder_[o];
            const glm::vec4& sphere = instanceSpheres_[i];
            if (glm::length(glm::vec3(sphere) - shadowCentre_) > shadowRadius_ + sphere.w)
                continue;
            const TreeInstanceDesc& d = instanceDescs_[i];
            gpu.push_back({glm::vec4(d.position, d.scale), d.rotation, glm::vec4(d.barkColor, 0),
                           glm::vec4(kLod1LeafScale, float(mesh), 0, 0)});
        }
        uint32_t count = uint32_t(gpu.size()) - first;
        if (count == 0)
            continue;
        const MeshRange& r = meshes_[mesh];
        if (r.indexCount[1] > 0)
            bark.push_back({r.indexCount[1], count, r.firstIndex[1], r.vertexOffset, first});
        if (r.leafCount[1] > 0)
            leaves.push_back({6 * r.leafCount[1], count, 6 * r.firstLeaf, first});
    }
    SlotBuffers& sb = slots_[slot];
    bool replaced = ensureHostBuffer(device_, sb.shadowInstances, std::max<size_t>(gpu.size(), 1) * sizeof(gpu[0]),
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    ensureHostBuffer(device_, sb.shadowBarkCommands, std::max<size_t>(bark.size(), 1) * sizeof(VkDrawIndexedIndirectCommand),
                     VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    ensureHostBuffer(device_, sb.shadowLeafCommands, std::max<size_t>(leaves.size(), 1) * sizeof(VkDrawIndirectCommand),
                     VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    std::memcpy(sb.shadowInstances.mapped, gpu.data(), gpu.size() * sizeof(gpu[0]));
    std::memcpy(sb.shadowBarkCommands.mapped, bark.data(), bark.size() * sizeof(VkDrawIndexedIndirectCommand));
    std::memcpy(sb.shadowLeafCommands.mapped, leaves.data(), leaves.size() * sizeof(VkDrawIndirectCommand));
    sb.shadowBarkCount = uint32_t(bark.size());
    sb.shadowLeafCount = uint32_t(leaves.size());
    if (replaced || !sb.shadowSetWritten) {
        writeDescriptors(options_.framesInFlight + slot, sb.uniforms, sb.shadowInstances);
        sb.shadowSetWritten = true;
    }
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
    lighting_ = lighting;
    lighting_.sunDirection = sun;
    if (changed) {
        shadowDirty_ = true;
        if (!meshes_.empty())
            captureImpostors(); // impostors carry the sun's lighting
    }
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

void Renderer::cullAndSelect(const Camera& camera, float aspect, uint32_t viewportHeight, uint32_t slot)
{
    glm::vec4 planes[6];
    frustumPlanes(viewProjection(camera, aspect), planes);
    // Pixels per metre at distance 1: a tree h metres tall at distance d is h * k / d pixels.
    const float k = 0.5f * float(viewportHeight) / std::tan(0.5f * camera.fovY);

    frameInstances_.clear();
    frameBark_.clear();
    frameLeaves_.clear();
    lodStats_ = LodStats{};
    std::vector<uint32_t> levelOf(instanceOrder_.size());
    std::vector<float> distanceOf(instanceOrder_.size(), 0.0f);
    for (size_t o = 0; o < instanceOrder_.size(); ++o) {
        uint32_t i = instanceOrder_[o];
        const glm::vec4& s = instanceSpheres_[i];
        bool visible = true;
        for (const glm::vec4& p : planes)
            visible = visible && glm::dot(glm::vec3(p), glm::vec3(s)) + p.w > -s.w;
        if (!visible) {
            levelOf[o] = 3;
            lodStats_.culled++;
            continue;
        }
        float distance = std::max(glm::length(glm::vec3(s) - camera.position) - s.w, 0.1f);
        distanceOf[o] = distance;
        float pixels = instanceHeights_[i] * k / distance;
        uint32_t level = pixels >= options_.lod0Pixels ? 0 : pixels >= options_.lod1Pixels ? 1 : 2;
        if (forcedLod_ >= 0)
            level = uint32_t(forcedLod_);
        if (level == 2 && meshes_[instanceDescs_[i].mesh].impostorCell < 0)
            level = 1;
        levelOf[o] = level;
    }

    // Instances in level order, grouped by mesh within a level; a command per (level, mesh), the
    // commands of a level sorted front to back so near trees fill the depth buffer first and hide
    // the fragments behind them (shading, not triangles, is what lavapipe pays most for).
    std::vector<float> barkKey, leafKey;
    for (uint32_t level = 0; level < 3; ++level) {
        size_t barkStart = frameBark_.size(), leafStart = frameLeaves_.size();
        if (level == 2)
            impostorFirst_ = uint32_t(frameInstances_.size());
        for (size_t o = 0; o < instanceOrder_.size();) {
            uint32_t mesh = instanceDescs_[instanceOrder_[o]].mesh;
            uint32_t first = uint32_t(frameInstances_.size());
            float nearest = INFINITY;
            for (; o < instanceOrder_.size() && instanceDescs_[instanceOrder_[o]].mesh == mesh; ++o) {
                if (levelOf[o] != level)
                    continue;
                nearest = std::min(nearest, distanceOf[o]);
                const TreeInstanceDesc& d = instanceDescs_[instanceOrder_[o]];
                frameInstances_.push_back({glm::vec4(d.position, d.scale), d.rotation,
                                           glm::vec4(d.barkColor, d.highlighted ? 1.0f : 0.0f),
                                           glm::vec4(level == 0 ? 1.0f : kLod1LeafScale, float(mesh), 0, 0)});
            }
            uint32_t count = uint32_t(frameInstances_.size()) - first;
            if (count == 0)
                continue;
            lodStats_.instances[level] += count;
            const MeshRange& r = meshes_[mesh];
            if (level == 2) {
                lodStats_.triangles[2] += 2ull * count;
                continue;
            }
            if (r.indexCount[level] > 0) {
                frameBark_.push_back({r.indexCount[level], count, r.firstIndex[level], r.vertexOffset, first});
                barkKey.push_back(nearest);
            }
            if (r.leafCount[level] > 0) {
                frameLeaves_.push_back({6 * r.leafCount[level], count, 6 * r.firstLeaf, first});
                leafKey.push_back(nearest);
            }
            lodStats_.triangles[level] += (uint64_t(r.indexCount[level] / 3) + 2ull * r.leafCount[level]) * count;
        }
        sortByKey(frameBark_, barkKey, barkStart);
        sortByKey(frameLeaves_, leafKey, leafStart);
    }
    impostorCount_ = uint32_t(frameInstances_.size()) - impostorFirst_;
    barkCount_ = uint32_t(frameBark_.size());
    leafCount_ = uint32_t(frameLeaves_.size());

    SlotBuffers& sb = slots_[slot];
    if (ensureHostBuffer(device_, sb.instances, std::max<size_t>(frameInstances_.size(), 1) * sizeof(shader::TreeInstance),
                         VK_BUFFER_USAGE_STORAGE_BUFFER_BIT))
        writeDescriptors(slot, sb.uniforms, sb.instances);
    ensureHostBuffer(device_, sb.barkCommands, std::max<size_t>(frameBark_.size(), 1) * sizeof(VkDrawIndexedIndirectCommand),
                     VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    ensureHostBuffer(device_, sb.leafCommands, std::max<size_t>(frameLeaves_.size(), 1) * sizeof(VkDrawIndirectCommand),
                     VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
    std::memcpy(sb.instances.mapped, frameInstances_.data(), frameInstances_.size() * sizeof(shader::TreeInstance));
    std::memcpy(sb.barkCommands.mapped, frameBark_.data(), frameBark_.size() * sizeof(VkDrawIndexedIndirectCommand));
    std::memcpy(sb.leafCommands.mapped, frameLeaves_.data(), frameLeaves_.size() * sizeof(VkDrawIndirectCommand));
}

void Renderer::drawTrees(VkCommandBuffer cmd, VkBuffer barkCommands, uint32_t barkCount, VkBuffer leafCommands,
                         uint32_t leafCount, uint32_t pass)
{
    shader::DrawConstants constants{pass, 0, 0, 0, glm::mat4(1)};
    vkCmdPushConstants(cmd, pipelineLayout_, kAllGraphics, 0, sizeof(constants), &constants);
    if (barkCount > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                          pass == shader::kPassShadow ? barkShadowPipeline_ : barkPipeline_);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &barkVertices_.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, barkIndices_.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexedIndirect(cmd, barkCommands, 0, barkCount, sizeof(VkDrawIndexedIndirectCommand));
    }
    if (leafCount > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS,
                          pass == shader::kPassShadow ? leafShadowPipeline_ : leafPipeline_);
        vkCmdDrawIndirect(cmd, leafCommands, 0, leafCount, sizeof(VkDrawIndirectCommand));
    }
}

void Renderer::renderShadowMap(VkCommandBuffer cmd, uint32_t slot)
{
    // An orthographic sun camera around the shadow region.
    const SlotBuffers& sb = slots_[slot];
    glm::vec3 centre = shadowCentre_;
    float radius = std::max(shadowRadius_, 1.0f);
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
        drawTrees(cmd, sb.shadowBarkCommands.buffer, sb.shadowBarkCount, sb.shadowLeafCommands.buffer,
                  sb.shadowLeafCount, shader::kPassShadow);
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

shader::FrameUniforms Renderer::frameUniforms(const Camera& camera, float aspect) const
{
    shader::FrameUniforms u{};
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
    u.atlasParams = glm::vec4(float(atlasPerRow_), float(atlasRows_), 0, 0);
    return u;
}

FrameStats Renderer::record(VkCommandBuffer cmd, const RenderTarget& target, const Camera& camera, uint32_t slot)
{
    FrameStats stats;
    SlotBuffers& sb = slots_[slot];
    const float aspect = float(target.width) / float(std::max(target.height, 1u));
    recordUploads(cmd, slot);
    cullAndSelect(camera, aspect, target.height, slot);

    // The shadow pass, when due, sets the light matrix; the uniforms written below (before submission)
    // hold it for every pass of this frame, the shadow set reading the same slot's buffer.
    // The shadow map covers a region around where the camera looks (the whole scene when it is
    // small); it is re-rendered when geometry or the sun changed or the camera left the region's core.
    {
        glm::vec3 sceneCentre = 0.5f * (sceneMin_ + sceneMax_);
        float sceneRadius = 0.5f * glm::length(sceneMax_ - sceneMin_);
        glm::vec3 centre = sceneCentre;
        float radius = sceneRadius;
        if (sceneRadius > kShadowRadius) {
            glm::vec3 ahead = camera.forward;
            ahead.y = 0;
            float al = glm::length(ahead);
            centre = camera.position + (al > 1e-4f ? ahead / al : glm::vec3(0)) * (0.5f * kShadowRadius);
            radius = kShadowRadius;
        }
        if (glm::length(centre - shadowCentre_) > 0.25f * radius || radius != shadowRadius_)
            shadowDirty_ = true;
        if (shadowDirty_) {
            shadowCentre_ = centre;
            shadowRadius_ = radius;
        }
    }
    if (shadowDirty_ || !shadowInitialized_) {
        buildShadowDraws(slot);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1,
                                &sets_[options_.framesInFlight + slot], 0, nullptr);
        renderShadowMap(cmd, slot);
        stats.shadowRendered = true;
        stats.drawCalls += (slots_[slot].shadowBarkCount > 0) + (slots_[slot].shadowLeafCount > 0);
    }
    shader::FrameUniforms u = frameUniforms(camera, aspect);
    std::memcpy(sb.uniforms.mapped, &u, sizeof(u));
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

    shader::DrawConstants constants{shader::kPassMain, 0, 0, 0, glm::mat4(1)};
    vkCmdPushConstants(cmd, pipelineLayout_, kAllGraphics, 0, sizeof(constants), &constants);
    drawTrees(cmd, sb.barkCommands.buffer, barkCount_, sb.leafCommands.buffer, leafCount_, shader::kPassMain);
    stats.drawCalls += (barkCount_ > 0) + (leafCount_ > 0);
    if (impostorCount_ > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, impostorPipeline_);
        vkCmdDraw(cmd, 6, impostorCount_, 0, impostorFirst_);
        stats.drawCalls++;
    }
    stats.triangles += lodStats_.triangles[0] + lodStats_.triangles[1] + lodStats_.triangles[2];
    // The terrain after the trees (and the sky last): what the trees cover fails the depth test before
    // it is shaded.
    if (terrainIndexCount_ > 0) {
        shader::DrawConstants terrainConstants{shader::kPassMain, 0, 0, 0, glm::mat4(1)};
        vkCmdPushConstants(cmd, pipelineLayout_, kAllGraphics, 0, sizeof(terrainConstants), &terrainConstants);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, terrainPipeline_);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &terrainVertices_.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, terrainIndices_.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, terrainIndexCount_, 1, 0, 0, 0);
        stats.drawCalls++;
        stats.triangles += terrainIndexCount_ / 3;
    }

    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, skyPipeline_);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    stats.drawCalls++;

    if (backdropVisible_ && overlaysVisible_) {
        shader::DrawConstants c{shader::kPassBackdrop, 0, 0, 0, backdropCorners_};
        vkCmdPushConstants(cmd, pipelineLayout_, kAllGraphics, 0, sizeof(c), &c);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, backdropPipeline_);
        vkCmdDraw(cmd, 6, 1, 0, 0);
        stats.drawCalls++;
    }

    if (overlaysVisible_ && sb.lineCount > 0) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, linePipeline_);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &sb.lines.buffer, &offset);
        vkCmdDraw(cmd, sb.lineCount, 1, 0, 0);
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
