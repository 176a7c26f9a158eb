// Shared helpers of the export tests: grow a scene as `sylva export` does, export it, read it back with
// tinygltf and check it against the trees in memory.
#pragma once

#include "export/gltf_export.h"
#include "grown/grown_scene.h"
#include "grown/terrain_mesh.h"

#include "growth/forest_grower.h"
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/tree_hash.h"

#include <tiny_gltf.h>

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace export_test {

inline std::filesystem::path sourceDir() { return SYLVA_SOURCE_DIR; }
inline std::filesystem::path smallForest() { return sourceDir() / "tests/export/scenes/small_forest.json"; }

// A scene grown as `sylva export` grows it (sylva::growScene), with its terrain mesh.
struct Grown : sylva::GrownScene {
    sylva::TerrainMesh terrain;
};

// Loads, expands and grows `path` (asserting it is valid); only tree `treeId` when >= 0.
std::unique_ptr<Grown> growScene(const std::filesystem::path& path, int64_t treeId = -1);

struct Exported {
    sylva::ExportResult result;
    tinygltf::Model model; // the bytes read back by tinygltf
};

// Exports `grown` (with the terrain when `terrain`), asserts success and loads the bytes back.
Exported exportGrown(const Grown& grown, const sylva::ExportOptions& options, bool terrain = false);

// Parses a .glb or .gltf file's bytes with tinygltf; fails the test (and returns false) on errors.
bool loadModel(const std::vector<uint8_t>& bytes, sylva::GltfFormat format, tinygltf::Model& model);

// Every check the validator does not make, against the grown trees: per-template meshes equal to
// the bark and leaf data (positions bit for bit, counts, geometry hash), bounds, no degenerate
// triangles, tree placements (plain nodes and EXT_mesh_gpu_instancing accessors: equal counts, unit
// quaternions, finite values), embedded PNG textures, materials.
void checkExport(const Grown& grown, const sylva::ExportOptions& options, const Exported& exported, bool terrain);

// 64-bit hash of positions and indices as export lays them out: per template bark then leaves.
uint64_t expectedGeometryHash(const Grown& grown, bool leaves);
// The same over the meshes found in `model` (by their names), in template order.
uint64_t fileGeometryHash(const Grown& grown, const tinygltf::Model& model, bool leaves);

// The accessor's elements, copied out; asserts the element size matches T and the data is packed.
template <class T>
std::vector<T> readAccessor(const tinygltf::Model& model, int index)
{
    std::vector<T> out;
    if (index < 0 || size_t(index) >= model.accessors.size()) {
        ADD_FAILURE() << "accessor " << index << " does not exist";
        return out;
    }
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    const size_t elementSize = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType)) *
                                      tinygltf::GetNumComponentsInType(uint32_t(a.type)));
    EXPECT_EQ(elementSize, sizeof(T)) << "accessor " << index;
    const tinygltf::BufferView& view = model.bufferViews[size_t(a.bufferView)];
    EXPECT_TRUE(view.byteStride == 0 || view.byteStride == sizeof(T)) << "accessor " << index;
    const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
    const size_t begin = view.byteOffset + a.byteOffset;
    if (elementSize != sizeof(T) || begin + a.count * sizeof(T) > data.size() ||
        a.count * sizeof(T) > view.byteLength) {
        ADD_FAILURE() << "accessor " << index << " does not fit its buffer";
        return out;
    }
    out.resize(a.count);
    std::memcpy(out.data(), data.data() + begin, a.count * sizeof(T));
    return out;
}

} // namespace export_test
