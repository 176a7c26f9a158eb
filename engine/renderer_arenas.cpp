// Growing the mesh arenas between frames (Renderer::growArenas): when trees regrown or added live no
// longer fit, the live ranges move into larger arenas, compacted (the space of replaced meshes is
// reclaimed), with GPU copies recorded before the next frame's uploads. Nothing waits for the GPU:
// the old arenas are freed once every frame that may still read them has finished.
#include "renderer.h"
#include "renderer_internal.h"

namespace engine {
namespace {

// New arena sizes: the live data and what is needed now, half as much again, and 32 MiB.
VkDeviceSize grown(size_t bytes) { return bytes + bytes / 2 + (32u << 20); }

struct Compaction {
    std::vector<VkBufferCopy> regions;
    size_t used = 0; // elements
    // Appends `count` elements at `first` (old arena) to the compacted arena; returns their new start.
    size_t move(size_t first, size_t count, size_t elementBytes)
    {
        const size_t at = used;
        if (count > 0)
            regions.push_back({first * elementBytes, at * elementBytes, count * elementBytes});
        used += count;
        return at;
    }
};

} // namespace

void Renderer::growArenas(size_t needVertices, size_t needIndices, size_t needLeaves)
{
    Compaction vertices, indices, leaves;
    for (MeshRange& r : meshes_) {
        r.vertexOffset = int32_t(vertices.move(size_t(r.vertexOffset), r.vertexCount, sizeof(TreeVertex)));
        // A mesh's three bark levels are contiguous (placeMesh appends them in order).
        const uint32_t first = r.firstIndex[0];
        const size_t at = indices.move(first, size_t(r.indexCount[0]) + r.indexCount[1] + r.indexCount[2], sizeof(uint32_t));
        for (int level = 0; level < 3; ++level)
            r.firstIndex[level] = uint32_t(at + (r.firstIndex[level] - first));
        r.firstLeaf = uint32_t(leaves.move(r.firstLeaf, r.leafCount[0], sizeof(LeafCard)));
    }
    quadFirstIndex_ = uint32_t(indices.move(quadFirstIndex_, kLeafListIndices * size_t(quadCapacity_), sizeof(uint32_t)));

    struct Arena {
        Buffer& buffer;
        Compaction& live;
        size_t need, elementBytes;
        VkBufferUsageFlags usage;
    } arenas[] = {
        {barkVertices_, vertices, needVertices, sizeof(TreeVertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT},
        {barkIndices_, indices, needIndices, sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT},
        {leafCards_, leaves, needLeaves, sizeof(LeafCard), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
    };
    for (Arena& a : arenas) {
        Buffer bigger = detail::makeArena(device_, grown((a.live.used + a.need) * a.elementBytes), a.usage);
        // Uploads already pending into the old arena are recorded first, then this copy.
        if (!a.live.regions.empty())
            pendingUploads_.push_back({{}, bigger.buffer, 0, a.buffer.buffer, std::move(a.live.regions)});
        retiredArenas_.push_back({a.buffer, options_.framesInFlight + 1});
        a.buffer = bigger;
    }
    vertexUsed_ = vertices.used;
    indexUsed_ = indices.used;
    leafUsed_ = leaves.used;
    // Every set naming the leaf arena is rewritten before its next use.
    setsStale_.assign(slots_.size(), true);
    for (SlotBuffers& sb : slots_)
        sb.shadowSetWritten = false;
}

void Renderer::retireArenas()
{
    // record(slot) runs only after the slot's previous frame finished, so after framesInFlight + 1
    // records every frame recorded before the arenas were replaced has finished.
    std::erase_if(retiredArenas_, [&](RetiredArena& r) {
        if (--r.framesLeft > 0)
            return false;
        destroyBuffer(device_, r.buffer);
        return true;
    });
}

} // namespace engine
