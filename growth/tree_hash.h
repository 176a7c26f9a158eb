// 64-bit fingerprints of a grown tree: equal hashes mean bit-identical skeleton, bark and leaves
// (hashTree), or a bit-identical skeleton (hashSkeleton). Used by tests and `sylva grow` to prove
// determinism across runs, thread counts and builds.
#pragma once

#include "tree_builder.h"

#include <cstddef>
#include <cstdint>

namespace growth {

// Hashes `size` bytes, continuing from `seed`. Not cryptographic; stable across platforms of the
// same endianness.
uint64_t hashBytes(const void* data, size_t size, uint64_t seed);

// Hashes the skeleton alone: each branch's topology (parent, volume, order, level, node count, the
// parent's node it starts at) and its nodes (position, normal, arc length, radius). Growth decides it;
// the mesh formats (bark vertices, indices, leaf instances) do not, so a change of format never moves
// it (tests/scenes/skeleton_hashes.txt pins the shipped scenes').
uint64_t hashSkeleton(const Skeleton& skeleton);

// Continues hashSkeleton with the bark vertices and indices, the leaves and a drawn leaf blade.
uint64_t hashTree(const TreeResult& result);

} // namespace growth
