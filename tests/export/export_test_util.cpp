#include "export_test_util.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstring>
#include <cmath>
#include <map>
#include <set>

namespace export_test {

std::unique_ptr<Grown> growScene(const std::filesystem::path& path, int64_t treeId)
{
    auto grown = std::make_unique<Grown>();
    std::vector<std::string> errors;
    bool ok = sylva::growScene(path.string(), {.onlyTree = treeId, .tile = {}, .progress = false, .onProgress = {}}, *grown, errors);
    EXPECT_TRUE(ok) << path << (errors.empty() ? "" : ": " + errors[0]);
    grown->terrain = sylva::makeTerrainMesh(grown->scene);
    return grown;
}

bool loadModel(const std::vector<uint8_t>& bytes, sylva::GltfFormat format, tinygltf::Model& model)
{
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    bool ok = format == sylva::GltfFormat::Binary
                  ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(), unsigned(bytes.size()))
                  : loader.LoadASCIIFromString(&model, &error, &warning, reinterpret_cast<const char*>(bytes.data()),
                                               unsigned(bytes.size()), "");
    EXPECT_TRUE(ok) << error;
    EXPECT_EQ(warning, "");
    return ok;
}

Exported exportGrown(const Grown& grown, const sylva::ExportOptions& options, bool terrain)
{
    Exported out;
    sylva::ExportInput input =
        sylva::makeExportInput(grown, terrain ? &grown.terrain : nullptr);
    out.result = sylva::buildGltf(input, options);
    EXPECT_TRUE(out.result.ok) << out.result.error;
    if (out.result.ok)
        loadModel(out.result.bytes, options.format, out.model);
    return out;
}

namespace {

const tinygltf::Mesh* findMesh(const tinygltf::Model& model, const std::string& name, int* index = nullptr)
{
    for (size_t i = 0; i < model.meshes.size(); ++i)
        if (model.meshes[i].name == name) {
            if (index)
                *index = int(i);
            return &model.meshes[i];
        }
    return nullptr;
}

std::vector<sylva::ExportTemplate> templatesOf(const Grown& grown)
{
    return sylva::makeExportInput(grown, nullptr).templates;
}

// A leaf's colour as the exporter writes it in summer (the scenes here have no season): the per-leaf
// variation the renderer draws (engine::leafSeasonColor), alpha as grown.
uint32_t summerColor(const growth::LeafInstance& leaf)
{
    const glm::vec3 grown(float(leaf.color & 0xff) / 255.0f, float((leaf.color >> 8) & 0xff) / 255.0f,
                          float((leaf.color >> 16) & 0xff) / 255.0f);
    engine::LeafWords words;
    std::memcpy(words.data(), &leaf, sizeof(words)); // the stored words, as the shader hashes them
    const glm::vec3 c = engine::leafSeasonColor(grown, engine::TreeLook::Broadleaf, engine::leafHash(words),
                                                engine::seasonState(1.0f));
    uint32_t packed = 0xff000000u; // opaque: the grown colour's high byte is a variation value
    for (int channel = 0; channel < 3; ++channel)
        packed |= uint32_t(std::lround(std::clamp(c[channel], 0.0f, 1.0f) * 255.0f)) << (8 * channel);
    return packed;
}

// The bark's triangle list without a sketched tree's predicted branches (the last tubes), as exported.
std::vector<uint32_t> ordinaryBarkIndices(const growth::TreeResult& tree)
{
    const std::span<const growth::BarkTube> tubes(tree.bark.tubes.data(), tree.bark.tubes.size() - tree.predictedTubes);
    std::vector<uint32_t> out(3 * growth::triangleCount(tubes));
    growth::writeBarkIndices(tubes, out.data());
    return out;
}

std::vector<glm::vec3> leafCorners(const growth::TreeResult& tree)
{
    std::vector<glm::vec3> corners;
    for (const growth::LeafInstance& leaf : tree.leaves) {
        sylva::LeafCard card = sylva::leafCard(growth::unpackLeaf(leaf, tree.leafBox));
        corners.insert(corners.end(), card.corners, card.corners + 4);
    }
    return corners;
}

std::vector<uint32_t> leafIndices(size_t leaves)
{
    std::vector<uint32_t> indices;
    for (uint32_t q = 0; q < leaves; ++q)
        indices.insert(indices.end(), {4 * q, 4 * q + 1, 4 * q + 2, 4 * q, 4 * q + 2, 4 * q + 3});
    return indices;
}

template <class T>
uint64_t hashVector(const std::vector<T>& v, uint64_t seed)
{
    return growth::hashBytes(v.data(), v.size() * sizeof(T), seed);
}

// Accessor min/max must equal the data's extremes, and a finite box.
void checkBounds(const tinygltf::Model& model, int accessor, const std::vector<glm::vec3>& data, const std::string& what)
{
    const tinygltf::Accessor& a = model.accessors[size_t(accessor)];
    ASSERT_EQ(a.minValues.size(), 3u) << what;
    ASSERT_EQ(a.maxValues.size(), 3u) << what;
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : data) {
        ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) << what;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(float(a.minValues[size_t(c)]), lo[c]) << what << " min " << c;
        EXPECT_EQ(float(a.maxValues[size_t(c)]), hi[c]) << what << " max " << c;
    }
}

