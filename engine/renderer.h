// The renderer: records a frame (the shadow map when due; then bark, leaves and impostors, the terrain,
// the sky, and the overlays: reference photo and lines) into a command buffer, for a window's swapchain
// image or an offscreen image alike (docs/renderer.md).
//
// Bark of every tree mesh lives in one vertex and one index arena, leaves in one card arena; all
// instances of all meshes are drawn with two indexed indirect draws (bark; leaves, as quads from a
// shared index list), a command per mesh and level of detail, so draw calls do not grow with the
// tree count. Colour targets are UNORM: the shaders encode sRGB (shaders/common.glsl).
//
// Level of detail, chosen per instance and frame from the tree's height on screen after frustum
// culling: level 0 draws the full bark, or its near simplification while that is within two pixels
// (lod.h), and every leaf down to a quarter of them; level 1 the reduced bark and a quarter to a
// sixteenth of the leaves. Leaves are thinned so that cards stay about 8 px large, grown to keep the
// crown's cover. Trees under lod1Pixels are impostors, one card showing the tree's capture in a
// mip-mapped atlas. Each tree is drawn at exactly one level, so there are no holes. The shadow map
// (level 1 for the trees of a region around the view, the whole scene when it is small) is
// re-rendered only when geometry or the sun changed, or the camera left the region's core.
//
// Thread safety: one thread. Content setters wait for the GPU to go idle (they replace buffers a
// frame in flight may read); record() never waits.
#pragma once

#include "lod.h"
#include "render_types.h"
#include "vk/device.h"
#include "vk/resources.h"

#include "shaders/interop.h"

#include <vulkan/vulkan.h>

#include <glm/mat4x4.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace engine {

struct RendererOptions {
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM; // UNORM: the shaders encode sRGB (common.glsl)
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    uint32_t shadowMapSize = 2048;
    uint32_t framesInFlight = 2; // frame slots: record(slot) for slot < framesInFlight
    // A tree at least this many pixels tall on screen is drawn at level 0, at least lod1Pixels at
    // level 1, smaller ones as impostors. lod1Pixels = 0 turns impostors off.
    float lod0Pixels = 420.0f;
    float lod1Pixels = 280.0f;
    // Impostor atlas cell, pixels: about 1:1 for a tree lod1Pixels tall. Halved (down to a quarter)
    // while a scene's meshes do not fit an 8192-pixel square.
    uint32_t impostorWidth = 192, impostorHeight = 256;
    // Ground cover shorter than this on screen is thinned: a fraction (pixels / this)^2 of it is drawn,
    // grown by up to kCoverMaxGrowth to keep its cover (docs/renderer.md, "Ground cover").
    float coverFullPixels = 10.0f;
    // With wind, how often a second the shadow map is re-rendered to follow the sway (at the animation
    // time's ticks, so headless renders stay reproducible); 0 keeps the rest pose's map, which swaying
    // surfaces read at their rest positions (docs/renderer.md, "Wind").
    float windShadowHz = 0.0f;
};

struct LodStats {
    uint32_t instances[3] = {}; // trees drawn at level 0, level 1, as impostors
    uint32_t groundCover = 0;   // ground-cover instances drawn (after thinning), at any level
    uint32_t culled = 0;
    uint64_t triangles[3] = {};
    uint64_t leaves[2] = {};    // leaf cards drawn at level 0 and level 1 (after thinning)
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

