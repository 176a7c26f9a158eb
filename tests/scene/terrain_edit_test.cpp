// Terrain edits (brush strokes on the ground): what each kind does to the height field, that trees
// stand on the edited ground, that a scene without edits keeps today's ground bit for bit, and the
// format's errors and round trip.
#include "growth/scene/expand.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"
#include "growth/scene/terrain.h"
#include "growth/scene/terrain_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

scene::Terrain hills()
{
    scene::Terrain t;
    t.size = {100, 100};
    t.height = 3;
    t.featureSize = 30;
    return t;
}

scene::TerrainEdit edit(scene::TerrainEditKind kind, std::vector<scene::Vec2> path, double radius, double strength,
                        double falloff = 0.5)
{
    scene::TerrainEdit e;
    e.kind = kind;
    e.path = std::move(path);
    e.radius = radius;
    e.strength = strength;
    e.falloff = falloff;
    return e;
}

constexpr uint64_t kSeed = 7;

// Height differences after - before at points (x, z) = (x0 + k dx, z) along a line.
template <class F>
void alongLine(double x0, double x1, double z, F&& f)
{
    for (double x = x0; x <= x1; x += 0.37)
        f(float(x), float(z));
}

TEST(TerrainEdit, RaiseLiftsTheGroundUnderTheStrokeByItsStrength)
{
    scene::Terrain t = hills();
    scene::TerrainField before(t, kSeed);
    t.edits = {edit(scene::TerrainEditKind::Raise, {{-20, 0}, {20, 0}}, 6, 2)};
    scene::TerrainField after(t, kSeed);
    ASSERT_TRUE(after.edited());
    // Within radius * (1 - falloff) = 3 m of the path the full strength, between nodes too.
    for (double z : {-2.0, 0.0, 1.5})
        alongLine(-20, 20, z, [&](float x, float zz) { EXPECT_NEAR(after.height(x, zz) - before.height(x, zz), 2.0f, 1e-4f) << x << ", " << zz; });
    // Beyond the radius (and the one cell the bilinear read reaches), exactly the noise.
    for (double z : {-7.5, 8.0, 30.0})
        alongLine(-45, 45, z, [&](float x, float zz) { EXPECT_EQ(after.height(x, zz), before.height(x, zz)); });
    alongLine(-45, -27.5, 0, [&](float x, float z) { EXPECT_EQ(after.height(x, z), before.height(x, z)); });
    // The falloff ring: between, and never more than the strength.
    alongLine(-20, 20, 4.5, [&](float x, float z) {
        float d = after.height(x, z) - before.height(x, z);
        EXPECT_GT(d, 0.0f);
        EXPECT_LT(d, 2.0f);
    });
}

TEST(TerrainEdit, LowerSinksTheGroundUnderTheStroke)
{
    scene::Terrain t = hills();
    scene::TerrainField before(t, kSeed);
    t.edits = {edit(scene::TerrainEditKind::Lower, {{10, 10}}, 8, 1.5, 0.25)}; // one point: a disc
    scene::TerrainField after(t, kSeed);
    for (float dx : {-5.5f, 0.0f, 3.3f, 5.9f})
        EXPECT_NEAR(after.height(10 + dx, 10) - before.height(10 + dx, 10), -1.5f, 1e-4f);
    EXPECT_EQ(after.height(10, 19.5f), before.height(10, 19.5f));
    EXPECT_EQ(after.height(-10, -10), before.height(-10, -10));
}

// Variance of the heights at the points of a disc.
double variance(const scene::TerrainField& f, double cx, double cz, double radius)
{
    double sum = 0, sum2 = 0;
    int n = 0;
    for (double x = cx - radius; x <= cx + radius; x += 0.5)
        for (double z = cz - radius; z <= cz + radius; z += 0.5) {
            if ((x - cx) * (x - cx) + (z - cz) * (z - cz) > radius * radius)
                continue;
            double h = f.height(float(x), float(z));
            sum += h;
            sum2 += h * h;
            ++n;
        }
    return sum2 / n - (sum / n) * (sum / n);
}

