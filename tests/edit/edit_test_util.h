// Helpers shared by the edit tests: scenes from the source tree and the hashes of their grown trees.
#pragma once

#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/tree_builder.h"
#include "growth/tree_hash.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

namespace sylva::edit_testing {

inline std::filesystem::path source(const std::string& rel) { return std::filesystem::path(SYLVA_SOURCE_DIR) / rel; }

// The scene at `rel` (relative to the source root); an empty Scene, and a test failure, if it does not load.
inline scene::Scene loadFile(const std::string& rel)
{
    scene::LoadResult r = scene::loadScene(source(rel));
    EXPECT_TRUE(r.scene) << (r.errors.empty() ? "" : scene::formatError(r.errors[0]));
    return r.scene ? *r.scene : scene::Scene{};
}

// Every tree of `s` expanded and grown, by tree id.
inline std::map<uint32_t, uint64_t> grownHashes(const scene::Scene& s)
{
    scene::ExpandResult e = scene::expandScene(s);
    EXPECT_TRUE(e.errors.empty()) << (e.errors.empty() ? "" : scene::formatError(e.errors[0]));
    std::map<uint32_t, uint64_t> out;
    growth::TreeBuilder builder;
    growth::TreeResult result;
    for (const scene::ExpandedTree& t : e.trees) {
        builder.build(t.spec, result);
        out[t.id] = growth::hashTree(result);
    }
    return out;
}

} // namespace sylva::edit_testing