    // Replaces mesh `mesh` between frames without waiting for the GPU (a tree regrown after an edit):
    // the new geometry goes into free arena space and is uploaded by the next record(); the old range
    // stays unused until the next setTreeMeshes(). `simplified` is its simplified bark (simplifiedBark
    // or quickSimplifiedBark in lod.h; an empty near level draws the full mesh), computed by the
    // caller, off the frame thread. The shadow map and the mesh's impostor are
    // refreshed by refreshShadowsAndImpostors(). Returns false when the arenas are full: the caller
    // then rebuilds with setTreeMeshes().
    bool updateTreeMesh(uint32_t mesh, const TreeMeshDesc& desc, const SimplifiedBark& simplified);
    // Appends a mesh between frames without waiting, as updateTreeMesh() replaces one (a tree added
    // live): its index (the next one), or nullopt when the arenas are full. It has no impostor (far
    // away it draws at level 1) until the next setTreeMeshes().
    std::optional<uint32_t> addTreeMesh(const TreeMeshDesc& desc, const SimplifiedBark& simplified);
    // Draws tree mesh `mesh` with another look (bark, leaf, autumn colour, evergreen: a species' look
    // edited) from the next frame, its geometry unchanged; its impostor follows at the next
    // refreshShadowsAndImpostors(). False when the mesh already has that look.
    bool setTreeMeshLook(uint32_t mesh, TreeLook look);
    // Replaces the instances between frames without waiting (trees added, hidden or moved live); the
    // meshes stay. Shadows are refreshed by refreshShadowsAndImpostors().
    void updateInstances(std::span<const TreeInstanceDesc> instances);
    // Re-renders the shadow map and the impostors after updateTreeMesh() calls (waits for the GPU: call
    // it once edits settle). Returns whether anything was stale.
    bool refreshShadowsAndImpostors();
    bool shadowsStale() const { return shadowsStale_; }
    // Ground cover (grass, shrubs): meshes and instances of its own, drawn with the trees' pipelines
    // and levels of detail but never one of the trees: tree mesh and instance indices do not move, and
    // setInstances() keeps it. The meshes are copied and placed in the arenas by the next
    // setTreeMeshes() (call this first; until then only the trees are drawn); the instances name them
    // by their index in `meshes`.
    void setGroundCover(std::span<const GroundCoverMeshDesc> meshes, std::span<const TreeInstanceDesc> instances);
    // Replaces the ground cover's instances between frames without waiting for the GPU or a rebuild
    // (the understory placed again, on a worker, after an edit), as updateInstances() replaces the
    // trees'. True when `meshes` equal, by content, those setGroundCover() gave, which stay; false,
    // changing nothing, when they differ (a layer added, removed or reshaped): the caller then calls
    // setGroundCover() and setTreeMeshes(). Shrubs' shadows are refreshed by refreshShadowsAndImpostors().
    bool updateGroundCover(std::span<const GroundCoverMeshDesc> meshes, std::span<const TreeInstanceDesc> instances);
    void setTerrain(const TerrainDesc& terrain);
    void setLighting(const Lighting& lighting);
    // The season (engine/tree_look.h: 0 spring, 1 summer, the default, 2 autumn, 3 winter; between them a
    // blend): leaf colours and shedding, dormant ground. A change recaptures the impostors and the
    // shadow map (shed leaves cast none).
    void setSeason(float season);
    const SeasonState& season() const { return season_; }
    // The animation time, seconds (the wind's): from the frame count and time step headless, the frame
    // clock in the window. Never read from a clock here.
    void setTime(double seconds) { time_ = seconds; }
    // Overlay lines for frame slot `slot` (pairs of vertices; drawn on top of the scene, depth-tested).
    void setLines(uint32_t slot, std::span<const LineVertex> vertices);
    void setOverlaysVisible(bool visible) { overlaysVisible_ = visible; }
    // A reference photo drawn as a quad with these world corners (bottom-left, bottom-right,
    // top-right, top-left), blended at `opacity` behind what stands in front of it. Null pixels remove
    // it. Uploading waits for the GPU (a photo is loaded rarely); moving it or changing the opacity
    // does not.
    void setBackdrop(const uint8_t* rgba, uint32_t width, uint32_t height);
    void placeBackdrop(const glm::vec3 corners[4], float opacity);
    // Overrides the level of detail for every tree (0, 1 or 2 = impostor), or -1 to choose by distance.
    void forceLod(int level) { forcedLod_ = level; }
    const LodStats& lodStats() const { return lodStats_; }