TEST(TerrainEdit, SmoothReducesTheRoughnessUnderTheStroke)
{
    scene::Terrain t = hills();
    t.height = 4;
    t.featureSize = 6; // rough: hills a few metres across
    scene::TerrainField before(t, kSeed);
    t.edits = {edit(scene::TerrainEditKind::Smooth, {{-10, 0}, {10, 0}}, 12, 1)};
    scene::TerrainField after(t, kSeed);
    double v0 = variance(before, 0, 0, 5), v1 = variance(after, 0, 0, 5);
    EXPECT_GT(v0, 0.1);
    EXPECT_LT(v1, 0.35 * v0) << v0 << " -> " << v1;
    // Twice smooths further; far ground stays.
    t.edits.push_back(t.edits[0]);
    EXPECT_LT(variance(scene::TerrainField(t, kSeed), 0, 0, 5), v1);
    EXPECT_EQ(after.height(0, 30), before.height(0, 30));
}

TEST(TerrainEdit, FlattenLevelsTheGroundToTheFirstPointsHeight)
{
    scene::Terrain t = hills();
    scene::TerrainField before(t, kSeed);
    const float level = before.height(-5, 3);
    t.edits = {edit(scene::TerrainEditKind::Flatten, {{-5, 3}, {15, 3}}, 6, 1, 0)};
    scene::TerrainField after(t, kSeed);
    EXPECT_FLOAT_EQ(after.height(-5, 3), level);
    // Everywhere within the radius (falloff 0: all of it at full strength), at and between nodes: the
    // noise's detail finer than a cell is gone too.
    for (double x = -10; x <= 20; x += 0.45)
        for (double z = -3; z <= 9; z += 0.35) {
            // The nodes around (x, z) all lie within the radius of the path.
            double dz = std::max(std::abs(std::floor(z) - 3.0), std::abs(std::ceil(z) - 3.0));
            double dx = std::max(0.0, std::max(-5.0 - std::floor(x), std::ceil(x) - 15.0));
            if (std::hypot(dx, dz) < 5.9) {
                EXPECT_NEAR(after.height(float(x), float(z)), level, 1e-4f) << x << ", " << z;
            }
        }
    // Half strength goes half way.
    t.edits[0].strength = 0.5;
    scene::TerrainField half(t, kSeed);
    EXPECT_NEAR(half.height(10, 3), 0.5f * (level + before.height(10, 3)), 1e-4f);
}

TEST(TerrainEdit, EditsApplyInOrder)
{
    scene::Terrain t = hills();
    scene::TerrainField before(t, kSeed);
    // Raise (the whole radius a smoothstep: at 4 m of 10 the weight is smoothstep(0.6) = 0.648), then
    // flatten to a point the raise lifted: the flattened ground is at that raised height.
    t.edits = {edit(scene::TerrainEditKind::Raise, {{0, 0}}, 10, 3, 1),
               edit(scene::TerrainEditKind::Flatten, {{4, 0}, {6, 0}}, 2, 1, 0)};
    scene::TerrainField after(t, kSeed);
    const float raised = before.height(4, 0) + 3.0f * 0.648f;
    EXPECT_NEAR(after.height(4, 0), raised, 1e-4f);
    EXPECT_NEAR(after.height(5, 0), raised, 1e-4f);
    // The other way round the raise, weaker at 5 m, lands on the flattened ground.
    std::swap(t.edits[0], t.edits[1]);
    EXPECT_NEAR(scene::TerrainField(t, kSeed).height(5, 0), before.height(4, 0) + 3.0f * 0.5f, 1e-4f);
}

TEST(TerrainEdit, AStrokeOffTheTerrainChangesNothingAndTheEdgeHolds)
{
    scene::Terrain t = hills();
    scene::TerrainField before(t, kSeed);
    t.edits = {edit(scene::TerrainEditKind::Raise, {{900000, -900000}, {1000000, 1000000}}, 1000, 1000)};
    scene::TerrainField far(t, kSeed);
    alongLine(-50, 50, 17, [&](float x, float z) { EXPECT_EQ(far.height(x, z), before.height(x, z)); });
    // Straddling the edge: beyond it the edge's change holds.
    t.edits = {edit(scene::TerrainEditKind::Raise, {{50, 0}}, 5, 1)};
    scene::TerrainField edge(t, kSeed);
    EXPECT_NEAR(edge.height(60, 0) - before.height(60, 0), 1.0f, 1e-4f);
}

