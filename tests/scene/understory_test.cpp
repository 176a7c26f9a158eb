// The understory: its document fields (read, saved, refused with their pointers) and its placement
// (deterministic for any thread count, and keeping every rule: slope, strokes, canopy, density).
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"
#include "growth/scene/terrain.h"
#include "growth/scene/understory.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace {

std::string sceneText(const std::string& terrain, const std::string& understory)
{
    return R"({"format": "sylva-scene", "version": 1, "seed": 7, "terrain": )" + terrain +
           R"(, "understory": )" + understory + "}";
}

const char* kFlat = R"({"size": [40, 30], "height": 0, "featureSize": 40})";
const char* kHills = R"({"size": [120, 120], "height": 14, "featureSize": 30})";

scene::Scene load(const std::string& text)
{
    scene::LoadResult r = scene::parseScene(text, "test.json");
    std::string errors;
    for (const scene::LoadError& e : r.errors)
        errors += scene::formatError(e) + "\n";
    EXPECT_TRUE(r.scene.has_value()) << errors;
    return r.scene ? *r.scene : scene::Scene{};
}

// The first error's pointer and reason, "" when the text loads.
std::pair<std::string, std::string> firstError(const std::string& text)
{
    scene::LoadResult r = scene::parseScene(text, "test.json");
    if (r.errors.empty())
        return {"", ""};
    return {r.errors[0].pointer, r.errors[0].reason};
}

TEST(UnderstoryDocument, EveryFieldSurvivesSaveAndLoad)
{
    scene::Scene s = load(sceneText(kFlat, R"([
      {"name": "grass", "kind": "grass", "density": 6.5, "height": [0.2, 0.5], "width": 0.25,
       "color": [0.1, 0.3, 0.05], "colorJitter": 0.2, "cover": 0.4, "maxSlope": 30, "shade": 0.9,
       "patchSize": 8, "patchCover": 0.45, "seed": 99,
       "strokes": [{"mode": "add", "path": [[0, 0], [5, 2.5]], "radius": 3, "falloff": 0.25},
                   {"mode": "remove", "path": [[1, 1]], "radius": 1.5}]},
      {"name": "ferns", "kind": "shrub", "height": 0.8}])"));
    ASSERT_EQ(s.understory.size(), 2u);
    const scene::UnderstoryLayer& g = s.understory[0];
    EXPECT_EQ(g.kind, scene::CoverKind::Grass);
    EXPECT_EQ(g.density, 6.5);
    EXPECT_EQ(g.height, (std::array<double, 2>{0.2, 0.5}));
    EXPECT_EQ(g.seed, std::optional<uint64_t>(99));
    ASSERT_EQ(g.strokes.size(), 2u);
    EXPECT_TRUE(g.strokes[1].remove);
    EXPECT_EQ(g.strokes[1].falloff, 0.5); // the default
    EXPECT_EQ(s.understory[1].kind, scene::CoverKind::Shrub);
    EXPECT_EQ(s.understory[1].height, (std::array<double, 2>{0.8, 0.8}));

    std::string saved = scene::serializeScene(s);
    scene::Scene again = load(saved);
    EXPECT_EQ(again, s);
    EXPECT_EQ(scene::serializeScene(again), saved);
    // Defaults are not written: the shrub layer saves as its name, kind and height.
    EXPECT_NE(saved.find(R"("name": "ferns",)"), std::string::npos) << saved;
    EXPECT_EQ(saved.find("\"density\": 4"), std::string::npos) << saved;
}

TEST(UnderstoryDocument, AbsentMeansNoneAndIsNotWritten)
{
    scene::Scene s = load(R"({"format": "sylva-scene", "version": 1, "seed": 7})");
    EXPECT_TRUE(s.understory.empty());
    EXPECT_EQ(scene::serializeScene(s).find("understory"), std::string::npos);
    EXPECT_TRUE(scene::placeUnderstory(s, {}).empty());
}

