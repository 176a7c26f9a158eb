// A leaf shape drawn once (docs/sketch-model.md, "Leaf shape"): the profile from a known polygon, the
// sketchLeafShape command's errors, its save/load round trip, and the mesher carrying it to the result.
#include "sketch_test_util.h"

#include "growth/scene/expand.h"
#include "growth/scene/scene_save.h"
#include "growth/sketch/leaf_shape.h"
#include "growth/sketch/sketch_mesh.h"
#include "growth/tree_builder.h"
#include "growth/tree_hash.h"

#include <cmath>

namespace {

using namespace sylva::sketch_testing;

constexpr double kBladeOnCard = 0.85; // the blade's share of the card's height

TEST(LeafShape, ADiamondGivesATriangleProfileWhateverTheCameraAndDirection)
{
    // Length 200 pixels (stalk at the first point, x = 100), 100 wide: half-width 50 at the middle.
    const std::vector<glm::dvec2> diamond = {{100, 300}, {200, 250}, {300, 300}, {200, 350}};
    std::optional<std::vector<double>> blade = sketch::bladeProfile(diamond);
    ASSERT_TRUE(blade);
    ASSERT_EQ(blade->size(), size_t(sketch::kBladeStations));
    for (int i = 0; i < sketch::kBladeStations; ++i) {
        double s = (i + 0.5) / sketch::kBladeStations;
        double expected = 0.5 * (1 - std::abs(2 * s - 1)) * kBladeOnCard * 0.5; // triangle peaking at 0.25 * 0.85
        EXPECT_NEAR((*blade)[size_t(i)], expected, 1e-9) << i;
    }
    // Rotated, scaled, drawn the other way round, from another point: the same profile up to mirroring.
    std::vector<glm::dvec2> turned;
    for (const glm::dvec2& p : diamond)
        turned.push_back(glm::dvec2(-0.3 * p.y + 40, 0.3 * p.x - 7));
    std::reverse(turned.begin(), turned.end());
    std::optional<std::vector<double>> again = sketch::bladeProfile(turned);
    ASSERT_TRUE(again);
    for (size_t i = 0; i < blade->size(); ++i)
        EXPECT_NEAR((*again)[i], (*blade)[i], 1e-9) << i;
}

TEST(LeafShape, TheStalkIsTheEndNearerTheFirstPoint)
{
    // A teardrop: wide near x = 0, pointed at x = 300. Started at the wide end, the profile is widest
    // near the stalk; started at the point, near the tip.
    const std::vector<glm::dvec2> wideFirst = {{0, 0}, {50, -60}, {300, 0}, {50, 60}};
    const std::vector<glm::dvec2> pointFirst = {{300, 0}, {50, 60}, {0, 0}, {50, -60}};
    std::optional<std::vector<double>> a = sketch::bladeProfile(wideFirst), b = sketch::bladeProfile(pointFirst);
    ASSERT_TRUE(a && b);
    EXPECT_GT((*a)[2], (*a)[13]);
    EXPECT_LT((*b)[2], (*b)[13]);
    for (int i = 0; i < sketch::kBladeStations; ++i)
        EXPECT_NEAR((*a)[size_t(i)], (*b)[size_t(sketch::kBladeStations - 1 - i)], 1e-9);
}

TEST(LeafShape, WideShapesAreClampedAndDegenerateOnesRefused)
{
    const std::vector<glm::dvec2> square = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
    std::optional<std::vector<double>> blade = sketch::bladeProfile(square);
    ASSERT_TRUE(blade);
    for (double w : *blade)
        EXPECT_LE(w, sketch::kBladeMaxHalfWidth);
    EXPECT_FALSE(sketch::bladeProfile(std::vector<glm::dvec2>{{0, 0}, {10, 0}}));
    EXPECT_FALSE(sketch::bladeProfile(std::vector<glm::dvec2>{{0, 0}, {10, 0}, {20, 0}}));
    EXPECT_FALSE(sketch::bladeProfile(std::vector<glm::dvec2>{{5, 5}, {5, 5}, {5, 5}}));
}

scene::ScriptLoadResult parse(const scene::Scene& doc, const std::string& command)
{
    return scene::parseScript(std::string(R"({"format": "sylva-script", "version": 1, "commands": [)") + command + "]}",
                              "s.json", doc);
}

const std::string kDiamond = R"([[100, 300], [200, 250], [300, 300], [200, 350]])";

TEST(LeafShape, TheCommandReadsStrictly)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_1.json");
    struct Case {
        std::string command, pointer;
    };
    const Case cases[] = {
        {R"({"op": "sketchLeafShape", "tree": 1})", "/commands/0/points"},
        {R"({"op": "sketchLeafShape", "tree": 1, "points": [[0, 0], [1, 1]]})", "/commands/0/points"},
        {R"({"op": "sketchLeafShape", "tree": 1, "points": [[0, 0], [1, "a"], [2, 0]]})", "/commands/0/points/1/1"},
        {R"({"op": "sketchLeafShape", "tree": 1, "points": )" + kDiamond + R"(, "camera": {}})", "/commands/0/camera"},
        {R"({"op": "sketchLeafShape", "points": )" + kDiamond + "}", "/commands/0/tree"},
    };
    for (const Case& c : cases) {
        scene::ScriptLoadResult r = parse(doc, c.command);
        EXPECT_FALSE(r.script) << c.command;
        ASSERT_FALSE(r.errors.empty()) << c.command;
        EXPECT_EQ(r.errors[0].pointer, c.pointer) << c.command << ": " << r.errors[0].reason;
    }
    // A flat stroke reads but cannot be a leaf; the document stays as it was.
    const scene::Scene before = doc;
    scene::ScriptLoadResult flat = parse(doc, R"({"op": "sketchLeafShape", "tree": 1, "points": [[0, 0], [10, 0], [20, 0]]})");
    ASSERT_TRUE(flat.script);
    scene::ApplyResult r = scene::applyCommand(doc, flat.script->steps[0].command, {.file = "s.json", .pointer = "/commands/0"});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error.pointer, "/commands/0/points");
    EXPECT_EQ(doc, before);
}

