// Shared by the renderer's source files (renderer.cpp, renderer_frame.cpp, renderer_impostors.cpp,
// renderer_pipelines.cpp): level-of-detail constants and small buffer helpers. Not a public header.
#pragma once

#include "renderer.h"
#include "lod.h"
#include "vk/rendering.h"
#include "vk/vk_check.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstring>
#include <vector>

namespace engine::detail {

// Bark index ranges of a mesh (MeshRange::firstIndex): the full mesh and simplifiedBark's (lod.h).
constexpr uint32_t kFullBark = 0, kNearBark = 1, kReducedBark = 2;
// Level 1 (and the impostors' and shadows' captures): the reduced bark; a quarter of the leaves, each
// twice as large (four times the area) so the crown keeps its cover.
constexpr uint32_t kLod1LeafDivisor = 4;
constexpr float kLod1LeafScale = 2.0f;
// Thinned ground cover grows by at most this much (beyond, it fades out): RendererOptions::coverFullPixels.
constexpr float kCoverMaxGrowth = 2.0f;
// Ground cover is culled in square tiles this many metres wide (Renderer::buildCoverTiles).
constexpr float kCoverTile = 8.0f;
// Leaves thinned with distance (cullAndSelect): cards are drawn at least about this many pixels
// large, down to this fraction of a tree's leaves.
constexpr float kMinLeafPixels = 8.0f;
constexpr float kMinLeafFraction = 1.0f / 16.0f;
constexpr uint32_t kMaxAtlasSide = 8192;
// Radius of the shadow map's region in a scene larger than it (metres): 2048 texels over 300 m.
constexpr float kShadowRadius = 150.0f;


inline const VkPipelineStageFlags2 kFragmentTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
// Leaves read the shadow map per corner, everything else per fragment.
inline const VkPipelineStageFlags2 kShadowReaders =
    VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
inline const VkShaderStageFlags kAllGraphics = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

// A device-local arena of at least 16 bytes (Vulkan has no empty buffers), filled by uploads.
inline Buffer makeArena(const Device& device, VkDeviceSize bytes, VkBufferUsageFlags usage)
{
    // TRANSFER_SRC too: a full arena is copied into a larger one (Renderer::growArenas).
    return createBuffer(device, std::max<VkDeviceSize>(bytes, 16),
                        usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Device);
}

// Grows a host-visible buffer to hold `bytes`; returns true when it was replaced.
inline bool ensureHostBuffer(const Device& device, Buffer& b, VkDeviceSize bytes, VkBufferUsageFlags usage)
{
    if (b.buffer && b.size >= bytes)
        return false;
    destroyBuffer(device, b);
    b = createBuffer(device, std::max<VkDeviceSize>(bytes + bytes / 2, 256), usage, MemoryUse::Upload);
    return true;
}

// The six planes of a view-projection's frustum (Gribb and Hartmann), normals pointing inward.
inline void frustumPlanes(const glm::mat4& m, glm::vec4 planes[6])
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

} // namespace engine::detail