TEST(UnderstoryDocument, BadFieldsNameTheirPointer)
{
    struct Case {
        const char* layers;
        const char* pointer;
        const char* reason;
    };
    const Case cases[] = {
        {R"({"understory": 1})", "/understory", "expected an array"},
        {R"([{"name": "a", "kind": "moss"}])", "/understory/0/kind", "\"grass\" or \"shrub\""},
        {R"([{"kind": "grass"}])", "/understory/0/name", "required"},
        {R"([{"name": "a b", "kind": "grass"}])", "/understory/0/name", "1-64 characters"},
        {R"([{"name": "a", "kind": "grass"}, {"name": "a", "kind": "shrub"}])", "/understory/1/name", "duplicate"},
        {R"([{"name": "a", "kind": "grass", "density": 0}])", "/understory/0/density", "must be in (0, 100]"},
        {R"([{"name": "a", "kind": "grass", "height": [0.5, 0.2]}])", "/understory/0/height", "above max"},
        {R"([{"name": "a", "kind": "grass", "maxSlope": 91}])", "/understory/0/maxSlope", "[0, 90]"},
        {R"([{"name": "a", "kind": "grass", "patchCover": 0}])", "/understory/0/patchCover", "(0, 1]"},
        {R"([{"name": "a", "kind": "grass", "colour": [0, 0, 0]}])", "/understory/0/colour", "unknown key"},
        {R"([{"name": "a", "kind": "grass", "strokes": [{"mode": "paint", "path": [[0, 0]], "radius": 1}]}])",
         "/understory/0/strokes/0/mode", "\"add\" or \"remove\""},
        {R"([{"name": "a", "kind": "grass", "strokes": [{"mode": "add", "path": [], "radius": 1}]}])",
         "/understory/0/strokes/0/path", "1 to 4096 points"},
        {R"([{"name": "a", "kind": "grass", "strokes": [{"mode": "add", "path": [[0, 0]]}]}])",
         "/understory/0/strokes/0/radius", "required"},
    };
    for (const Case& c : cases) {
        std::string layers = c.layers;
        std::string text = layers.rfind("{", 0) == 0
                               ? std::string(R"({"format": "sylva-scene", "version": 1, "understory": 1})")
                               : sceneText(kFlat, layers);
        auto [pointer, reason] = firstError(text);
        EXPECT_EQ(pointer, c.pointer) << c.layers;
        EXPECT_NE(reason.find(c.reason), std::string::npos) << c.layers << ": " << reason;
    }
}

TEST(UnderstoryDocument, DensityTimesAreaIsBounded)
{
    // 1000 x 1000 m at 2 tufts a square metre: 2 million, over the million allowed.
    auto [pointer, reason] = firstError(sceneText(R"({"size": [1000, 1000]})", R"([{"name": "a", "kind": "grass", "density": 2}])"));
    EXPECT_EQ(pointer, "/understory");
    EXPECT_NE(reason.find("allow 2000000 tufts, more than the 1000000"), std::string::npos) << reason;
    EXPECT_EQ(firstError(sceneText(R"({"size": [1000, 1000]})", R"([{"name": "a", "kind": "grass", "density": 1}])")).first, "");
}

TEST(UnderstoryPlacement, FullCoverFillsEveryCell)
{
    scene::Scene s = load(sceneText(kFlat, R"([{"name": "a", "kind": "grass", "density": 4, "patchSize": 0}])"));
    std::vector<scene::Tuft> t = scene::placeUnderstory(s, {});
    EXPECT_EQ(t.size(), size_t(40 * 30 * 4)); // one a cell, the cells tiling the terrain exactly
    for (const scene::Tuft& x : t) {
        EXPECT_TRUE(scene::onTerrain(s.terrain, x.x, x.z));
        EXPECT_GE(x.height, 0.25f);
        EXPECT_LE(x.height, 0.45f);
        EXPECT_LT(x.variant, scene::kTuftVariants);
    }
}

TEST(UnderstoryPlacement, SameTuftsForAnyThreadCount)
{
    scene::Scene s = load(sceneText(kHills, R"([{"name": "a", "kind": "grass", "density": 3},
                                                {"name": "b", "kind": "shrub", "density": 0.2, "patchSize": 20}])"));
    std::vector<scene::CanopyDisc> canopy = {{10, 10, 6, 1}, {-20, 5, 4, 0.5}};
    std::vector<scene::Tuft> one, two;
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
        one = scene::placeUnderstory(s, canopy);
    }
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
        two = scene::placeUnderstory(s, canopy);
    }
    ASSERT_EQ(one.size(), two.size());
    ASSERT_GT(one.size(), 1000u);
    EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(scene::Tuft)), 0);
}