    // Records one frame. `slot` selects the per-frame uniform buffer: the caller guarantees the
    // previous frame that used it has finished.
    FrameStats record(VkCommandBuffer cmd, const RenderTarget& target, const Camera& camera, uint32_t slot);

    // World-space bounds of all instances and the terrain (what the shadow map covers).
    glm::vec3 sceneMin() const { return sceneMin_; }
    glm::vec3 sceneMax() const { return sceneMax_; }

    static glm::mat4 viewProjection(const Camera& camera, float aspect);

private:
    struct MeshRange {
        int32_t vertexOffset;
        uint32_t vertexCount;
        // Bark triangles: the full mesh, then simplifiedBark's near and reduced ones (lod.h).
        uint32_t firstIndex[3], indexCount[3];
        uint32_t firstLeaf, leafCount[2];      // a level draws a prefix of the mesh's (spread) leaves
        float leafSize;                        // mean leaf card size, mesh units
        glm::vec3 boundsMin, boundsMax;
        VertexBox vertexBox;                   // TreeMeshDesc::vertexBox
        VertexBox leafBox;                     // TreeMeshDesc::leafBox
        int32_t impostorCell;                  // -1: no impostor (level 1 instead)
        bool hasLeafBlade;                     // the leaves have a drawn blade (TreeMeshDesc::leafBlade)
        TreeLook look = TreeLook::Broadleaf;   // TreeMeshDesc::look; GroundCover for the ground cover's
        bool groundCover = false, castsShadows = true;
        float leafBlade[kLeafBladeStations];
    };
    static shader::MeshInfo meshInfo(const MeshRange& r);
    // Places mesh `mesh`'s geometry in free arena space and stages its upload; false when full.
    bool stageMesh(uint32_t mesh, const TreeMeshDesc& desc, const SimplifiedBark& simplified);
    void stageMeshInfo(uint32_t mesh); // stages meshes_[mesh]'s info into its slot
    // The tree instances, then the ground cover's (meshes after the trees'), grouped by mesh; no GPU work.
    void assignInstances(std::span<const TreeInstanceDesc> instances);
    VkDrawIndexedIndirectCommand leafCommand(const MeshRange& r, uint32_t leaves, uint32_t instances,
                                             uint32_t firstInstance) const;
    // A mesh's ranges for its vertices, bark levels and leaves starting at these arena elements; the
    // bark levels' indices (barkIndexCount of them) are written to `indices`, arena element indexBase
    // on (the mapped arena itself, or staging).
    static MeshRange placeMesh(const TreeMeshDesc& desc, const SimplifiedBark& simplified, size_t firstVertex,
                               size_t indexBase, size_t firstLeaf, uint32_t* indices);
    static size_t barkIndexCount(const TreeMeshDesc& desc, const SimplifiedBark& simplified)
    {
        return desc.indexCount() + simplified.near.size() + simplified.reduced.size();
    }
    struct SlotBuffers {
        Buffer uniforms, instances, barkCommands, leafCommands, lines;
        uint32_t lineCount = 0;
        std::vector<Buffer> retired; // staging buffers of uploads this slot's last frame recorded
        Buffer shadowInstances, shadowBarkCommands, shadowLeafCommands; // the shadow pass's draws
        uint32_t shadowBarkCount = 0, shadowLeafCount = 0;
        bool shadowSetWritten = false;
    };
    // A copy recorded before the next frame's draws: staging bytes into an arena at `offset`, or (no
    // staging buffer) an old arena's live ranges into its larger replacement.
    struct PendingUpload {
        Buffer staging;
        VkBuffer destination;
        VkDeviceSize offset = 0;
        VkBuffer source = VK_NULL_HANDLE;
        std::vector<VkBufferCopy> regions;
    };
    struct RetiredArena {
        Buffer buffer;
        uint32_t framesLeft; // freed at the record() that brings this to 0
    };
    // Replaces the full arenas by larger ones holding the live ranges compacted plus room for `need`
    // more elements (vertices, indices, leaves), without waiting for the GPU (renderer_arenas.cpp).
    void growArenas(size_t needVertices, size_t needIndices, size_t needLeaves);
    // New, empty arenas of these sizes plus headroom for a whole rebuild (setTreeMeshes; the GPU idle).
    void replaceArenas(size_t vertexBytes, size_t indexBytes, size_t leafBytes, size_t meshCount);
    void retireArenas(); // one frame recorded: frees the old arenas no frame can read any more

