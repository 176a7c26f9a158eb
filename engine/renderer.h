// The renderer: records a frame (shadow map when needed, terrain, bark, leaves, sky, overlays) into a
// command buffer, for a window's swapchain image or an offscreen image alike (DESIGN.md section 5).
//
// Bark of every tree mesh lives in one vertex and one index arena, leaves in one card arena; all
// instances of all meshes are drawn with one indexed indirect draw (bark) and one indirect draw
// (leaves), a command per mesh, so draw calls do not grow with the tree count. The shadow map is
// re-rendered only when geometry or the sun changed.
//
// Thread safety: one thread. Content setters wait for the GPU to go idle (they replace buffers a
// frame in flight may read); record() never waits.
#pragma once

#include "render_types.h"
#include "vk/device.h"
#include "vk/resources.h"

#include <vulkan/vulkan.h>

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace engine {

struct RendererOptions {
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_SRGB;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    uint32_t shadowMapSize = 2048;
    uint32_t framesInFlight = 2; // frame slots: record(slot) for slot < framesInFlight
};

// Where a frame goes. The colour image must allow COLOR_ATTACHMENT usage; the depth image is the
// renderer's to clear. record() moves colour from colorLayoutBefore to colorLayoutAfter.
struct RenderTarget {
    VkImage color = VK_NULL_HANDLE;
    VkImageView colorView = VK_NULL_HANDLE;
    VkImage depth = VK_NULL_HANDLE;
    VkImageView depthView = VK_NULL_HANDLE;
    uint32_t width = 0, height = 0;
    VkImageLayout colorLayoutBefore = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout colorLayoutAfter = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
};

class Renderer {
public:
    Renderer(const Device& device, const RendererOptions& options);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Replaces every tree mesh (the arenas are rebuilt) and invalidates the instances' mesh indices.
    void setTreeMeshes(std::span<const TreeMeshDesc> meshes);
    void setInstances(std::span<const TreeInstanceDesc> instances);
    void setTerrain(const TerrainDesc& terrain);
    void setLighting(const Lighting& lighting);
    // Overlay lines for frame slot `slot` (pairs of vertices; drawn on top of the scene, depth-tested).
    void setLines(uint32_t slot, std::span<const LineVertex> vertices);
    void setOverlaysVisible(bool visible) { overlaysVisible_ = visible; }

    // Records one frame. `slot` selects the per-frame uniform buffer: the caller guarantees the
    // previous frame that used it has finished.
    FrameStats record(VkCommandBuffer cmd, const RenderTarget& target, const Camera& camera, uint32_t slot);

    // World-space bounds of all instances and the terrain (what the shadow map covers).
    glm::vec3 sceneMin() const { return sceneMin_; }
    glm::vec3 sceneMax() const { return sceneMax_; }

    static glm::mat4 viewProjection(const Camera& camera, float aspect);

private:
    struct MeshRange {
        uint32_t firstIndex, indexCount;
        int32_t vertexOffset;
        uint32_t firstLeaf, leafCount;
        glm::vec3 boundsMin, boundsMax;
    };

    void createPipelines();
    void writeDescriptors();
    void updateSceneBounds();
    void renderShadowMap(VkCommandBuffer cmd);
    void drawTrees(VkCommandBuffer cmd, uint32_t pass, FrameStats* stats);

    const Device& device_;
    RendererOptions options_;

    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
    VkDescriptorPool descriptorPool_ = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> sets_;
    VkPipeline barkPipeline_ = VK_NULL_HANDLE, barkShadowPipeline_ = VK_NULL_HANDLE;
    VkPipeline leafPipeline_ = VK_NULL_HANDLE, leafShadowPipeline_ = VK_NULL_HANDLE;
    VkPipeline terrainPipeline_ = VK_NULL_HANDLE, skyPipeline_ = VK_NULL_HANDLE, linePipeline_ = VK_NULL_HANDLE;

    GpuImage leafTexture_, barkTexture_, shadowMap_;
    VkSampler textureSampler_ = VK_NULL_HANDLE, shadowSampler_ = VK_NULL_HANDLE;

    Buffer barkVertices_, barkIndices_, leafCards_;
    std::vector<MeshRange> meshes_;
    Buffer instances_, barkCommands_, leafCommands_;
    uint32_t drawCommandCount_ = 0, leafDrawCount_ = 0;
    uint64_t barkTrianglesPerFrame_ = 0, leafTrianglesPerFrame_ = 0;
    std::vector<TreeInstanceDesc> instanceDescs_;

    Buffer terrainVertices_, terrainIndices_;
    uint32_t terrainIndexCount_ = 0;
    glm::vec3 terrainMin_{0}, terrainMax_{0};

    std::vector<Buffer> frameUniforms_;
    std::vector<Buffer> lineBuffers_;
    std::vector<uint32_t> lineCounts_;
    bool overlaysVisible_ = true;

    Lighting lighting_;
    glm::vec3 sceneMin_{-1}, sceneMax_{1};
    glm::mat4 lightViewProj_{1};
    bool shadowDirty_ = true;
    bool shadowInitialized_ = false;
};

} // namespace engine