TEST(TerrainEdit, TheGridStaysWithinItsBoundOnAHugeTerrain)
{
    scene::Terrain t;
    t.size = {100000, 40000};
    t.height = 100;
    t.featureSize = 5000;
    t.edits = {edit(scene::TerrainEditKind::Raise, {{0, 0}, {1000, 0}}, 500, 50)};
    scene::TerrainField f(t, kSeed);
    EXPECT_DOUBLE_EQ(f.cellSize(), 100000.0 / 2040);
    // Only the nodes the stroke reaches are stored: (1000 + 2 * 500) m / 49 m.
    EXPECT_EQ(f.nodesX(), 41);
    EXPECT_EQ(f.nodesZ(), 21);
    // A stroke over everything stores the whole grid, still within the bound.
    t.edits.push_back(edit(scene::TerrainEditKind::Lower, {{-50000, -20000}, {50000, 20000}}, 1000, 1, 0));
    t.edits.back().path = {{-50000, -20000}, {50000, -20000}, {50000, 20000}, {-50000, 20000}, {-50000, 0}, {50000, 0}};
    scene::TerrainField all(t, kSeed);
    EXPECT_EQ(all.nodesX(), 2041);
    EXPECT_EQ(all.nodesZ(), 817);
    EXPECT_NEAR(f.height(500, 0) - scene::noiseHeight(t, kSeed, 500, 0), 50.0f, 1e-2f);
    // A small terrain keeps the resolution asked for.
    scene::Terrain small = hills();
    small.resolution = 0.5;
    small.edits = t.edits;
    scene::TerrainField g(small, kSeed);
    EXPECT_EQ(g.cellSize(), 0.5);
    EXPECT_EQ(g.nodesX(), 201);
}

TEST(TerrainEdit, WithoutEditsTheGroundIsTheNoiseBitForBit)
{
    scene::Terrain t = hills();
    scene::TerrainField f(t, kSeed);
    EXPECT_FALSE(f.edited());
    for (float x = -50; x <= 50; x += 1.7f)
        for (float z = -50; z <= 50; z += 2.3f) {
            ASSERT_EQ(f.height(x, z), scene::noiseHeight(t, kSeed, x, z));
            ASSERT_EQ(scene::terrainHeight(t, kSeed, x, z), scene::noiseHeight(t, kSeed, x, z));
        }
}

TEST(TerrainEdit, TheSameTerrainGivesTheSameFieldAndTheCacheAnswersIt)
{
    scene::Terrain t = hills();
    t.edits = {edit(scene::TerrainEditKind::Smooth, {{0, 0}, {20, 20}}, 9, 0.7),
               edit(scene::TerrainEditKind::Raise, {{5, 5}, {-5, 20}, {-30, 0}}, 4, 1)};
    scene::TerrainField a(t, kSeed), b(t, kSeed);
    std::shared_ptr<const scene::TerrainField> cached = scene::terrainField(t, kSeed);
    EXPECT_EQ(cached, scene::terrainField(t, kSeed));
    for (float x = -40; x <= 40; x += 0.9f)
        for (float z = -40; z <= 40; z += 1.1f) {
            ASSERT_EQ(a.height(x, z), b.height(x, z));
            ASSERT_EQ(a.height(x, z), cached->height(x, z));
            ASSERT_EQ(a.height(x, z), scene::terrainHeight(t, kSeed, x, z));
        }
    t.edits.pop_back();
    EXPECT_NE(scene::terrainField(t, kSeed), cached);
}

std::string sceneText(const std::string& terrain)
{
    return R"({"format": "sylva-scene", "version": 1, "seed": 3, "terrain": )" + terrain + R"(,
      "species": [{"name": "s", "volumes": [{"height": 4, "bottomWidth": 2, "topWidth": 1}]}],
      "trees": [{"id": 0, "position": [1, 2], "species": "s"}, {"id": 1, "position": [-30, 25], "species": "s"}],
      "scatter": [{"count": 40, "firstId": 10, "minDistance": 3, "species": {"s": 1}}]})";
}

scene::Scene load(const std::string& terrain)
{
    scene::LoadResult r = scene::parseScene(sceneText(terrain), "t.json");
    EXPECT_TRUE(r.scene) << (r.errors.empty() ? "" : scene::formatError(r.errors[0]));
    return r.scene ? *r.scene : scene::Scene{};
}

