// A 64-bit fingerprint of a grown tree: equal hashes mean bit-identical skeleton, bark and leaves.
// Used by tests and `sylva grow` to prove determinism across runs, thread counts and builds.
#pragma once

#include "tree_builder.h"

#include <cstddef>
#include <cstdint>

namespace growth {

// Hashes `size` bytes, continuing from `seed`. Not cryptographic; stable across platforms of the
// same endianness.
uint64_t hashBytes(const void* data, size_t size, uint64_t seed);

// Hashes the skeleton's topology and nodes, the bark vertices and indices, and the leaves.
uint64_t hashTree(const TreeResult& result);

} // namespace growth
