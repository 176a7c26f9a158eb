// Sketched trees in the scene format (version 2), their edit commands' errors, and the mesh cache.
#include "sketch_test_util.h"

#include "growth/scene/expand.h"
#include "growth/scene/scene_save.h"
#include "growth/sketch/branch_axis.h"
#include "growth/sketch/cut_stroke.h"
#include "growth/sketch/grow_in.h"
#include "growth/sketch/sketch_camera.h"
#include "growth/sketch/sketch_edit.h"
#include "growth/sketch/sketch_mesh.h"
#include "growth/rng.h"
#include "growth/tree_builder.h"

#include <cstring>
#include <fstream>
#include <sstream>

namespace {

using namespace sylva::sketch_testing;

std::string firstError(const scene::LoadResult& r) { return r.errors.empty() ? "" : scene::formatError(r.errors[0]); }

TEST(SketchFormat, ASketchedSceneSavesAsVersion2AndLoadsBackEqual)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_8.json");
    std::string text = scene::serializeScene(doc);
    EXPECT_NE(text.find("\"version\": 2"), std::string::npos);
    scene::LoadResult back = scene::parseScene(text, "saved.json");
    ASSERT_TRUE(back.scene) << firstError(back);
    EXPECT_EQ(*back.scene, doc);
    EXPECT_EQ(scene::serializeScene(*back.scene), text);
}

TEST(SketchFormat, Version1FilesStayVersion1)
{
    scene::LoadResult r = scene::loadScene(source("scenes/forest.json"));
    ASSERT_TRUE(r.scene) << firstError(r);
    EXPECT_NE(scene::serializeScene(*r.scene).find("\"version\": 1"), std::string::npos);
}

const char* kHead = R"({"format": "sylva-scene", "version": )";

scene::LoadResult withTree(int version, const std::string& tree)
{
    return scene::parseScene(std::string(kHead) + std::to_string(version) + R"(, "trees": [)" + tree + "]}", "x.json");
}

TEST(SketchFormat, BadSketchesNameTheirPointer)
{
    struct Case {
        int version;
        std::string tree, pointer, reason;
    };
    const std::string line = R"("left": [[0, 0, 0], [0, 1, 0]], "right": [[0.1, 0, 0], [0.1, 1, 0]])";
    const Case cases[] = {
        {1, R"({"id": 1, "position": [0, 0], "sketch": {}})", "/trees/0/sketch", "sketched trees need format version 2"},
        {2, R"({"id": 1, "position": [0, 0], "species": "x", "sketch": {}})", "/trees/0/species", "unknown species \"x\""},
        {2, R"({"id": 1, "position": [0, 0], "sketch": {"branches": [{"id": 0, "left": [[0, 0, 0], [0, 1, 0]], "right": [[0, 0, 0]]}]}})",
         "/trees/0/sketch/branches/0/right", "an outline has 2 to 256 points, got 1"},
        {2, R"({"id": 1, "position": [0, 0], "sketch": {"branches": [{"id": 0, )" + line + R"(}, {"id": 1, "parent": 5, "position": 0.5, )" + line + "}]}}",
         "/trees/0/sketch/branches/1/parent", "names no earlier branch"},
        {2, R"({"id": 1, "position": [0, 0], "sketch": {"branches": [{"id": 0, "left": [[0, 0, 0], [0, 2000, 0]], "right": [[0.1, 0, 0], [0.1, 1, 0]]}]}})",
         "/trees/0/sketch/branches/0/left/1/1", "must be in [-1000, 1000], got 2000"},
        {2, R"({"id": 1, "position": [0, 0], "sketch": {"branches": [{"id": 0, "kind": "grown", )" + line + "}]}}",
         "/trees/0/sketch/branches/0/kind", "expected \"sketched\", \"predicted\" or \"picked\", got \"grown\""},
        {2, R"({"id": 1, "position": [0, 0], "sketch": {"nextId": 0, "branches": [{"id": 0, )" + line + "}]}}",
         "/trees/0/sketch/branches/0/id", "a branch id must be below nextId"},
        // An id out of order and larger than the last one's (a fuzzer's find: the check's index was
        // sized by the last id).
        {2, R"({"id": 1, "position": [0, 0], "sketch": {"nextId": 40, "branches": [{"id": 0, )" + line +
                R"(}, {"id": 28, "parent": 0, "position": 0.5, )" + line + R"(}, {"id": 2, "parent": 0, "position": 0.5, )" +
                line + "}]}}",
         "/trees/0/sketch/branches/2/id", "branch ids must increase through the list"},
    };
    for (const Case& c : cases) {
        scene::LoadResult r = withTree(c.version, c.tree);
        ASSERT_FALSE(r.scene) << c.tree;
        ASSERT_FALSE(r.errors.empty());
        EXPECT_EQ(r.errors[0].pointer, c.pointer) << c.tree;
        EXPECT_EQ(r.errors[0].reason, c.reason) << c.tree;
    }
}