void checkTriangles(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices, const std::string& what)
{
    ASSERT_EQ(indices.size() % 3, 0u) << what;
    size_t degenerate = 0, outOfRange = 0;
    for (size_t t = 0; t < indices.size(); t += 3) {
        uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
        if (a >= positions.size() || b >= positions.size() || c >= positions.size()) {
            outOfRange++;
            continue;
        }
        if (a == b || b == c || a == c || positions[a] == positions[b] || positions[b] == positions[c] ||
            positions[a] == positions[c])
            degenerate++;
    }
    EXPECT_EQ(outOfRange, 0u) << what;
    EXPECT_EQ(degenerate, 0u) << what;
}

void checkUnitNormals(const std::vector<glm::vec3>& normals, const std::string& what)
{
    size_t bad = 0;
    for (const glm::vec3& n : normals)
        if (!(std::abs(glm::length(n) - 1.0f) < 1e-5f))
            bad++;
    EXPECT_EQ(bad, 0u) << what << ": normals that are not unit";
}

// The checks every exported primitive passes: unit normals, accessor bounds, valid triangles.
void checkPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& p, const std::vector<glm::vec3>& positions,
                    const std::vector<glm::vec3>& normals, const std::vector<uint32_t>& indices, const std::string& what)
{
    checkUnitNormals(normals, what);
    checkBounds(model, p.attributes.at("POSITION"), positions, what);
    checkTriangles(positions, indices, what);
}

// What the exported primitives add up to, and the box around one tree's.
struct Tally {
    size_t vertices = 0, triangles = 0;
    glm::vec3 lo{INFINITY}, hi{-INFINITY};

    void add(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices)
    {
        vertices += positions.size();
        triangles += indices.size() / 3;
        for (const glm::vec3& q : positions) {
            lo = glm::min(lo, q);
            hi = glm::max(hi, q);
        }
    }
};

// A node's local transform applied to the origin and its rotation/scale, for plain tree nodes.
void checkPlainNode(const tinygltf::Node& node, const sylva::ExportPlacement& tree)
{
    ASSERT_EQ(node.translation.size(), 3u) << node.name;
    EXPECT_EQ(node.translation[0], tree.position.x) << node.name;
    EXPECT_EQ(node.translation[1], tree.position.y) << node.name;
    EXPECT_EQ(node.translation[2], tree.position.z) << node.name;
    if (tree.rotation != 0) {
        ASSERT_EQ(node.rotation.size(), 4u) << node.name;
        double length = std::sqrt(node.rotation[0] * node.rotation[0] + node.rotation[1] * node.rotation[1] +
                                  node.rotation[2] * node.rotation[2] + node.rotation[3] * node.rotation[3]);
        EXPECT_NEAR(length, 1.0, 1e-12) << node.name;
        EXPECT_EQ(node.rotation[0], 0.0);
        EXPECT_EQ(node.rotation[2], 0.0);
        EXPECT_NEAR(2 * std::atan2(node.rotation[1], node.rotation[3]), double(tree.rotation), 1e-6) << node.name;
    } else {
        EXPECT_TRUE(node.rotation.empty()) << node.name;
    }
    if (tree.scale != 1) {
        ASSERT_EQ(node.scale.size(), 3u) << node.name;
        EXPECT_EQ(float(node.scale[0]), tree.scale);
    }
}

} // namespace

uint64_t expectedGeometryHash(const Grown& grown, bool leaves)
{
    uint64_t h = 0x5917a;
    for (const growth::TreeResult& tree : grown.results) {
        // Without a sketched tree's predicted branches (the bark's tail), which export leaves out.
        std::vector<glm::vec3> positions;
        for (size_t i = 0; i < tree.bark.vertices.size() - tree.predictedVertices; ++i)
            positions.push_back(tree.bark.position(i));
        h = hashVector(positions, h);
        h = hashVector(ordinaryBarkIndices(tree), h);
        if (leaves) {
            h = hashVector(leafCorners(tree), h);
            h = hashVector(leafIndices(tree.leaves.size()), h);
        }
    }
    return h;
}