    // The graphics pipelines, one per kind of draw and target (main, impostor capture, shadow map).
    enum PipelineId : uint32_t {
        kBarkPipeline, kBarkCapturePipeline, kBarkShadowPipeline,
        kLeafPipeline, kLeafCapturePipeline, kLeafShadowPipeline,
        kTerrainPipeline, kImpostorPipeline, kSkyPipeline, kLinePipeline, kBackdropPipeline,
        kPipelineCount
    };
    void createPipelines();
    void destroyPipelines();
    void bindPipeline(VkCommandBuffer cmd, PipelineId id) const;
    void writeDescriptors(uint32_t set, const Buffer& uniforms, const Buffer& instances);
    void writeAllDescriptors();
    void updateSceneBounds();
    void buildShadowDraws(uint32_t slot);
    void captureImpostors();
    void recordUploads(VkCommandBuffer cmd, uint32_t slot);
    // Records the copies of every pending upload and a barrier before their use; returns the staging
    // buffers, for the caller to free once the commands have run.
    std::vector<Buffer> recordPendingUploads(VkCommandBuffer cmd);
    void updateInstanceBounds();
    // Ground cover (renderer.cpp): its instances and ranks, and its tiles (culled as one, their tufts
    // in rank order, so thinning stops at the first tuft it drops).
    void setCoverInstances(std::span<const TreeInstanceDesc> instances);
    void buildCoverTiles();
    // One instance chosen for this frame: its (level, mesh, instance) as a sort key and its screen size.
    struct Drawn {
        uint64_t key;
        float distance, pixels, growth;
    };
    void selectGroundCover(const glm::vec4 planes[6], const Camera& camera, float k, std::vector<Drawn>& drawn) const;
    void emitDraws(std::span<const Drawn> drawn, float k);
    void renderShadowMap(VkCommandBuffer cmd, uint32_t slot);
    void cullAndSelect(const Camera& camera, float aspect, uint32_t viewportHeight, uint32_t slot);
    void drawTrees(VkCommandBuffer cmd, VkBuffer barkCommands, uint32_t barkCount, VkBuffer leafCommands,
                   uint32_t leafCount, uint32_t pass);
    shader::FrameUniforms frameUniforms(const Camera& camera, float aspect, uint32_t viewportHeight) const;
    void windAndSkyUniforms(shader::FrameUniforms& u) const; // the wind's and the sky model's block

    const Device& device_;
    RendererOptions options_;

    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
    VkDescriptorPool descriptorPool_ = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> sets_; // main per slot, shadow per slot, then impostor capture
    VkPipeline pipelines_[kPipelineCount] = {}; // described by renderer_pipelines.cpp's table
    GpuImage backdrop_;
    bool backdropVisible_ = false;
    glm::mat4 backdropCorners_{0};

    GpuImage barkTexture_, shadowMap_, impostorAtlas_;
    VkSampler textureSampler_ = VK_NULL_HANDLE, shadowSampler_ = VK_NULL_HANDLE, atlasSampler_ = VK_NULL_HANDLE;
    uint32_t atlasPerRow_ = 1, atlasRows_ = 1;
    uint32_t cellWidth_ = 0, cellHeight_ = 0; // the atlas's cells (RendererOptions::impostorWidth, or less)