scene::ApplyResult applyScript(scene::Scene& doc, const std::string& json)
{
    scene::ScriptLoadResult s = scene::parseScript(
        std::string(R"({"format": "sylva-script", "version": 1, "commands": [)") + json + "]}", "s.json", doc);
    EXPECT_TRUE(s.script) << (s.errors.empty() ? "" : scene::formatError(s.errors[0]));
    if (!s.script)
        return {};
    return scene::applyCommand(doc, s.script->steps[0].command, {.file = "s.json", .pointer = "/commands/0"});
}

TEST(SketchFormat, SketchCommandsRefuseWhatTheyCannotDo)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_1.json");
    const scene::Scene before = doc;
    const std::string cam = R"("camera": {"position": [0, 3, -12], "target": [0, 3, 0], "fovY": 50, "width": 1280, "height": 720})";
    struct Case {
        std::string command, pointer, reason;
    };
    const Case cases[] = {
        {R"({"op": "predict", "tree": 1, "branch": 99})", "/commands/0/branch", "no branch with id 99"},
        {R"({"op": "pick", "tree": 1, "branches": [1]})", "/commands/0/branches", "branch 1 is not a prediction"},
        {R"({"op": "propagate", "tree": 1, "branch": 0})", "/commands/0/branch", "the trunk has no siblings to propagate to"},
        {R"({"op": "stroke", "tree": 1, )" + cam + R"(, "points": [[10, 10], [20, 10]]})", "/commands/0/points", "the stroke crosses no branch"},
        {R"({"op": "spread", "tree": 2})", "/commands/0/tree", "no tree with id 2"},
    };
    for (const Case& c : cases) {
        scene::ApplyResult r = applyScript(doc, c.command);
        EXPECT_FALSE(r.ok) << c.command;
        EXPECT_EQ(r.error.pointer, c.pointer) << c.command;
        EXPECT_EQ(r.error.reason, c.reason) << c.command;
        EXPECT_EQ(doc, before);
    }
}

growth::TreeResult build(const scene::Scene& doc, sketch::SketchMesher& mesher, sketch::SketchMeshStats* stats = nullptr)
{
    scene::ExpandResult e = scene::expandScene(doc);
    EXPECT_EQ(e.trees.size(), 1u);
    growth::TreeResult r;
    sketch::SketchMeshStats s = mesher.build(*e.trees[0].spec.sketch, e.trees[0].spec.seed, {}, r);
    if (stats)
        *stats = s;
    return r;
}

bool sameBytes(const growth::TreeResult& a, const growth::TreeResult& b)
{
    auto same = [](const auto& x, const auto& y) {
        return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0;
    };
    return same(a.bark.vertices, b.bark.vertices) && same(a.bark.tubes, b.bark.tubes) && same(a.leaves, b.leaves) &&
           same(a.skeleton.nodes, b.skeleton.nodes) && a.predictedTubes == b.predictedTubes;
}

TEST(SketchMesh, AfterAnEditOnlyChangedBranchesAreMeshedAndTheResultIsAsFromNothing)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_8.json");
    sketch::SketchMesher cached;
    sketch::SketchMeshStats first, second;
    build(doc, cached, &first);
    EXPECT_EQ(first.remeshed, first.branches);
    // Cut branch 2 near its base: it and nothing else changes shape.
    scene::Tree& tree = doc.trees[0];
    sketch::Axis axis = sketch::axisOf(tree.sketch->branches[size_t(sketch::findBranch(*tree.sketch, 2))].shape->outline);
    sketch::CameraModel cam(*tree.sketch->view);
    glm::dvec2 at = cam.project(sketch::pointAt(axis, 0.9)), dir = cam.project(sketch::pointAt(axis, 1.0)) - at;
    glm::dvec2 across = glm::normalize(glm::dvec2(-dir.y, dir.x)) * 20.0;
    ASSERT_TRUE(sketch::applyStroke(*tree.sketch, *tree.sketch->view, {at - across, at + across}).ok);
    growth::TreeResult incremental = build(doc, cached, &second);
    EXPECT_EQ(second.remeshed, 1u);
    sketch::SketchMesher fresh;
    EXPECT_TRUE(sameBytes(incremental, build(doc, fresh)));
}

} // namespace

namespace {

TEST(SketchGrowIn, NewSubtreesScaleAboutTheirBaseAndOldBranchesKeepTheirShapes)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_8.json"); // propagation made ids 9 and up
    const sketch::SketchTree& t = doc.trees[0].sketch.value();
    const uint32_t first = 9;
    sketch::SketchTree half = sketch::grownIn(t, {first, 0.5f});
    ASSERT_EQ(half.branches.size(), t.branches.size());
    size_t grown = 0;
    for (size_t i = 0; i < t.branches.size(); ++i) {
        const sketch::SketchBranch &was = t.branches[i], &now = half.branches[i];
        if (was.id < first) {
            EXPECT_EQ(was.shape, now.shape) << "old branch " << was.id << " keeps its shape object";
            continue;
        }
        ++grown;
        sketch::Axis a = sketch::axisOf(was.shape->outline), b = sketch::axisOf(now.shape->outline);
        EXPECT_NEAR(b.length(), 0.5 * a.length(), 1e-9);
        if (was.parent < first) { // a subtree's root keeps its base on the parent
            EXPECT_LT(glm::length(b.points.front() - a.points.front()), 1e-12);
        }
    }
    EXPECT_GT(grown, 3u);
    EXPECT_EQ(sketch::grownIn(t, {first, 1.0f}), t);
}

} // namespace