constexpr const char* kHills = R"({"size": [80, 60], "height": 3, "featureSize": 25)";

TEST(TerrainEdit, ExpandedTreesStandOnTheEditedGround)
{
    scene::Scene plain = load(std::string(kHills) + "}");
    scene::Scene edited = load(std::string(kHills) + R"(, "edits": [
        {"kind": "raise", "path": [[0, 0], [10, 5]], "radius": 8, "strength": 4},
        {"kind": "smooth", "path": [[-20, -10]], "radius": 12, "strength": 1},
        {"kind": "flatten", "path": [[20, -20], [30, -10]], "radius": 6, "strength": 0.8, "falloff": 1}]})");
    scene::ExpandResult a = scene::expandScene(plain), b = scene::expandScene(edited);
    ASSERT_TRUE(b.errors.empty());
    ASSERT_EQ(a.trees.size(), b.trees.size());
    std::shared_ptr<const scene::TerrainField> ground = scene::terrainField(edited);
    int moved = 0, kept = 0;
    for (size_t k = 0; k < b.trees.size(); ++k) {
        const scene::ExpandedTree& t = b.trees[k];
        float x = float(t.position.x), z = float(t.position.z);
        EXPECT_EQ(float(t.position.y), scene::terrainHeight(edited, x, z));
        EXPECT_EQ(float(t.position.y), ground->height(x, z));
        // Only the height changes: the same place, spec and template.
        EXPECT_EQ(a.trees[k].position.x, t.position.x);
        EXPECT_EQ(a.trees[k].position.z, t.position.z);
        EXPECT_EQ(a.trees[k].templateKey, t.templateKey);
        (a.trees[k].position.y == t.position.y ? kept : moved)++;
    }
    EXPECT_GT(moved, 0); // tree 0 stands in the raise
    EXPECT_GT(kept, 0);  // and trees away from every stroke did not move at all
    EXPECT_NEAR(b.trees[0].position.y - a.trees[0].position.y, 4.0, 1e-3);
    EXPECT_EQ(b.trees[1].position.y, a.trees[1].position.y);
}

TEST(TerrainEdit, AnEmptyEditListIsTheSceneWithout)
{
    scene::Scene plain = load(std::string(kHills) + "}");
    scene::Scene empty = load(std::string(kHills) + R"(, "edits": [], "resolution": 1})");
    EXPECT_EQ(plain, empty);
    scene::ExpandResult a = scene::expandScene(plain), b = scene::expandScene(empty);
    ASSERT_EQ(a.trees.size(), b.trees.size());
    for (size_t k = 0; k < a.trees.size(); ++k) {
        EXPECT_EQ(a.trees[k].position, b.trees[k].position);
        EXPECT_EQ(float(a.trees[k].position.y),
                  scene::noiseHeight(plain.terrain, scene::terrainSeed(plain), float(a.trees[k].position.x),
                                     float(a.trees[k].position.z)));
    }
    // And it saves as it always has: no new keys.
    EXPECT_EQ(scene::serializeScene(empty).find("edits"), std::string::npos);
    EXPECT_EQ(scene::serializeScene(empty).find("resolution"), std::string::npos);
}

TEST(TerrainEdit, EditsRoundTripThroughSaveAndLoad)
{
    scene::Scene s = load(std::string(kHills) + R"(, "resolution": 0.25, "edits": [
        {"kind": "raise", "path": [[0.1, 0.2], [10.3, 5.7], [11, 9]], "radius": 8.5, "strength": 4.25},
        {"kind": "lower", "path": [[-3, 4]]},
        {"kind": "smooth", "path": [[-20, -10]], "radius": 12, "strength": 0.3, "falloff": 0},
        {"kind": "flatten", "path": [[20, -20], [300, -10]], "radius": 6, "strength": 1, "falloff": 1}]})");
    ASSERT_EQ(s.terrain.edits.size(), 4u);
    EXPECT_EQ(s.terrain.edits[1].radius, 5);   // the defaults
    EXPECT_EQ(s.terrain.edits[1].strength, 1);
    EXPECT_EQ(s.terrain.edits[1].falloff, 0.5);
    EXPECT_EQ(s.terrain.edits[3].kind, scene::TerrainEditKind::Flatten);
    std::string text = scene::serializeScene(s);
    scene::LoadResult back = scene::parseScene(text, "t.json");
    ASSERT_TRUE(back.scene) << scene::formatError(back.errors[0]);
    EXPECT_EQ(*back.scene, s);
    EXPECT_EQ(scene::serializeScene(*back.scene), text);
}