uint64_t fileGeometryHash(const Grown& grown, const tinygltf::Model& model, bool leaves)
{
    uint64_t h = 0x5917a;
    std::vector<sylva::ExportTemplate> templates = templatesOf(grown);
    for (const sylva::ExportTemplate& t : templates) {
        for (const char* part : {" bark", " leaves"}) {
            if (!leaves && std::string(part) == " leaves")
                continue;
            const tinygltf::Mesh* mesh = findMesh(model, t.name + part);
            std::vector<glm::vec3> positions;
            std::vector<uint32_t> indices;
            if (mesh && mesh->primitives.size() == 1) {
                positions = readAccessor<glm::vec3>(model, mesh->primitives[0].attributes.at("POSITION"));
                indices = readAccessor<uint32_t>(model, mesh->primitives[0].indices);
            }
            h = hashVector(positions, h);
            h = hashVector(indices, h);
        }
    }
    return h;
}

void checkExport(const Grown& grown, const sylva::ExportOptions& options, const Exported& exported, bool terrain)
{
    const tinygltf::Model& model = exported.model;
    const sylva::ExportStats& stats = exported.result.stats;
    ASSERT_EQ(model.asset.version, "2.0");
    ASSERT_EQ(model.scenes.size(), 1u);
    EXPECT_EQ(stats.meshes, model.meshes.size());
    EXPECT_EQ(stats.nodes, model.nodes.size());
    EXPECT_EQ(stats.trees, grown.trees.size());
    EXPECT_TRUE(model.extensionsRequired.empty());

    // Meshes: each template once, equal to the grown data.
    std::vector<sylva::ExportTemplate> templates = templatesOf(grown);
    ASSERT_EQ(templates.size(), grown.results.size());
    Tally tally;
    size_t expectedVertices = 0, expectedTriangles = 0, expectedMeshes = 0;
    std::set<std::string> names;
    for (size_t k = 0; k < templates.size(); ++k) {
        const growth::TreeResult& tree = grown.results[k];
        const std::string& name = templates[k].name;
        EXPECT_TRUE(names.insert(name).second) << "two templates named " << name;
        growth::TreeStats treeStats = growth::statsOf(tree);
        // A sketched tree's predicted branches (the bark's tail) are not exported.
        const size_t barkVertices = tree.bark.vertices.size() - tree.predictedVertices;
        const std::vector<uint32_t> barkIndices = ordinaryBarkIndices(tree);
        expectedVertices += (options.leaves ? treeStats.vertices : tree.bark.vertices.size()) - tree.predictedVertices;
        expectedTriangles += (options.leaves ? treeStats.triangles : tree.bark.triangleCount()) -
                             (tree.bark.triangleCount() - barkIndices.size() / 3);

        const tinygltf::Mesh* bark = findMesh(model, name + " bark");
        ASSERT_EQ(bark != nullptr, !barkIndices.empty()) << name;
        tally.lo = glm::vec3(INFINITY);
        tally.hi = glm::vec3(-INFINITY);
        if (bark) {
            expectedMeshes++;
            ASSERT_EQ(bark->primitives.size(), 1u);
            const tinygltf::Primitive& p = bark->primitives[0];
            EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
            auto positions = readAccessor<glm::vec3>(model, p.attributes.at("POSITION"));
            auto normals = readAccessor<glm::vec3>(model, p.attributes.at("NORMAL"));
            auto uvs = readAccessor<glm::vec2>(model, p.attributes.at("TEXCOORD_0"));
            auto indices = readAccessor<uint32_t>(model, p.indices);
            EXPECT_EQ(model.accessors[size_t(p.indices)].componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
            ASSERT_EQ(positions.size(), barkVertices) << name;
            ASSERT_EQ(normals.size(), positions.size());
            ASSERT_EQ(uvs.size(), positions.size());
            size_t mismatched = 0, badNormals = 0;
            for (size_t i = 0; i < positions.size(); ++i) {
                if (positions[i] != tree.bark.position(i) || uvs[i] != tree.bark.uv(i))
                    mismatched++;
                if (glm::dot(normals[i], tree.bark.normal(i)) < 0.9999f)
                    badNormals++;
            }
            EXPECT_EQ(mismatched, 0u) << name;
            EXPECT_EQ(badNormals, 0u) << name;
            EXPECT_EQ(indices, barkIndices) << name;
            checkPrimitive(model, p, positions, normals, indices, name + " bark");
            tally.add(positions, indices);
            const tinygltf::Material& m = model.materials[size_t(p.material)];
            EXPECT_EQ(m.name.rfind("bark", 0), 0u) << m.name;
            EXPECT_EQ(m.alphaMode, "OPAQUE");
            EXPECT_GE(m.pbrMetallicRoughness.baseColorTexture.index, 0);
            EXPECT_EQ(float(m.pbrMetallicRoughness.baseColorFactor[0]), templates[k].barkColor.x);
        }

        const tinygltf::Mesh* leaves = findMesh(model, name + " leaves");
        ASSERT_EQ(leaves != nullptr, options.leaves && !tree.leaves.empty()) << name;
        if (leaves) {
            expectedMeshes++;
            ASSERT_EQ(leaves->primitives.size(), 1u);
            const tinygltf::Primitive& p = leaves->primitives[0];
            auto positions = readAccessor<glm::vec3>(model, p.attributes.at("POSITION"));
            auto normals = readAccessor<glm::vec3>(model, p.attributes.at("NORMAL"));
            auto uvs = readAccessor<glm::vec2>(model, p.attributes.at("TEXCOORD_0"));
            auto colors = readAccessor<uint32_t>(model, p.attributes.at("COLOR_0"));
            auto indices = readAccessor<uint32_t>(model, p.indices);
            EXPECT_TRUE(model.accessors[size_t(p.attributes.at("COLOR_0"))].normalized);
            ASSERT_EQ(positions.size(), 4 * tree.leaves.size()) << name;
            EXPECT_EQ(positions, leafCorners(tree)) << name;
            EXPECT_EQ(indices, leafIndices(tree.leaves.size())) << name;
            ASSERT_EQ(colors.size(), positions.size());
            ASSERT_EQ(uvs.size(), positions.size());
            size_t badColors = 0, badUvs = 0;
            for (size_t i = 0; i < colors.size(); ++i) {
                badColors += colors[i] != summerColor(tree.leaves[i / 4]); // little-endian: R in the low byte
                badUvs += uvs[i] != glm::vec2(sylva::kLeafCardUv[i % 4][0], sylva::kLeafCardUv[i % 4][1]);
            }
            EXPECT_EQ(badColors, 0u) << name;
            EXPECT_EQ(badUvs, 0u) << name;
            checkPrimitive(model, p, positions, normals, indices, name + " leaves");
            tally.add(positions, indices);
            const tinygltf::Material& m = model.materials[size_t(p.material)];
            // A drawn leaf shape (a sketched tree's) has its own material and texture.
            if (tree.leafBlade.empty())
                EXPECT_EQ(m.name.rfind("leaves (", 0), 0u) << m.name; // "leaves (broadleaf)": per look
            else
                EXPECT_EQ(m.name.rfind("leaves (drawn ", 0), 0u) << m.name;
            EXPECT_EQ(m.alphaMode, "MASK");
            EXPECT_EQ(m.alphaCutoff, 0.5);
            EXPECT_TRUE(m.doubleSided);
            EXPECT_GE(m.pbrMetallicRoughness.baseColorTexture.index, 0);
        }
        // The file's geometry lies inside the tree's bounds. TreeResult pads each leaf's stalk point by
        // its size, but a card corner lies up to size * sqrt(1.25) from it (half the width across, the
        // full length along), so the growth bounds can fall short by 0.118 * size.
        if (tally.lo.x <= tally.hi.x) {
            float slack = 1e-5f;
            for (const growth::LeafInstance& leaf : tree.leaves)
                slack = std::max(slack, (std::sqrt(1.25f) - 1.0f) * leaf.size + 1e-5f);
            for (int c = 0; c < 3; ++c) {
                EXPECT_GE(tally.lo[c], tree.boundsMin[c] - slack) << name;
                EXPECT_LE(tally.hi[c], tree.boundsMax[c] + slack) << name;
            }
        }
    }
    EXPECT_EQ(tally.vertices, expectedVertices);
    EXPECT_EQ(tally.triangles, expectedTriangles);
    EXPECT_EQ(fileGeometryHash(grown, model, options.leaves), expectedGeometryHash(grown, options.leaves));

    // Terrain.
    const tinygltf::Mesh* terrainMesh = findMesh(model, "terrain");
    ASSERT_EQ(terrainMesh != nullptr, terrain);
    if (terrainMesh) {
        expectedMeshes++;
        const tinygltf::Primitive& p = terrainMesh->primitives[0];
        auto positions = readAccessor<glm::vec3>(model, p.attributes.at("POSITION"));
        auto normals = readAccessor<glm::vec3>(model, p.attributes.at("NORMAL"));
        auto indices = readAccessor<uint32_t>(model, p.indices);
        EXPECT_EQ(positions, grown.terrain.positions);
        EXPECT_EQ(indices, grown.terrain.indices);
        checkPrimitive(model, p, positions, normals, indices, "terrain");
        tally.add(positions, indices);
    }
    EXPECT_EQ(model.meshes.size(), expectedMeshes);
    EXPECT_EQ(stats.vertices, tally.vertices);
    EXPECT_EQ(stats.triangles, tally.triangles);

    // Placements: every tree exactly once, as a plain node or one instance.
    sylva::ExportInput input = sylva::makeExportInput(grown, nullptr);
    std::map<uint32_t, const sylva::ExportPlacement*> byId;
    std::map<size_t, size_t> usersOfTemplate;
    for (const sylva::ExportPlacement& t : input.trees) {
        byId[t.id] = &t;
        usersOfTemplate[t.templateIndex]++;
    }
    std::multiset<uint32_t> placed;
    bool anyInstancing = false;
    for (int root : model.scenes[0].nodes) {
        const tinygltf::Node& node = model.nodes[size_t(root)];
        if (node.name == "terrain")
            continue;
        ASSERT_FALSE(node.children.empty()) << node.name;
        const tinygltf::Node& firstPart = model.nodes[size_t(node.children[0])];
        auto ext = firstPart.extensions.find("EXT_mesh_gpu_instancing");
        if (ext == firstPart.extensions.end()) {
            // "tree <id> (<species>)"
            ASSERT_EQ(node.name.rfind("tree ", 0), 0u) << node.name;
            uint32_t id = uint32_t(std::stoul(node.name.substr(5)));
            ASSERT_TRUE(byId.count(id)) << node.name;
            const sylva::ExportPlacement& tree = *byId[id];
            std::string expectedName = "tree " + std::to_string(id) + (tree.species.empty() ? "" : " (" + tree.species + ")");
            EXPECT_EQ(node.name, expectedName);
            checkPlainNode(node, tree);
            if (options.instancing) {
                EXPECT_EQ(usersOfTemplate[tree.templateIndex], 1u) << node.name << ": a repeated mesh not instanced";
            }
            for (int child : node.children) {
                const tinygltf::Node& part = model.nodes[size_t(child)];
                EXPECT_TRUE(part.name == "bark" || part.name == "leaves") << part.name;
                EXPECT_TRUE(part.extensions.empty());
                const std::string& meshName = model.meshes[size_t(part.mesh)].name;
                EXPECT_EQ(meshName, input.templates[tree.templateIndex].name + " " + part.name);
            }
            placed.insert(id);
            continue;
        }
        anyInstancing = true;
        EXPECT_TRUE(options.instancing) << node.name;
        EXPECT_TRUE(node.translation.empty() && node.rotation.empty() && node.scale.empty() && node.matrix.empty());
        ASSERT_TRUE(node.extras.Has("trees")) << node.name;
        const tinygltf::Value& ids = node.extras.Get("trees");
        ASSERT_TRUE(ids.IsArray());
        std::vector<const sylva::ExportPlacement*> members;
        for (size_t i = 0; i < ids.ArrayLen(); ++i) {
            uint32_t id = uint32_t(ids.Get(int(i)).GetNumberAsInt());
            ASSERT_TRUE(byId.count(id)) << node.name;
            members.push_back(byId[id]);
            placed.insert(id);
        }
        ASSERT_GE(members.size(), 2u) << node.name;
        const size_t k = members[0]->templateIndex;
        EXPECT_EQ(node.name, input.templates[k].name + " (" + std::to_string(members.size()) + " trees)");
        EXPECT_EQ(usersOfTemplate[k], members.size());
        for (int child : node.children) {
            const tinygltf::Node& part = model.nodes[size_t(child)];
            EXPECT_TRUE(part.name == "bark" || part.name == "leaves") << part.name;
            EXPECT_EQ(model.meshes[size_t(part.mesh)].name, input.templates[k].name + " " + part.name);
            auto e = part.extensions.find("EXT_mesh_gpu_instancing");
            ASSERT_NE(e, part.extensions.end()) << node.name << " " << part.name;
            const tinygltf::Value& attributes = e->second.Get("attributes");
            ASSERT_TRUE(attributes.IsObject());
            int translation = attributes.Get("TRANSLATION").GetNumberAsInt();
            int rotation = attributes.Get("ROTATION").GetNumberAsInt();
            int scale = attributes.Get("SCALE").GetNumberAsInt();
            for (int a : {translation, rotation, scale}) {
                ASSERT_GE(a, 0);
                ASSERT_LT(size_t(a), model.accessors.size());
                EXPECT_EQ(model.accessors[size_t(a)].componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
                EXPECT_EQ(model.accessors[size_t(a)].count, members.size()) << "instancing counts differ";
            }
            EXPECT_EQ(model.accessors[size_t(translation)].type, TINYGLTF_TYPE_VEC3);
            EXPECT_EQ(model.accessors[size_t(rotation)].type, TINYGLTF_TYPE_VEC4);
            EXPECT_EQ(model.accessors[size_t(scale)].type, TINYGLTF_TYPE_VEC3);
            auto t = readAccessor<glm::vec3>(model, translation);
            auto r = readAccessor<glm::vec4>(model, rotation);
            auto s = readAccessor<glm::vec3>(model, scale);
            ASSERT_EQ(t.size(), members.size());
            ASSERT_EQ(r.size(), members.size());
            ASSERT_EQ(s.size(), members.size());
            for (size_t i = 0; i < members.size(); ++i) {
                const sylva::ExportPlacement& m = *members[i];
                for (int c = 0; c < 3; ++c)
                    EXPECT_TRUE(std::isfinite(t[i][c]) && std::isfinite(s[i][c]));
                for (int c = 0; c < 4; ++c)
                    EXPECT_TRUE(std::isfinite(r[i][c]));
                EXPECT_NEAR(glm::length(r[i]), 1.0f, 1e-6f) << "quaternion " << i << " is not unit";
                EXPECT_EQ(t[i], glm::vec3(m.position)) << m.id;
                EXPECT_NEAR(2 * std::atan2(r[i].y, r[i].w), m.rotation, 1e-5f) << m.id;
                EXPECT_EQ(r[i].x, 0.0f);
                EXPECT_EQ(r[i].z, 0.0f);
                EXPECT_EQ(s[i], glm::vec3(m.scale)) << m.id;
                EXPECT_GT(s[i].x, 0.0f);
            }
        }
    }
    EXPECT_EQ(placed.size(), grown.trees.size());
    for (const scene::ExpandedTree& t : grown.trees)
        EXPECT_EQ(placed.count(t.id), 1u) << "tree " << t.id;
    bool declared = std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), "EXT_mesh_gpu_instancing") !=
                    model.extensionsUsed.end();
    EXPECT_EQ(declared, anyInstancing);
    EXPECT_EQ(stats.instancedGroups > 0, anyInstancing);

    // Textures: PNG in buffer views, never URIs.
    for (const tinygltf::Image& image : model.images) {
        EXPECT_TRUE(image.uri.empty()) << image.name;
        EXPECT_EQ(image.mimeType, "image/png") << image.name;
        EXPECT_GE(image.bufferView, 0) << image.name;
        EXPECT_GT(image.width, 0) << image.name << " did not decode";
    }
    // A bark texture and its normal map per bark look, a leaf texture per look and per drawn blade.
    std::set<uint32_t> barkLooks, leafLooks;
    std::set<std::vector<float>> drawnBlades;
    for (size_t k = 0; k < grown.results.size(); ++k) {
        const growth::TreeResult& tree = grown.results[k];
        if (!tree.bark.tubes.empty())
            barkLooks.insert(std::min(uint32_t(templates[k].look), engine::kBarkLookCount - 1));
        if (!tree.leaves.empty() && tree.leafBlade.empty())
            leafLooks.insert(uint32_t(templates[k].look));
        else if (!tree.leaves.empty())
            drawnBlades.insert(tree.leafBlade);
    }
    EXPECT_EQ(model.images.size(),
              2 * barkLooks.size() + (options.leaves ? leafLooks.size() + drawnBlades.size() : size_t(0)));
    for (const tinygltf::Material& m : model.materials) {
        if (m.name.rfind("bark", 0) == 0) {
            EXPECT_GE(m.normalTexture.index, 0) << m.name << " has no normal map";
        }
    }
}

} // namespace export_test