namespace {

std::string readAll(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

TEST(SketchRobustness, MutatedSketchesLoadCleanlyAndEveryOperationCopesWithWhatLoads)
{
    // Random byte changes in a sketched scene: the loader gives a whole scene or errors, and whatever
    // loads (degenerate outlines, coincident points, odd positions) grows, meshes and takes every
    // operation without crashing.
    const std::string text = readAll(source("tests/scenes/sketch_predicted.json"));
    ASSERT_TRUE(scene::parseScene(text, "whole.json").scene);
    growth::Pcg32 rng(2026);
    int loaded = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        std::string mutated = text;
        for (int e = rng.uniformInt(1, 3); e > 0; --e)
            mutated[size_t(rng.uniformInt(0, int(mutated.size()) - 1))] = "0123456789.-e,]["[rng.uniformInt(0, 15)];
        scene::LoadResult r = scene::parseScene(mutated, "mutated.json");
        ASSERT_EQ(r.scene.has_value(), r.errors.empty());
        if (!r.scene || r.scene->trees.empty() || !r.scene->trees[0].sketch)
            continue;
        ++loaded;
        sketch::SketchTree t = *r.scene->trees[0].sketch;
        growth::TreeResult built;
        sketch::SketchMesher().build(t, 1, {}, built);
        if (t.branches.empty())
            continue;
        sketch::SketchCamera cam = t.view.value_or(sketch::SketchCamera{});
        sketch::spreadTree(t, cam);
        sketch::predict(t, t.branches[0].id, 3);
        sketch::applyStroke(t, cam, {{0, 0}, {1280, 720}});
        if (t.branches.size() > 1)
            sketch::propagate(t, t.branches.back().id);
        sketch::fitEnvelope(t, cam, {{100, 100}, {1100, 100}, {1100, 700}, {100, 700}});
        sketch::SketchMesher().build(t, 1, {}, built);
    }
    EXPECT_GT(loaded, 100); // many changes only move numbers
}

} // namespace

namespace {

// The hit test's crossing counts, computed the plain way: every branch projected, every segment tested.
std::vector<int> crossingsByBruteForce(const sketch::SketchTree& t, const sketch::SketchCamera& camera,
                                       const std::vector<glm::dvec2>& stroke)
{
    auto cross2 = [](glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; };
    sketch::CameraModel cam(camera);
    std::vector<int> out;
    for (const sketch::SketchBranch& b : t.branches) {
        std::vector<glm::dvec2> axis = sketch::projected(cam, sketch::axisOf(b.shape->outline).points);
        int n = 0;
        for (size_t i = 0; i + 1 < stroke.size(); ++i)
            for (size_t s = 0; s + 1 < axis.size(); ++s) {
                glm::dvec2 r = stroke[i + 1] - stroke[i], e = axis[s + 1] - axis[s];
                double d = cross2(r, e);
                if (std::fabs(d) < 1e-12)
                    continue;
                double tt = cross2(axis[s] - stroke[i], e) / d, u = cross2(axis[s] - stroke[i], r) / d;
                n += tt >= 0 && tt < 1 && u >= 0 && u < 1;
            }
        out.push_back(n);
    }
    return out;
}

TEST(SketchHitTest, TheCulledHitTestFindsWhatTestingEverySegmentFinds)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_8.json");
    const sketch::SketchTree& t = doc.trees[0].sketch.value();
    growth::Pcg32 rng(5);
    for (const sketch::SketchCamera& cam : {*t.view, sketch::SketchCamera{{9, 4, -6}, {0, 3, 0}, 60, 800, 600}}) {
        for (int trial = 0; trial < 300; ++trial) {
            std::vector<glm::dvec2> stroke;
            for (int k = rng.uniformInt(2, 6); k > 0; --k)
                stroke.push_back({rng.uniform(-100.0f, float(cam.width) + 100), rng.uniform(-100.0f, float(cam.height) + 100)});
            sketch::StrokeHitTest hits;
            hits.begin(t, cam);
            for (glm::dvec2 p : stroke)
                hits.add(p);
            std::vector<int> expected = crossingsByBruteForce(t, cam, stroke);
            sketch::StrokeTarget target = hits.target();
            int most = *std::max_element(expected.begin(), expected.end());
            EXPECT_EQ(target.crossings, most) << "trial " << trial;
            if (most > 0) {
                EXPECT_EQ(expected[size_t(target.branch)], most) << "trial " << trial;
            }
        }
    }
}

} // namespace
