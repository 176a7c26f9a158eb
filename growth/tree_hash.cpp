#include "tree_hash.h"

#include "rng.h"

#include <cstring>

namespace growth {

uint64_t hashBytes(const void* data, size_t size, uint64_t seed)
{
    const unsigned char* p = static_cast<const unsigned char*>(data);
    uint64_t h = mix64(seed ^ (uint64_t(size) * 0x9e3779b97f4a7c15ull));
    while (size >= 8) {
        uint64_t w;
        std::memcpy(&w, p, 8);
        h = (h ^ mix64(w)) * 0xff51afd7ed558ccdull;
        p += 8;
        size -= 8;
    }
    uint64_t tail = 0;
    if (size != 0) // an empty span may have no data pointer at all
        std::memcpy(&tail, p, size);
    return mix64(h ^ mix64(tail ^ (uint64_t(size) << 56)));
}

uint64_t hashSkeleton(const Skeleton& skeleton)
{
    uint64_t h = 0x5719a0000000001ull;
    for (const Branch& b : skeleton.branches) {
        const uint32_t words[] = {uint32_t(b.parent), uint32_t(b.volume), b.order, b.level, b.nodeCount,
                                  b.attachNode};
        h = hashBytes(words, sizeof(words), h);
        h = hashBytes(skeleton.begin(b), sizeof(Node) * b.nodeCount, h);
    }
    return h;
}

uint64_t hashTree(const TreeResult& r)
{
    uint64_t h = hashSkeleton(r.skeleton);
    h = hashBytes(&r.bark.box, sizeof(VertexBox), h);
    h = hashBytes(r.bark.vertices.data(), r.bark.vertices.size() * sizeof(BarkVertex), h);
    // The implied triangle list, as the mesher once stored it: compact storage moves no hash.
    thread_local std::vector<uint32_t> indices;
    barkIndices(r.bark, indices);
    h = hashBytes(indices.data(), indices.size() * sizeof(uint32_t), h);
    h = hashBytes(&r.leafBox, sizeof(VertexBox), h);
    h = hashBytes(r.leaves.data(), r.leaves.size() * sizeof(LeafInstance), h);
    if (!r.leafBlade.empty()) // only a drawn blade: trees without one hash as before it existed
        h = hashBytes(r.leafBlade.data(), r.leafBlade.size() * sizeof(float), h);
    return h;
}

} // namespace growth