TEST(LeafShape, TheShapeSavesLoadsBackEqualAndOutlivesSketchLeaves)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_1.json");
    scene::ScriptLoadResult s = parse(doc, R"({"op": "sketchLeafShape", "tree": 1, "points": )" + kDiamond + R"(},
        {"op": "sketchLeaves", "tree": 1, "color": [0.5, 0.4, 0.1], "size": 0.3})");
    ASSERT_TRUE(s.script) << scene::formatError(s.errors[0]);
    for (const scene::ScriptStep& step : s.script->steps)
        ASSERT_TRUE(scene::applyCommand(doc, step.command).ok);
    const sketch::SketchTree& t = sketchOf(doc);
    ASSERT_TRUE(t.leaves);
    EXPECT_EQ(t.leaves->blade.size(), size_t(sketch::kBladeStations));
    EXPECT_EQ(t.leaves->size, 0.3);

    std::string text = scene::serializeScene(doc);
    EXPECT_NE(text.find("\"blade\""), std::string::npos);
    scene::LoadResult back = scene::parseScene(text, "saved.json");
    ASSERT_TRUE(back.scene) << scene::formatError(back.errors[0]);
    EXPECT_EQ(*back.scene, doc);
    EXPECT_EQ(scene::serializeScene(*back.scene), text);

    std::string script = scene::serializeScript(*s.script);
    scene::ScriptLoadResult again = scene::parseScript(script, "again.json", doc);
    ASSERT_TRUE(again.script);
    EXPECT_EQ(scene::serializeScript(*again.script), script);
    EXPECT_EQ(again.script->steps[0].command, s.script->steps[0].command);
}