    Buffer barkVertices_, barkIndices_, leafCards_, meshInfos_;
    size_t vertexUsed_ = 0, indexUsed_ = 0, leafUsed_ = 0; // elements; capacities are the buffers' sizes
    // Leaf cards are indexed, four vertices a leaf: quadCapacity_ leaves' worth of quads (indices 4k,
    // 4k+1, 4k+2, 4k, 4k+2, 4k+3) at quadFirstIndex_ of the bark index arena, for drawn blades, and then
    // as many triangles (4k, 4k+1, 4k+2: the fourth vertex is never run) for the looks' blades
    // (shaders/leaf_card.glsl says why).
    static constexpr size_t kLeafListIndices = 6 + 3; // per leaf of quadCapacity_
    uint32_t quadFirstIndex_ = 0, quadCapacity_ = 0;
    std::vector<PendingUpload> pendingUploads_;
    std::vector<RetiredArena> retiredArenas_;
    std::vector<bool> setsStale_; // per slot: its main set still names replaced arenas
    bool shadowsStale_ = false;
    std::vector<MeshRange> meshes_;
    std::vector<TreeInstanceDesc> instanceDescs_;
    std::vector<uint32_t> instanceOrder_;   // instance indices sorted by mesh
    std::vector<glm::vec4> instanceSpheres_; // world bounding spheres (xyz centre, w radius)
    std::vector<float> instanceHeights_;    // world height of each instance's tree

    // Ground cover: owned copies of its meshes, placed after the trees' in meshes_ by setTreeMeshes,
    // and its instances, after the trees' in instanceDescs_ (their mesh indices offset) once placed.
    struct OwnedMesh {
        std::vector<TreeVertex> vertices;
        VertexBox vertexBox;
        std::vector<uint32_t> indices;
        std::vector<LeafCard> leaves;
        VertexBox leafBox;
        std::vector<float> leafBlade;
        glm::vec3 boundsMin, boundsMax;
        bool castsShadows;
    };
    std::vector<OwnedMesh> coverMeshes_;
    std::vector<TreeInstanceDesc> coverInstances_;
    std::vector<float> coverRank_;          // per ground-cover instance: thinned away below this fraction
    struct CoverTile {
        glm::vec4 sphere;       // bounds every tuft's sphere
        float height;           // the tallest tuft's, metres
        uint32_t first, count;  // into coverTileOrder_
    };
    std::vector<CoverTile> coverTiles_;
    std::vector<uint32_t> coverTileOrder_;  // ground-cover instance indices, tile by tile, each by rank
    bool coverTilesStale_ = true;
    uint32_t treeMeshCount_ = 0, treeInstanceCount_ = 0;
    bool coverPlaced_ = false;              // coverMeshes_ are in the arenas (meshes_ from treeMeshCount_)

    // The shadow pass draws the trees of its region at level 1 (per-slot buffers); captures use these.
    Buffer captureUniforms_, captureInstance_;
    glm::vec3 shadowCentre_{0};
    float shadowRadius_ = 0;

    // Per frame slot: what culling and level selection chose.
    std::vector<SlotBuffers> slots_;
    uint32_t barkCount_ = 0, leafCount_ = 0, impostorFirst_ = 0, impostorCount_ = 0;
    std::vector<shader::TreeInstance> frameInstances_;
    std::vector<VkDrawIndexedIndirectCommand> frameBark_;
    std::vector<VkDrawIndexedIndirectCommand> frameLeaves_;
    LodStats lodStats_;
    int forcedLod_ = -1;

    Buffer terrainVertices_, terrainIndices_;
    uint32_t terrainIndexCount_ = 0;
    glm::vec3 terrainMin_{0}, terrainMax_{0};
    bool overlaysVisible_ = true;

    Lighting lighting_;
    SeasonState season_ = seasonState(1.0f);
    glm::vec3 sceneMin_{-1}, sceneMax_{1};
    glm::mat4 lightViewProj_{1};
    bool shadowDirty_ = true;
    bool shadowInitialized_ = false;
    double time_ = 0;
    int64_t windShadowTick_ = -1; // the windShadowHz tick the shadow map was rendered at
};

} // namespace engine