// The first error's "pointer: reason" of a scene with this terrain.
std::string terrainError(const std::string& terrain)
{
    scene::LoadResult r = scene::parseScene(sceneText(terrain), "t.json");
    return r.errors.empty() ? "(loads)" : r.errors[0].pointer + ": " + r.errors[0].reason;
}

std::string withEdit(const std::string& edit) { return std::string(kHills) + R"(, "edits": [)" + edit + "]}"; }

TEST(TerrainEdit, LoadErrorsNameThePointerAndTheBound)
{
    EXPECT_EQ(terrainError(withEdit(R"({"kind": "raise", "path": [[0, 0]], "radius": 1e999})")),
              "/terrain/edits/0/radius: invalid JSON at byte 174: number overflow parsing '1e999'");
    EXPECT_EQ(terrainError(withEdit(R"({"kind": "raise", "path": [[0, 0]], "radius": 5000})")),
              "/terrain/edits/0/radius: must be in (0, 1000], got 5000");
    EXPECT_EQ(terrainError(withEdit(R"({"kind": "raise", "path": [[0, -1e999]]})")),
              "/terrain/edits/0/path/0/1: invalid JSON at byte 160: number overflow parsing '-1e999'");
    EXPECT_EQ(terrainError(withEdit(R"({"kind": "smooth", "path": [[0, 0]], "strength": 2})")),
              "/terrain/edits/0/strength: must be in (0, 1], got 2");
    EXPECT_EQ(terrainError(withEdit(R"({"kind": "raise", "path": [[0, 0]], "strength": 2000})")),
              "/terrain/edits/0/strength: must be in (0, 1000], got 2000");
    EXPECT_EQ(terrainError(withEdit(R"({"kind": "raise", "path": [[0, 0]], "falloff": -0.1})")),
              "/terrain/edits/0/falloff: must be in [0, 1], got -0.1");
    EXPECT_EQ(terrainError(withEdit(R"({"kind": "dig", "path": [[0, 0]]})")),
              "/terrain/edits/0/kind: unknown edit kind \"dig\" (expected raise, lower, smooth or flatten)");
    EXPECT_EQ(terrainError(withEdit(R"({"kind": "raise", "path": []})")),
              "/terrain/edits/0/path: a terrain edit has 1 to 1000 path points, got 0");
    EXPECT_EQ(terrainError(withEdit(R"({"kind": "raise"})")), "/terrain/edits/0/path: required");
    EXPECT_EQ(terrainError(withEdit(R"({"kind": "raise", "path": [[0, 0]], "depth": 1})")),
              "/terrain/edits/0/depth: unknown key \"depth\"");
    EXPECT_EQ(terrainError(std::string(kHills) + R"(, "resolution": 0.01})"),
              "/terrain/resolution: must be in [0.1, 1000], got 0.01");
    EXPECT_EQ(terrainError(std::string(kHills) + R"(, "edits": {}})"),
              "/terrain/edits: expected an array of terrain edits, got object");
    std::string points = "[0, 0]";
    for (int i = 0; i < 1000; ++i)
        points += ", [1, 1]";
    EXPECT_EQ(terrainError(withEdit(R"({"kind": "raise", "path": [)" + points + "]}")),
              "/terrain/edits/0/path: a terrain edit has 1 to 1000 path points, got 1001");
    std::string edits = R"({"kind": "raise", "path": [[0, 0]]})";
    for (int i = 0; i < 1000; ++i)
        edits += R"(, {"kind": "raise", "path": [[0, 0]]})";
    EXPECT_EQ(terrainError(withEdit(edits)), "/terrain/edits: a terrain has at most 1000 edits, got 1001");
    EXPECT_EQ(terrainError(withEdit(R"({"kind": "raise", "path": [[0, 0]]})")), "(loads)");
}

} // namespace
