#include "export/gltf_export.h"
#include "export/gltf_model_writer.h"

#include "engine/textures/texture_gen.h"

#include <tiny_gltf.h>

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

namespace sylva {

namespace {

constexpr const char* kInstancingExtension = "EXT_mesh_gpu_instancing";
// GLB lengths are uint32; leave room for the JSON chunk and headers.
constexpr size_t kMaxBufferBytes = size_t(UINT32_MAX) - (size_t(64) << 20);

// q * v * conj(q) for a unit quaternion (x, y, z, w).
glm::vec3 rotate(const glm::vec4& q, const glm::vec3& v)
{
    glm::vec3 u(q.x, q.y, q.z);
    glm::vec3 t = 2.0f * glm::cross(u, v);
    return v + q.w * t + glm::cross(u, t);
}

// Per-vertex tangents (xyz toward +u in the surface, w the bitangent's handedness, +-1) from the
// triangles' uv gradients, for the bark's normal map (glTF requires TANGENT with a normalTexture for a
// portable tangent space). A vertex without a usable gradient gets any unit vector across its normal.
std::vector<glm::vec4> tangentsOf(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                                  const std::vector<glm::vec2>& uvs, std::span<const uint32_t> indices)
{
    std::vector<glm::vec3> du(positions.size(), glm::vec3(0)), dv(positions.size(), glm::vec3(0));
    for (size_t k = 0; k + 2 < indices.size(); k += 3) {
        const uint32_t a = indices[k], b = indices[k + 1], c = indices[k + 2];
        const glm::vec3 e1 = positions[b] - positions[a], e2 = positions[c] - positions[a];
        const glm::vec2 t1 = uvs[b] - uvs[a], t2 = uvs[c] - uvs[a];
        const float det = t1.x * t2.y - t2.x * t1.y;
        if (!(std::abs(det) > 1e-12f))
            continue;
        const glm::vec3 u = (e1 * t2.y - e2 * t1.y) / det, v = (e2 * t1.x - e1 * t2.x) / det;
        for (uint32_t i : {a, b, c}) {
            du[i] += u;
            dv[i] += v;
        }
    }
    std::vector<glm::vec4> tangents(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        const glm::vec3 n = normals[i];
        glm::vec3 t = du[i] - n * glm::dot(n, du[i]); // Gram-Schmidt against the normal
        if (!(glm::dot(t, t) > 1e-20f)) {
            t = glm::cross(n, std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
        }
        t = glm::normalize(t);
        const float w = glm::dot(glm::cross(n, t), dv[i]) < 0.0f ? -1.0f : 1.0f;
        tangents[i] = glm::vec4(t, w);
    }
    return tangents;
}

tinygltf::Value idValue(uint32_t id)
{
    return id <= uint32_t(INT_MAX) ? tinygltf::Value(int(id)) : tinygltf::Value(double(id));
}

using gltf::ModelWriter;

struct TemplateMeshes {
    int bark = -1;   // glTF mesh index, -1 when the template has none
    int leaves = -1;
    size_t triangles = 0;
};

class ForestWriter {
public:
    ForestWriter(const ExportOptions& options, tinygltf::Model& model, float season)
        : options_(options), model_(model), writer_(model), season_(engine::seasonState(season))
    {
    }

    TemplateMeshes addTemplate(const ExportTemplate& t)
    {
        TemplateMeshes out;
        const growth::TreeResult& tree = *t.tree;
        // A sketched tree's predicted branches (the bark's tail) are suggestions, not part of the tree.
        const size_t vertexCount = tree.bark.vertices.size() - tree.predictedVertices;
        const std::span<const growth::BarkTube> tubes(tree.bark.tubes.data(), tree.bark.tubes.size() - tree.predictedTubes);
        barkIndices_.resize(3 * growth::triangleCount(tubes));
        growth::writeBarkIndices(tubes, barkIndices_.data());
        const std::span<const uint32_t> indices = barkIndices_;
        if (vertexCount != 0 && !indices.empty()) {
            positions_.clear();
            normals_.clear();
            uvs_.clear();
            for (size_t i = 0; i < vertexCount; ++i) { // decoded: glTF readers take floats
                positions_.push_back(tree.bark.position(i));
                normals_.push_back(tree.bark.normal(i));
                uvs_.push_back(tree.bark.uv(i));
            }
            tinygltf::Primitive p;
            p.attributes["POSITION"] = writer_.addVec3(positions_, TINYGLTF_TARGET_ARRAY_BUFFER, true);
            p.attributes["NORMAL"] = writer_.addVec3(normals_, TINYGLTF_TARGET_ARRAY_BUFFER, false);
            p.attributes["TEXCOORD_0"] = writer_.addVec2(uvs_, TINYGLTF_TARGET_ARRAY_BUFFER);
            p.attributes["TANGENT"] = writer_.addVec4(tangentsOf(positions_, normals_, uvs_, indices), TINYGLTF_TARGET_ARRAY_BUFFER);
            p.indices = writer_.addIndices(indices);
            p.material = barkMaterial(t);
            out.bark = writer_.addMesh(t.name + " bark", std::move(p));
            stats.vertices += vertexCount;
            stats.triangles += indices.size() / 3;
            out.triangles += indices.size() / 3;
        }
        if (options_.leaves && !tree.leaves.empty()) {
            positions_.clear();
            normals_.clear();
            uvs_.clear();
            colors_.clear();
            indices_.clear();
            for (const growth::LeafInstance& packed : tree.leaves) {
                // The season as the renderer draws it (shaders/season.glsl): shed leaves are left out.
                engine::LeafWords words;
                std::memcpy(words.data(), &packed, sizeof(words));
                const float hash = engine::leafHash(words);
                const growth::Leaf leaf = growth::unpackLeaf(packed, tree.leafBox);
                if (engine::leafShed(t.look, hash, season_))
                    continue;
                const uint8_t color[4] = {seasonChannel(leaf.color, 0, t.look, hash), seasonChannel(leaf.color, 1, t.look, hash),
                                          seasonChannel(leaf.color, 2, t.look, hash),
                                          255}; // the high byte is a variation value, not an opacity
                LeafCard card = leafCard(leaf);
                uint32_t first = uint32_t(positions_.size());
                for (int c = 0; c < 4; ++c) {
                    positions_.push_back(card.corners[c]);
                    normals_.push_back(card.normal);
                    uvs_.push_back({kLeafCardUv[c][0], kLeafCardUv[c][1]});
                    colors_.insert(colors_.end(), color, color + 4);
                }
                indices_.insert(indices_.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
            }
        }
        if (options_.leaves && !tree.leaves.empty() && !indices_.empty()) { // all shed: no leaf mesh
            const size_t leaves = positions_.size() / 4;
            tinygltf::Primitive p;
            p.attributes["POSITION"] = writer_.addVec3(positions_, TINYGLTF_TARGET_ARRAY_BUFFER, true);
            p.attributes["NORMAL"] = writer_.addVec3(normals_, TINYGLTF_TARGET_ARRAY_BUFFER, false);
            p.attributes["TEXCOORD_0"] = writer_.addVec2(uvs_, TINYGLTF_TARGET_ARRAY_BUFFER);
            p.attributes["COLOR_0"] = writer_.addColors(colors_);
            p.indices = writer_.addIndices(indices_);
            p.material = leafMaterial(tree.leafBlade, t.look);
            out.leaves = writer_.addMesh(t.name + " leaves", std::move(p));
            stats.vertices += 4 * leaves;
            stats.triangles += 2 * leaves;
            out.triangles += 2 * leaves;
        }
        return out;
    }

    // A node per part, children of `parent`, each referencing its mesh.
    void addParts(int parent, const TemplateMeshes& meshes, const tinygltf::Value* instancing)
    {
        auto part = [&](const char* name, int mesh) {
            if (mesh < 0)
                return;
            tinygltf::Node node;
            node.name = name;
            node.mesh = mesh;
            if (instancing)
                node.extensions[kInstancingExtension] = *instancing;
            int index = writer_.addNode(std::move(node));
            writer_.node(parent).children.push_back(index);
        };
        part("bark", meshes.bark);
        part("leaves", meshes.leaves);
    }

    int addPlainTree(const ExportPlacement& tree, const TemplateMeshes& meshes)
    {
        tinygltf::Node node;
        node.name = "tree " + std::to_string(tree.id);
        if (!tree.species.empty())
            node.name += " (" + tree.species + ")";
        node.translation = {tree.position.x, tree.position.y, tree.position.z};
        if (tree.rotation != 0)
            node.rotation = {0.0, std::sin(0.5 * double(tree.rotation)), 0.0, std::cos(0.5 * double(tree.rotation))};
        if (tree.scale != 1)
            node.scale = {tree.scale, tree.scale, tree.scale};
        int index = writer_.addNode(std::move(node));
        addParts(index, meshes, nullptr);
        return index;
    }

    int addInstancedGroup(const ExportTemplate& t, const std::vector<const ExportPlacement*>& trees,
                          const TemplateMeshes& meshes)
    {
        std::vector<glm::vec3> translations, scales;
        std::vector<glm::vec4> rotations;
        tinygltf::Value::Array ids;
        for (const ExportPlacement* tree : trees) {
            translations.push_back(glm::vec3(tree->position));
            double half = 0.5 * double(tree->rotation);
            glm::vec4 q(0.0f, float(std::sin(half)), 0.0f, float(std::cos(half)));
            rotations.push_back(q / glm::length(q));
            scales.push_back(glm::vec3(tree->scale));
            ids.push_back(idValue(tree->id));
        }
        tinygltf::Value::Object attributes;
        attributes["TRANSLATION"] = tinygltf::Value(writer_.addVec3(translations, 0, false));
        attributes["ROTATION"] = tinygltf::Value(writer_.addVec4(rotations, 0));
        attributes["SCALE"] = tinygltf::Value(writer_.addVec3(scales, 0, false));
        tinygltf::Value::Object extension;
        extension["attributes"] = tinygltf::Value(std::move(attributes));
        tinygltf::Value instancing(std::move(extension));

        tinygltf::Node group;
        group.name = t.name + " (" + std::to_string(trees.size()) + " trees)";
        tinygltf::Value::Object extras;
        extras["trees"] = tinygltf::Value(std::move(ids));
        group.extras = tinygltf::Value(std::move(extras));
        int index = writer_.addNode(std::move(group));
        addParts(index, meshes, &instancing);
        usedInstancing = true;
        return index;
    }

    int addTerrain(const TerrainMesh& terrain)
    {
        tinygltf::Primitive p;
        p.attributes["POSITION"] = writer_.addVec3(terrain.positions, TINYGLTF_TARGET_ARRAY_BUFFER, true);
        p.attributes["NORMAL"] = writer_.addVec3(terrain.normals, TINYGLTF_TARGET_ARRAY_BUFFER, false);
        p.indices = writer_.addIndices(terrain.indices);
        tinygltf::Material m;
        m.name = "terrain";
        m.pbrMetallicRoughness.baseColorFactor = {0.16, 0.22, 0.09, 1.0};
        m.pbrMetallicRoughness.metallicFactor = 0;
        m.pbrMetallicRoughness.roughnessFactor = 1;
        p.material = addMaterial(std::move(m));
        tinygltf::Node node;
        node.name = "terrain";
        node.mesh = writer_.addMesh("terrain", std::move(p));
        stats.vertices += terrain.positions.size();
        stats.triangles += terrain.triangleCount();
        stats.sceneTriangles += terrain.triangleCount();
        return writer_.addNode(std::move(node));
    }

    size_t bufferSize() const { return writer_.bufferSize(); }

    ExportStats stats;
    bool usedInstancing = false;
    bool textureFailed = false;

private:
    int addMaterial(tinygltf::Material m)
    {
        model_.materials.push_back(std::move(m));
        return int(model_.materials.size() - 1);
    }

    // A leaf's colour channel (linear RGBA8, as COLOR_0 holds it) in the season.
    uint8_t seasonChannel(uint32_t packed, int channel, engine::TreeLook look, float hash) const
    {
        const glm::vec3 grown(float(packed & 0xff) / 255.0f, float((packed >> 8) & 0xff) / 255.0f,
                              float((packed >> 16) & 0xff) / 255.0f);
        const glm::vec3 c = engine::leafSeasonColor(grown, look, hash, season_);
        return uint8_t(std::lround(std::clamp(c[channel], 0.0f, 1.0f) * 255.0f));
    }

    // The look's bark texture and normal map (texture indices, -1 each when encoding failed), made once.
    std::pair<int, int> barkTextures(engine::TreeLook look)
    {
        const uint32_t layer = std::min(uint32_t(look), engine::kBarkLookCount - 1);
        auto it = barkTextures_.find(layer);
        if (it != barkTextures_.end())
            return it->second;
        if (barkSampler_ < 0)
            barkSampler_ = writer_.addSampler(TINYGLTF_TEXTURE_WRAP_REPEAT, TINYGLTF_TEXTURE_WRAP_REPEAT);
        const engine::TreeLook barkLook = engine::TreeLook(layer);
        const std::string name = std::string("bark (") + engine::lookTraits(barkLook).name + ")";
        int color = writer_.addPngTexture(name, engine::makeBarkTexture(options_.textureSize, barkLook), barkSampler_);
        int normal = writer_.addPngTexture(name + " normals", engine::makeBarkNormalMap(options_.textureSize, barkLook),
                                           barkSampler_);
        if (color < 0 || normal < 0)
            textureFailed = true;
        return barkTextures_[layer] = {color, normal};
    }

    int barkMaterial(const ExportTemplate& t)
    {
        auto it = barkMaterials_.find(t.species);
        if (it != barkMaterials_.end())
            return it->second;
        tinygltf::Material m;
        m.name = t.species.empty() ? "bark" : "bark (" + t.species + ")";
        m.pbrMetallicRoughness.baseColorFactor = {t.barkColor.x, t.barkColor.y, t.barkColor.z, 1.0};
        m.pbrMetallicRoughness.metallicFactor = 0;
        m.pbrMetallicRoughness.roughnessFactor = 0.9;
        const auto [texture, normal] = barkTextures(t.look);
        if (texture >= 0)
            m.pbrMetallicRoughness.baseColorTexture.index = texture;
        if (normal >= 0)
            m.normalTexture.index = normal;
        int index = addMaterial(std::move(m));
        barkMaterials_.emplace(t.species, index);
        return index;
    }

    // The leaves' material: one for the procedural blade, and one per distinct drawn blade (a sketched
    // tree's leaf shape, its texture made from that profile).
    int leafMaterial(const std::vector<float>& blade, engine::TreeLook look)
    {
        const bool drawn = blade.size() == engine::kLeafBladeStations;
        if (!drawn && leafMaterials_.count(look))
            return leafMaterials_[look];
        if (drawn) {
            auto it = drawnLeafMaterials_.find(blade);
            if (it != drawnLeafMaterials_.end())
                return it->second;
        }
        if (leafSampler_ < 0)
            leafSampler_ = writer_.addSampler(TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE, TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE);
        int sampler = leafSampler_;
        const std::string suffix = drawn ? " (drawn " + std::to_string(drawnLeafMaterials_.size() + 1) + ")"
                                         : std::string(" (") + engine::lookTraits(look).name + ")";
        int texture = writer_.addPngTexture("leaf" + suffix,
                                            engine::makeLeafTexture(options_.textureSize,
                                                                    drawn ? std::span<const float>(blade) : std::span<const float>(),
                                                                    look),
                                            sampler);
        if (texture < 0)
            textureFailed = true;
        // COLOR_0 carries each leaf's colour; glTF multiplies it with the base colour and texture.
        tinygltf::Material m;
        m.name = "leaves" + suffix;
        m.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
        if (texture >= 0)
            m.pbrMetallicRoughness.baseColorTexture.index = texture;
        m.pbrMetallicRoughness.metallicFactor = 0;
        m.pbrMetallicRoughness.roughnessFactor = 0.7;
        m.alphaMode = "MASK";
        m.alphaCutoff = 0.5;
        m.doubleSided = true;
        int index = addMaterial(std::move(m));
        if (drawn)
            drawnLeafMaterials_.emplace(blade, index);
        else
            leafMaterials_[look] = index;
        return index;
    }

    const ExportOptions& options_;
    tinygltf::Model& model_;
    ModelWriter writer_;
    std::map<std::string, int> barkMaterials_;
    std::map<engine::TreeLook, int> leafMaterials_;
    int leafSampler_ = -1;
    std::map<std::vector<float>, int> drawnLeafMaterials_;
    std::map<uint32_t, std::pair<int, int>> barkTextures_; // per bark layer: colour, normal map
    int barkSampler_ = -1;
    engine::SeasonState season_;
    std::vector<glm::vec3> positions_, normals_;
    std::vector<glm::vec2> uvs_;
    std::vector<uint8_t> colors_;
    std::vector<uint32_t> indices_, barkIndices_; // leaf cards'; the bark's implied triangles written out
};

ExportResult failed(std::string error)
{
    ExportResult r;
    r.error = std::move(error);
    return r;
}

} // namespace

LeafCard leafCard(const growth::Leaf& leaf)
{
    const glm::vec3 axisX = rotate(leaf.orientation, {1, 0, 0});
    const glm::vec3 axisY = rotate(leaf.orientation, {0, 1, 0});
    const glm::vec3 axisZ = rotate(leaf.orientation, {0, 0, 1});
    const float half = 0.5f * leaf.size;
    LeafCard card;
    card.corners[0] = leaf.position - half * axisX;
    card.corners[1] = leaf.position + half * axisX;
    card.corners[2] = leaf.position + half * axisX + leaf.size * axisY;
    card.corners[3] = leaf.position - half * axisX + leaf.size * axisY;
    card.normal = glm::normalize(axisZ);
    return card;
}


ExportResult buildGltf(const ExportInput& input, const ExportOptions& options)
{
    if (input.trees.empty())
        return failed("nothing to export: the scene has no trees");
    if (options.textureSize < 16 || options.textureSize > 4096)
        return failed("texture size " + std::to_string(options.textureSize) + " is not in [16, 4096]");
    for (size_t i = 0; i < input.templates.size(); ++i)
        if (!input.templates[i].tree)
            return failed("template " + std::to_string(i) + " has no grown tree");
    for (const ExportPlacement& tree : input.trees)
        if (tree.templateIndex >= input.templates.size())
            return failed("tree " + std::to_string(tree.id) + " refers to a missing template");

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = options.generator;
    ForestWriter forest(options, model, input.season);

    const size_t total = input.templates.size() + input.trees.size();
    size_t done = 0;
    auto progress = [&](size_t step) {
        done += step;
        if (options.progress)
            options.progress(done, total);
    };

    // Only templates some tree uses are written.
    std::vector<std::vector<const ExportPlacement*>> users(input.templates.size());
    for (const ExportPlacement& tree : input.trees)
        users[tree.templateIndex].push_back(&tree);
    std::vector<TemplateMeshes> meshes(input.templates.size());
    for (size_t k = 0; k < input.templates.size(); ++k) {
        if (!users[k].empty())
            meshes[k] = forest.addTemplate(input.templates[k]);
        if (forest.bufferSize() > kMaxBufferBytes)
            return failed("the export is larger than a glTF file can hold (4 GiB)");
        progress(1);
    }
    if (forest.textureFailed)
        return failed("cannot encode a texture as PNG");

    tinygltf::Scene gltfScene;
    gltfScene.name = "sylva";
    // Roots in tree order; a template's instanced group sits where its first tree would.
    std::vector<bool> grouped(input.templates.size(), false);
    for (const ExportPlacement& tree : input.trees) {
        const size_t k = tree.templateIndex;
        if (meshes[k].bark < 0 && meshes[k].leaves < 0) {
            progress(1); // nothing to draw (a sketched tree without branches): a node would be empty
            continue;
        }
        forest.stats.trees++;
        forest.stats.sceneTriangles += meshes[k].triangles;
        if (options.instancing && users[k].size() > 1) {
            if (!grouped[k]) {
                grouped[k] = true;
                gltfScene.nodes.push_back(forest.addInstancedGroup(input.templates[k], users[k], meshes[k]));
                forest.stats.instancedGroups++;
            }
        } else {
            gltfScene.nodes.push_back(forest.addPlainTree(tree, meshes[k]));
        }
        progress(1);
    }
    if (input.terrain && !input.terrain->indices.empty())
        gltfScene.nodes.push_back(forest.addTerrain(*input.terrain));
    if (forest.bufferSize() > kMaxBufferBytes)
        return failed("the export is larger than a glTF file can hold (4 GiB)");
    model.scenes.push_back(std::move(gltfScene));
    model.defaultScene = 0;
    if (forest.usedInstancing)
        model.extensionsUsed.push_back(kInstancingExtension);

    ExportResult result;
    result.stats = forest.stats;
    result.stats.meshes = model.meshes.size();
    result.stats.nodes = model.nodes.size();

    tinygltf::TinyGLTF gltf;
    if (options.format == GltfFormat::Text) {
        std::ostringstream stream;
        if (!gltf.WriteGltfSceneToStream(&model, stream, true, false) || !stream)
            return failed("tinygltf could not serialize the model");
        model = {};
        std::string text = std::move(stream).str();
        result.bytes.assign(text.begin(), text.end());
        result.ok = true;
        return result;
    }

    // A GLB is assembled here rather than by tinygltf, which copies the binary chunk three times on its
    // way out (a forest's buffer is hundreds of MB, and fresh pages cost more than the copy itself):
    // tinygltf writes the JSON of a model whose buffer is empty, the buffer entry gets its real
    // length, and the chunks are laid out once, in the final byte vector.
    std::vector<unsigned char> bin;
    bin.swap(model.buffers[0].data);
    std::ostringstream stream;
    if (!gltf.WriteGltfSceneToStream(&model, stream, false, false) || !stream)
        return failed("tinygltf could not serialize the model");
    model = {};
    nlohmann::json document = nlohmann::json::parse(std::move(stream).str(), nullptr, false);
    if (document.is_discarded() || !document.contains("buffers") || document["buffers"].size() != 1)
        return failed("tinygltf wrote unexpected JSON");
    document["buffers"][0] = nlohmann::json{{"byteLength", bin.size()}};
    std::string json = document.dump();
    json.resize((json.size() + 3) & ~size_t(3), ' ');
    const size_t binChunk = (bin.size() + 3) & ~size_t(3);
    const size_t fileSize = 12 + 8 + json.size() + 8 + binChunk;
    if (fileSize > size_t(UINT32_MAX))
        return failed("the export is larger than a GLB file can hold (4 GiB)");

    std::vector<uint8_t>& out = result.bytes;
    out.reserve(fileSize);
    auto put32 = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i)
            out.push_back(uint8_t(v >> (8 * i)));
    };
    put32(0x46546c67); // "glTF"
    put32(2);
    put32(uint32_t(fileSize));
    put32(uint32_t(json.size()));
    put32(0x4e4f534a); // "JSON"
    out.insert(out.end(), json.begin(), json.end());
    put32(uint32_t(binChunk));
    put32(0x004e4942); // "BIN\0"
    out.insert(out.end(), bin.begin(), bin.end());
    out.resize(fileSize, 0);
    result.ok = true;
    return result;
}

} // namespace sylva