TEST(LeafShape, BadBladesInTheDocumentNameTheirPointer)
{
    auto load = [](const std::string& blade) {
        return scene::parseScene(
            R"({"format": "sylva-scene", "version": 2, "trees": [{"id": 1, "position": [0, 0], "sketch": {"leaves": {"blade": )" +
                blade + "}}}]}",
            "x.json");
    };
    std::string ok = "[0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]";
    EXPECT_TRUE(load(ok).scene) << scene::formatError(load(ok).errors[0]);
    struct Case {
        std::string blade, pointer;
    };
    const Case cases[] = {
        {"[0.1, 0.2]", "/trees/0/sketch/leaves/blade"},
        {"[0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.9]", "/trees/0/sketch/leaves/blade/15"},
        {"[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]", "/trees/0/sketch/leaves/blade"},
        {"\"round\"", "/trees/0/sketch/leaves/blade"},
    };
    for (const Case& c : cases) {
        scene::LoadResult r = load(c.blade);
        EXPECT_FALSE(r.scene) << c.blade;
        ASSERT_FALSE(r.errors.empty()) << c.blade;
        EXPECT_EQ(r.errors[0].pointer, c.pointer) << c.blade << ": " << r.errors[0].reason;
    }
}

TEST(LeafShape, TheMesherCarriesTheProfileAndLeavesTheGeometryAsItWas)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_1.json");
    scene::ScriptLoadResult s = parse(doc, R"({"op": "sketchLeaves", "tree": 1, "color": [0.2, 0.5, 0.1]})");
    ASSERT_TRUE(s.script);
    ASSERT_TRUE(scene::applyCommand(doc, s.script->steps[0].command).ok);
    auto build = [](const scene::Scene& d) {
        scene::ExpandResult e = scene::expandScene(d);
        growth::TreeResult r;
        sketch::SketchMesher().build(*e.trees[0].spec.sketch, e.trees[0].spec.seed, {}, r);
        return r;
    };
    growth::TreeResult plain = build(doc);
    EXPECT_TRUE(plain.leafBlade.empty());
    scene::ScriptLoadResult shape = parse(doc, R"({"op": "sketchLeafShape", "tree": 1, "points": )" + kDiamond + "}");
    ASSERT_TRUE(shape.script);
    ASSERT_TRUE(scene::applyCommand(doc, shape.script->steps[0].command).ok);
    growth::TreeResult drawn = build(doc);
    ASSERT_EQ(drawn.leafBlade.size(), size_t(sketch::kBladeStations));
    EXPECT_NEAR(drawn.leafBlade[7], float(sketchOf(doc).leaves->blade[7]), 1e-7);
    EXPECT_EQ(drawn.leaves.size(), plain.leaves.size());
    EXPECT_NE(growth::hashTree(drawn), growth::hashTree(plain)); // the shape is part of the tree
}

TEST(LeafShape, TheShippedScriptIsFig38WithALobedLeaf)
{
    // scenes/scripts/sketch/leaf_shape.json (tests/sketch/make_scripts.py): the Fig. 3.8 tree with the
    // leaf shape drawn; the same geometry, only the blade differs. The render golden's scene
    // (tests/scenes/sketch_leaf_shape.json) has the same stroke's blade.
    scene::Scene plain = replayed("scenes/scripts/sketch/fig3_8.json");
    scene::Scene drawn = replayed("scenes/scripts/sketch/leaf_shape.json");
    const sketch::SketchTree &a = sketchOf(plain), &b = sketchOf(drawn);
    ASSERT_TRUE(a.leaves && b.leaves);
    EXPECT_TRUE(a.leaves->blade.empty());
    ASSERT_EQ(b.leaves->blade.size(), size_t(sketch::kBladeStations));
    sketch::SketchTree withoutBlade = b;
    withoutBlade.leaves->blade.clear();
    EXPECT_EQ(withoutBlade, a);
    // Symmetric stroke, symmetric along the blade too (it is drawn symmetric about its middle).
    for (int i = 0; i < sketch::kBladeStations; ++i)
        EXPECT_NEAR(b.leaves->blade[size_t(i)], b.leaves->blade[size_t(sketch::kBladeStations - 1 - i)], 1e-9);
    scene::LoadResult golden = scene::loadScene(source("tests/scenes/sketch_leaf_shape.json"));
    ASSERT_TRUE(golden.scene);
    EXPECT_EQ(sketchOf(*golden.scene).leaves->blade, b.leaves->blade);
}

} // namespace