TEST(UnderstoryPlacement, NoTuftOnGroundSteeperThanMaxSlope)
{
    scene::Scene s = load(sceneText(kHills, R"([{"name": "a", "kind": "grass", "density": 2, "maxSlope": 20, "patchSize": 0}])"));
    std::vector<scene::Tuft> t = scene::placeUnderstory(s, {});
    size_t steep = 0, checked = 0;
    for (const scene::Tuft& x : t) {
        EXPECT_LE(scene::terrainSlope(s, x.x, x.z), 20.0) << x.x << ", " << x.z;
        EXPECT_EQ(x.y, scene::terrainHeight(s, x.x, x.z));
    }
    // The hills do have steeper ground, where the layer is missing.
    for (double z = -59; z < 60; z += 2)
        for (double x = -59; x < 60; x += 2, ++checked)
            steep += scene::terrainSlope(s, x, z) > 20.0;
    EXPECT_GT(steep, checked / 20) << "the test terrain is too gentle to test the limit";
    // Each sample stands for 4 square metres at 2 tufts each; at least half of that is missing.
    EXPECT_LT(double(t.size()), 2.0 * (120.0 * 120.0 - 0.5 * 4.0 * double(steep)));
}

TEST(UnderstoryPlacement, StrokesAddAndRemoveCover)
{
    // No cover but what an "add" stroke paints, minus a "remove" stroke's core.
    scene::Scene s = load(sceneText(kFlat, R"([{"name": "a", "kind": "grass", "density": 8, "cover": 0, "patchSize": 0,
        "strokes": [{"mode": "add", "path": [[-10, 0], [10, 0]], "radius": 4, "falloff": 0.5},
                    {"mode": "remove", "path": [[0, 0]], "radius": 2, "falloff": 0}]}])"));
    std::vector<scene::Tuft> t = scene::placeUnderstory(s, {});
    size_t core = 0;
    for (const scene::Tuft& x : t) {
        double along = std::clamp(double(x.x), -10.0, 10.0);
        EXPECT_LT(std::hypot(x.x - along, x.z), 4.0);     // inside the add stroke's swath
        EXPECT_GE(std::hypot(x.x, x.z), 2.0);              // outside the remove stroke
        core += std::abs(x.z) < 2.0 && std::abs(x.x) > 3.0 && std::abs(x.x) < 10.0;
    }
    // The add stroke's core (within 2 m of the path) is full: 14 m x 4 m at 8 a square metre.
    EXPECT_NEAR(double(core), 14 * 4 * 8, 14 * 4 * 8 * 0.05);
    EXPECT_DOUBLE_EQ(scene::strokeCover(s.understory[0], 5, 0), 1.0);
    EXPECT_DOUBLE_EQ(scene::strokeCover(s.understory[0], 0, 0), 0.0);
    EXPECT_DOUBLE_EQ(scene::strokeCover(s.understory[0], 5, 5), 0.0);
}

TEST(UnderstoryPlacement, DenseCanopyThinsByShade)
{
    scene::Scene s = load(sceneText(kFlat, R"([{"name": "a", "kind": "grass", "density": 8, "patchSize": 0, "shade": 1},
                                               {"name": "b", "kind": "grass", "density": 8, "patchSize": 0, "shade": 0.5}])"));
    std::vector<scene::CanopyDisc> canopy = {{0, 0, 5, 1}};
    size_t under[2] = {};
    for (const scene::Tuft& x : scene::placeUnderstory(s, canopy))
        under[x.layer] += std::hypot(x.x, x.z) < 3.5; // within the crown's core (0.7 of its radius)
    EXPECT_EQ(under[0], 0u);
    double full = 3.14159 * 3.5 * 3.5 * 8;
    EXPECT_NEAR(double(under[1]), 0.5 * full, 0.15 * full);
}

TEST(UnderstoryPlacement, PatchesCoverAboutTheirShare)
{
    scene::Scene s = load(sceneText(kHills, R"([{"name": "a", "kind": "grass", "density": 1, "patchSize": 10,
                                                 "patchCover": 0.5, "maxSlope": 90}])"));
    double share = double(scene::placeUnderstory(s, {}).size()) / (120.0 * 120.0);
    EXPECT_GT(share, 0.35);
    EXPECT_LT(share, 0.65);
}

TEST(UnderstoryPlacement, ALayerKeepsItsTuftsWhenAnotherIsAdded)
{
    scene::Scene s = load(sceneText(kHills, R"([{"name": "a", "kind": "grass", "density": 1}])"));
    scene::Scene both = load(sceneText(kHills, R"([{"name": "z", "kind": "shrub", "density": 0.3},
                                                   {"name": "a", "kind": "grass", "density": 1}])"));
    std::vector<scene::Tuft> alone = scene::placeUnderstory(s, {}), mixed;
    for (scene::Tuft t : scene::placeUnderstory(both, {}))
        if (t.layer == 1) {
            t.layer = 0;
            mixed.push_back(t);
        }
    ASSERT_EQ(alone.size(), mixed.size());
    EXPECT_EQ(std::memcmp(alone.data(), mixed.data(), alone.size() * sizeof(scene::Tuft)), 0);
}

} // namespace
