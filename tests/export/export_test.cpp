// glTF export in memory: the shipped paper scenes and a small forest, read back with tinygltf and
// compared with the grown trees.
#include "export_test_util.h"

#include "growth/scene/terrain.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace export_test {
namespace {

std::vector<std::filesystem::path> paperScenes()
{
    std::vector<std::filesystem::path> scenes;
    for (const auto& entry : std::filesystem::directory_iterator(sourceDir() / "scenes/paper"))
        if (entry.path().extension() == ".json")
            scenes.push_back(entry.path());
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

TEST(LeafCard, IdentityOrientationSpansTheCardFrame)
{
    growth::Leaf leaf{{1, 2, 3}, 0.5f, {0, 0, 0, 1}, 0xff00ff00u};
    sylva::LeafCard card = sylva::leafCard(leaf);
    EXPECT_EQ(card.corners[0], glm::vec3(0.75f, 2, 3));
    EXPECT_EQ(card.corners[1], glm::vec3(1.25f, 2, 3));
    EXPECT_EQ(card.corners[2], glm::vec3(1.25f, 2.5f, 3));
    EXPECT_EQ(card.corners[3], glm::vec3(0.75f, 2.5f, 3));
    EXPECT_EQ(card.normal, glm::vec3(0, 0, 1));
}

TEST(LeafCard, RotatedCardKeepsItsShapeAndFacesItsNormal)
{
    // 90 degrees about +X: the card's +Y (stalk to tip) becomes +Z, its normal -Y.
    const float h = std::sqrt(0.5f);
    growth::Leaf leaf{{0, 0, 0}, 2.0f, {h, 0, 0, h}, 0xffffffffu};
    sylva::LeafCard card = sylva::leafCard(leaf);
    EXPECT_NEAR(glm::distance(card.corners[0], card.corners[1]), 2.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(card.corners[1], card.corners[2]), 2.0f, 1e-6f);
    EXPECT_NEAR(card.corners[2].z, 2.0f, 1e-6f);
    EXPECT_NEAR(card.normal.y, -1.0f, 1e-6f);
    // Counter-clockwise seen from the normal's side.
    glm::vec3 faceNormal = glm::cross(card.corners[1] - card.corners[0], card.corners[2] - card.corners[0]);
    EXPECT_GT(glm::dot(faceNormal, card.normal), 0.0f);
}

TEST(TerrainMesh, GridCountsWindingAndNormals)
{
    scene::Scene s;
    s.terrain.size = {10, 6};
    s.terrain.height = 2;
    s.terrain.featureSize = 5;
    sylva::TerrainMesh mesh = sylva::makeTerrainMesh(s, {.cellSize = 0.5f, .maxCells = 512, .region = {}});
    EXPECT_EQ(mesh.cellsX, 20);
    EXPECT_EQ(mesh.cellsZ, 12);
    ASSERT_EQ(mesh.positions.size(), 21u * 13u);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    EXPECT_EQ(mesh.triangleCount(), 20u * 12u * 2u);
    EXPECT_EQ(mesh.positions.front().x, -5.0f);
    EXPECT_EQ(mesh.positions.front().z, -3.0f);
    EXPECT_EQ(mesh.positions.back().x, 5.0f);
    EXPECT_EQ(mesh.positions.back().z, 3.0f);
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                  c = mesh.positions[mesh.indices[t + 2]];
        ASSERT_GT(glm::cross(b - a, c - a).y, 0.0f) << "triangle " << t / 3 << " faces down";
    }
    for (const glm::vec3& n : mesh.normals) {
        ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
        ASSERT_GT(n.y, 0.0f);
    }
}

TEST(TerrainMesh, HugeTerrainIsCappedAndFlatTerrainIsFlat)
{
    scene::Scene s;
    s.terrain.size = {100000, 50};
    sylva::TerrainMesh mesh = sylva::makeTerrainMesh(s, {.cellSize = 1.0f, .maxCells = 64, .region = {}});
    EXPECT_EQ(mesh.cellsX, 64);
    EXPECT_EQ(mesh.cellsZ, 50);
    for (const glm::vec3& p : mesh.positions)
        ASSERT_EQ(p.y, 0.0f);
    for (const glm::vec3& n : mesh.normals)
        ASSERT_EQ(n, glm::vec3(0, 1, 0));
}

class PaperScene : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(PaperScene, GlbMatchesTheGrownTrees)
{
    auto grown = growScene(GetParam());
    ASSERT_FALSE(grown->trees.empty());
    sylva::ExportOptions options;
    Exported exported = exportGrown(*grown, options);
    ASSERT_TRUE(exported.result.ok);
    checkExport(*grown, options, exported, false);
}

TEST_P(PaperScene, GltfTextWithTerrainMatchesTheGrownTrees)
{
    auto grown = growScene(GetParam());
    sylva::ExportOptions options;
    options.format = sylva::GltfFormat::Text;
    Exported exported = exportGrown(*grown, options, true);
    ASSERT_TRUE(exported.result.ok);
    checkExport(*grown, options, exported, true);
    // Textures live in buffer views: the only data URI is the buffer's own.
    std::string text(exported.result.bytes.begin(), exported.result.bytes.end());
    EXPECT_EQ(text.find("data:image"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Shipped, PaperScene, ::testing::ValuesIn(paperScenes()),
                         [](const ::testing::TestParamInfo<std::filesystem::path>& p) { return p.param.stem().string(); });

TEST(PaperScenes, AllThreeAreExported)
{
    EXPECT_EQ(paperScenes().size(), 3u);
}

// The small forest, grown once for the tests that only export it (growing is the slow part).
class SmallForest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { grown_ = growScene(smallForest()); }
    static void TearDownTestSuite() { grown_.reset(); }

    static const Grown& grown() { return *grown_; }

    // The forest exported with `options` (and the terrain when `terrain`), passed through checkExport.
    static Exported checkedExport(const sylva::ExportOptions& options, bool terrain = false)
    {
        Exported exported = exportGrown(*grown_, options, terrain);
        if (exported.result.ok)
            checkExport(*grown_, options, exported, terrain);
        return exported;
    }

private:
    static inline std::unique_ptr<Grown> grown_;
};

TEST_F(SmallForest, RepeatedTemplatesAreInstanced)
{
    ASSERT_GE(grown().trees.size(), 6u);
    // The scene is built so that instancing is exercised: some template is shared.
    ASSERT_LT(grown().results.size(), grown().trees.size());
    Exported exported = checkedExport({});
    ASSERT_TRUE(exported.result.ok);
    EXPECT_GE(exported.result.stats.instancedGroups, 1u);
    size_t sceneTriangles = 0;
    for (size_t k : grown().resultOfTree)
        sceneTriangles += growth::statsOf(grown().results[k]).triangles;
    EXPECT_EQ(exported.result.stats.sceneTriangles, sceneTriangles);
}

TEST_F(SmallForest, NoInstancingWritesPlainNodesSharingMeshes)
{
    Exported exported = checkedExport({.instancing = false, .progress = {}});
    ASSERT_TRUE(exported.result.ok);
    ASSERT_EQ(exported.model.scenes.size(), 1u);
    EXPECT_EQ(exported.result.stats.instancedGroups, 0u);
    EXPECT_TRUE(exported.model.extensionsUsed.empty());
    EXPECT_EQ(exported.model.scenes[0].nodes.size(), grown().trees.size());
    EXPECT_EQ(exported.model.meshes.size(), 2 * grown().results.size());
}

TEST_F(SmallForest, NoLeavesWritesBarkOnly)
{
    Exported exported = checkedExport({.leaves = false, .progress = {}});
    ASSERT_TRUE(exported.result.ok);
    EXPECT_EQ(exported.model.meshes.size(), grown().results.size());
    for (const tinygltf::Material& m : exported.model.materials)
        EXPECT_NE(m.name.rfind("leaves", 0), 0u) << m.name;
}

TEST_F(SmallForest, TerrainAndTreesShareTheGround)
{
    Exported exported = checkedExport({}, true);
    ASSERT_TRUE(exported.result.ok);
    // Trees stand on the terrain: each base is within a cell's height change of the mesh's ground.
    for (const scene::ExpandedTree& t : grown().trees) {
        float ground = scene::terrainHeight(grown().scene, float(t.position.x), float(t.position.z));
        EXPECT_NEAR(t.position.y, ground, 1e-4) << t.id;
    }
}

TEST_F(SmallForest, OneTreeByIdIsAPlainNode)
{
    auto grown = growScene(smallForest(), 12);
    ASSERT_EQ(grown->trees.size(), 1u);
    sylva::ExportOptions options;
    Exported exported = exportGrown(*grown, options);
    ASSERT_TRUE(exported.result.ok);
    EXPECT_EQ(exported.result.stats.instancedGroups, 0u);
    ASSERT_EQ(exported.model.scenes[0].nodes.size(), 1u);
    EXPECT_EQ(exported.model.nodes[size_t(exported.model.scenes[0].nodes[0])].name.rfind("tree 12", 0), 0u);
    checkExport(*grown, options, exported, false);
}

TEST_F(SmallForest, ExportIsDeterministic)
{
    auto a = growScene(smallForest());
    auto b = growScene(smallForest());
    sylva::ExportOptions options;
    sylva::ExportResult first = sylva::buildGltf(
        sylva::makeExportInput(*a, &a->terrain), options);
    sylva::ExportResult second = sylva::buildGltf(
        sylva::makeExportInput(*b, &b->terrain), options);
    ASSERT_TRUE(first.ok && second.ok);
    EXPECT_EQ(first.bytes, second.bytes);
}

TEST(BuildGltf, AnEmptyForestIsAnError)
{
    sylva::ExportInput input;
    sylva::ExportResult result = sylva::buildGltf(input, {});
    EXPECT_FALSE(result.ok);
    EXPECT_TRUE(result.bytes.empty());
    EXPECT_NE(result.error.find("no trees"), std::string::npos) << result.error;
}

TEST(BuildGltf, ABadTemplateReferenceIsAnError)
{
    growth::TreeResult tree;
    sylva::ExportInput input;
    input.templates.push_back({&tree, "t", "", {0.3f, 0.2f, 0.1f}});
    input.trees.push_back({.id = 4, .species = "", .templateIndex = 1});
    sylva::ExportResult result = sylva::buildGltf(input, {});
    EXPECT_FALSE(result.ok);
    EXPECT_NE(result.error.find("tree 4"), std::string::npos) << result.error;
}

// The window's live forest keeps a deleted tree's entry with scale 0, and a sketched tree without
// branches grows an empty result: neither may become a node (a deleted tree in the file, or an empty
// node, which the Khronos validator reports as NODE_EMPTY).
TEST(BuildGltf, DeletedAndEmptyTreesGetNoNode)
{
    auto grown = growScene(smallForest());
    const uint32_t deleted = grown->trees[0].id;
    grown->trees[0].scale = 0;
    sylva::ExportInput input = sylva::makeExportInput(*grown, nullptr);
    ASSERT_EQ(input.trees.size(), grown->trees.size() - 1);
    for (const sylva::ExportPlacement& p : input.trees)
        EXPECT_NE(p.id, deleted);
    growth::TreeResult empty;
    input.templates.push_back({&empty, "empty", "", {0.3f, 0.2f, 0.1f}});
    input.trees.push_back({.id = 999, .species = "", .templateIndex = input.templates.size() - 1});
    sylva::ExportOptions options;
    options.instancing = false;
    sylva::ExportResult result = sylva::buildGltf(input, options);
    ASSERT_TRUE(result.ok) << result.error;
    EXPECT_EQ(result.stats.trees, grown->trees.size() - 1);
    tinygltf::Model model;
    ASSERT_TRUE(loadModel(result.bytes, sylva::GltfFormat::Binary, model));
    for (const tinygltf::Node& node : model.nodes) {
        EXPECT_TRUE(node.mesh >= 0 || !node.children.empty()) << node.name << " is empty";
        const std::string deletedName = "tree " + std::to_string(deleted);
        EXPECT_TRUE(node.name != deletedName && node.name.rfind(deletedName + " ", 0) != 0) << node.name;
        EXPECT_NE(node.name, "tree 999");
    }
}

TEST(BuildGltf, ReportsProgressToTheEnd)
{
    auto grown = growScene(smallForest());
    sylva::ExportOptions options;
    size_t calls = 0, lastDone = 0, lastTotal = 0;
    options.progress = [&](size_t done, size_t total) {
        EXPECT_GT(done, lastDone);
        calls++;
        lastDone = done;
        lastTotal = total;
    };
    sylva::ExportResult result =
        sylva::buildGltf(sylva::makeExportInput(*grown, nullptr),
                         options);
    ASSERT_TRUE(result.ok);
    EXPECT_EQ(lastTotal, grown->results.size() + grown->trees.size());
    EXPECT_EQ(lastDone, lastTotal);
    EXPECT_EQ(calls, lastTotal);
}

} // namespace
} // namespace export_test
