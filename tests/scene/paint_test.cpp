// Brush strokes, placement rules and ages in the scene Document: expansion, bounds, load errors and
// round trips (scenes/README.md, "Painting", "Placement rules", "Ages").
#include "test_paths.h"

#include "growth/rng.h"
#include "growth/scene/expand.h"
#include "growth/scene/paint.h"
#include "growth/scene/placement_rules.h"
#include "growth/scene/scatter.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"
#include "growth/scene/terrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace {

scene::Scene load(const std::string& text)
{
    scene::LoadResult r = scene::parseScene(text, "mem.json");
    std::string errors;
    for (const scene::LoadError& e : r.errors)
        errors += scene::formatError(e) + "\n";
    EXPECT_TRUE(r.scene) << errors;
    return r.scene ? *r.scene : scene::Scene{};
}

std::vector<scene::LoadError> errorsOf(const std::string& text)
{
    return scene::parseScene(text, "mem.json").errors;
}

// Whether one of the errors is at `pointer` and its reason contains `words`.
::testing::AssertionResult hasError(const std::vector<scene::LoadError>& errors, const std::string& pointer,
                                    const std::string& words)
{
    std::string all;
    for (const scene::LoadError& e : errors) {
        if (e.pointer == pointer && e.reason.find(words) != std::string::npos)
            return ::testing::AssertionSuccess();
        all += scene::formatError(e) + "\n";
    }
    return ::testing::AssertionFailure() << "no error at " << pointer << " with \"" << words << "\"; got:\n" << all;
}

// A hilly scene: two species, one explicit tree, a scatter and then `paint` (a JSON array).
std::string hilly(const std::string& paint, const std::string& speciesExtra = "")
{
    return R"({"format": "sylva-scene", "version": 1, "seed": 5,
 "terrain": {"size": [120, 120], "height": 8, "featureSize": 40},
 "species": [{"name": "a", "volumes": [{"height": [4, 6], "bottomWidth": [3, 4], "topWidth": [1, 2]}])" +
           speciesExtra + R"(},
             {"name": "b", "variants": 3, "volumes": [{"height": 5, "bottomWidth": 4, "topWidth": 3}]}],
 "trees": [{"id": 1, "position": [0, -10], "species": "a"}],
 "scatter": [{"count": 60, "firstId": 100, "area": {"center": [0, 0], "size": [100, 100]}, "minDistance": 4,
              "species": {"a": 1, "b": 1}}],
 "paint": )" + paint + "}";
}

const char* kPaint = R"([
   {"kind": "paint", "path": [[-40, -40], [0, -10], [40, -30]], "radius": 10, "falloff": 0.5, "density": 300,
    "minDistance": 3, "species": {"a": 2, "b": 1}, "firstId": 200000, "seed": 7},
   {"kind": "paint", "path": [[-30, -20], [30, -20]], "radius": 12, "density": 400, "minDistance": 2.5,
    "species": {"a": 1}, "firstId": 300000}])";

bool painted(uint32_t id) { return id >= 200000; }

double distance(const glm::dvec3& a, const glm::dvec3& b) { return std::hypot(a.x - b.x, a.z - b.z); }

double pathDistance(const std::vector<scene::Vec2>& path, double x, double z)
{
    double best = 1e300;
    for (size_t i = 0; i < path.size(); ++i) {
        const scene::Vec2& a = path[i];
        const scene::Vec2& b = path[std::min(i + 1, path.size() - 1)];
        const double dx = b[0] - a[0], dz = b[1] - a[1], len2 = dx * dx + dz * dz;
        const double t = len2 > 0 ? std::clamp(((x - a[0]) * dx + (z - a[1]) * dz) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(a[0] + t * dx - x, a[1] + t * dz - z));
    }
    return best;
}

TEST(Paint, AStrokeRegeneratesIdenticallyAndRoundTrips)
{
    scene::Scene s = load(hilly(kPaint));
    scene::ExpandResult a = scene::expandScene(s);
    ASSERT_TRUE(a.errors.empty()) << scene::formatError(a.errors[0]);
    scene::Scene back = load(scene::serializeScene(s));
    EXPECT_EQ(back, s);
    scene::ExpandResult b = scene::expandScene(back);
    ASSERT_EQ(a.trees.size(), b.trees.size());
    size_t paintedCount = 0;
    for (size_t i = 0; i < a.trees.size(); ++i) {
        EXPECT_EQ(a.trees[i].id, b.trees[i].id);
        EXPECT_EQ(a.trees[i].position, b.trees[i].position);
        EXPECT_TRUE(growth::sameSpec(a.trees[i].spec, b.trees[i].spec));
        paintedCount += painted(a.trees[i].id);
    }
    EXPECT_GT(paintedCount, 30u);
}

TEST(Paint, PaintedTreesLieInTheSwathWithTheirIdsAndSeeds)
{
    scene::Scene s = load(hilly(kPaint));
    scene::ExpandResult e = scene::expandScene(s);
    ASSERT_TRUE(e.errors.empty());
    for (const scene::ExpandedTree& t : e.trees) {
        if (!painted(t.id))
            continue;
        const scene::Stroke& st = s.paint[t.id >= 300000 ? 1 : 0];
        EXPECT_LT(int64_t(t.id - st.firstId), scene::paintDarts(st));
        EXPECT_LE(pathDistance(st.path, t.position.x, t.position.z), st.radius) << t.id;
        if (t.variant < 0) { // a unique tree: its own seed, full detail
            EXPECT_EQ(t.spec.seed, growth::hash64(s.seed, t.id));
        }
    }
}

TEST(Paint, KeepsMinDistanceFromTreesAlreadyThere)
{
    scene::Scene s = load(hilly(kPaint));
    scene::ExpandResult e = scene::expandScene(s);
    ASSERT_TRUE(e.errors.empty());
    // Every painted tree stands at least its stroke's minDistance from every tree placed before it:
    // the explicit tree, the scattered trees and those of earlier strokes (and of its own).
    for (const scene::ExpandedTree& t : e.trees) {
        if (!painted(t.id))
            continue;
        const bool second = t.id >= 300000;
        const double md = s.paint[second ? 1 : 0].minDistance;
        for (const scene::ExpandedTree& o : e.trees) {
            if (o.id == t.id)
                continue;
            const bool before = !painted(o.id) || (second ? o.id < t.id || o.id < 300000 : o.id < t.id);
            if (before) {
                EXPECT_GE(distance(t.position, o.position), md) << t.id << " near " << o.id;
            }
        }
    }
}

TEST(Paint, EraseThinAndReseedTouchOnlyTheTreesUnderThem)
{
    scene::Scene base = load(hilly(kPaint));
    const std::string strokes = std::string(kPaint).substr(0, std::string(kPaint).size() - 1) + R"(,
   {"kind": "erase", "path": [[-35, -35], [0, -12]], "radius": 8},
   {"kind": "thin", "path": [[20, 20]], "radius": 30, "fraction": 0.5, "seed": 3},
   {"kind": "reseed", "path": [[-20, 30]], "radius": 20, "seed": 9}])";
    scene::Scene s = load(hilly(strokes));
    std::map<uint32_t, scene::ExpandedTree> before, after;
    for (scene::ExpandedTree& t : scene::expandScene(base).trees)
        before[t.id] = std::move(t);
    for (scene::ExpandedTree& t : scene::expandScene(s).trees)
        after[t.id] = std::move(t);
    int erased = 0, thinned = 0, kept = 0, reseeded = 0;
    for (const auto& [id, t] : before) {
        const double x = t.position.x, z = t.position.z;
        const bool underErase = pathDistance(s.paint[2].path, x, z) <= 8;
        const bool underThin = pathDistance(s.paint[3].path, x, z) <= 30;
        const bool underReseed = pathDistance(s.paint[4].path, x, z) <= 20;
        auto it = after.find(id);
        if (id == 1) { // explicit trees stay as they are
            ASSERT_NE(it, after.end());
            EXPECT_TRUE(growth::sameSpec(t.spec, it->second.spec));
            continue;
        }
        if (underErase) {
            EXPECT_EQ(it, after.end()) << id;
            ++erased;
            continue;
        }
        if (underThin && it == after.end()) {
            ++thinned;
            continue;
        }
        ASSERT_NE(it, after.end()) << id;
        ++kept;
        EXPECT_EQ(it->second.position, t.position);
        if (underReseed && t.variant < 0) {
            EXPECT_EQ(it->second.spec.seed, growth::hash64(uint64_t(9), id));
            ++reseeded;
        } else if (!underReseed) {
            EXPECT_TRUE(growth::sameSpec(t.spec, it->second.spec)) << id;
        }
    }
    EXPECT_EQ(after.size(), size_t(kept) + 1);
    EXPECT_GT(erased, 3);
    EXPECT_GT(thinned, 3);
    EXPECT_GT(kept, 50);
    EXPECT_GT(reseeded, 0);
}

TEST(Paint, ExpandTreeAndHasTreeAgreeWithTheWholeExpansion)
{
    scene::Scene s = load(hilly(std::string(kPaint).substr(0, std::string(kPaint).size() - 1) +
                                R"(, {"kind": "erase", "path": [[0, 0]], "radius": 20}])"));
    scene::ExpandResult all = scene::expandScene(s);
    ASSERT_TRUE(all.errors.empty());
    std::set<uint32_t> ids;
    for (const scene::ExpandedTree& t : all.trees) {
        ids.insert(t.id);
        scene::ExpandResult one = scene::expandTree(s, t.id);
        ASSERT_EQ(one.trees.size(), 1u) << t.id;
        EXPECT_EQ(one.trees[0].position, t.position);
        EXPECT_TRUE(growth::sameSpec(one.trees[0].spec, t.spec));
        EXPECT_TRUE(scene::hasTree(s, t.id));
    }
    // Erased scattered trees and rejected darts are no trees, but their ids stay taken.
    for (uint32_t id : {100u, 101u, 200000u, 200001u, 200002u, 300000u, 300001u})
        if (!ids.count(id)) {
            EXPECT_FALSE(scene::hasTree(s, id)) << id;
            EXPECT_TRUE(scene::idTaken(s, id)) << id;
            EXPECT_FALSE(scene::expandTree(s, id).errors.empty());
        }
    EXPECT_FALSE(scene::idTaken(s, 2));
    EXPECT_GE(scene::nextFreeId(s), 300000u + uint32_t(scene::paintDarts(s.paint[1])));
}

TEST(Paint, ScenesWithoutTheNewFieldsPlaceExactlyAsPoissonDiskDoes)
{
    // A scatter of species without rules: the same points as poissonDisk() with the scatter's seed and
    // the species picked from hash64(seed, 0x5be5), so no tree moved.
    scene::LoadResult r = scene::loadScene(scene_test::sourceDir() / "scenes/forest.json");
    ASSERT_TRUE(r.scene);
    const scene::Scene& s = *r.scene;
    const scene::Scatter& sc = s.scatter[0];
    scene::PoissonOptions o;
    o.center = sc.area->center;
    o.size = sc.area->size;
    o.minDistance = sc.minDistance;
    o.count = sc.count;
    o.seed = scene::scatterSeed(s, 0);
    std::vector<scene::Vec2> points = scene::poissonDisk(o);
    scene::ExpandResult e = scene::expandScene(s);
    ASSERT_TRUE(e.errors.empty());
    std::map<uint32_t, const scene::ExpandedTree*> byId;
    for (const scene::ExpandedTree& t : e.trees)
        byId[t.id] = &t;
    ASSERT_EQ(points.size(), size_t(sc.count));
    for (size_t k = 0; k < points.size(); ++k) {
        const scene::ExpandedTree* t = byId.at(sc.firstId + uint32_t(k));
        EXPECT_EQ(t->position.x, points[k][0]);
        EXPECT_EQ(t->position.z, points[k][1]);
    }
    EXPECT_EQ(e.trees.size(), 322u);
}

// Altitude and slope as the test measures them (not through placement_rules.cpp).
double altitudeAt(const scene::Scene& s, double x, double z) { return double(scene::terrainHeight(s, float(x), float(z))); }

double slopeAt(const scene::Scene& s, double x, double z)
{
    const double e = 0.5;
    const double gx = (altitudeAt(s, x + e, z) - altitudeAt(s, x - e, z)) / (2 * e);
    const double gz = (altitudeAt(s, x, z + e) - altitudeAt(s, x, z - e)) / (2 * e);
    return std::atan(std::hypot(gx, gz)) * 180.0 / 3.14159265358979323846;
}

TEST(PlacementRules, NoTreeOutsideItsSpeciesAltitudeOrSlopeRange)
{
    const std::string rules = R"(, "placement": {"altitude": [-6, 4], "slope": [0, 16], "softEdge": 0.2, "clustering": 0.4})";
    scene::Scene s = load(hilly(kPaint, rules));
    // Steeper, taller hills so the ranges bite.
    s.terrain.height = 15;
    scene::ExpandResult e = scene::expandScene(s);
    ASSERT_TRUE(e.errors.empty()) << scene::formatError(e.errors[0]);
    int checked = 0, paintedA = 0;
    for (const scene::ExpandedTree& t : e.trees) {
        if (t.species != "a" || t.id == 1)
            continue;
        const double alt = altitudeAt(s, t.position.x, t.position.z), slope = slopeAt(s, t.position.x, t.position.z);
        EXPECT_GE(alt, -6) << t.id;
        EXPECT_LE(alt, 4) << t.id;
        EXPECT_LE(slope, 16) << t.id;
        EXPECT_EQ(t.position.y, alt);
        ++checked;
        paintedA += painted(t.id);
    }
    std::printf("placement rules: %d trees of the ruled species checked, %d painted\n", checked, paintedA);
    EXPECT_GT(checked, 20);
    EXPECT_GT(paintedA, 5);
    // The terrain has ground outside the ranges, so the rules did turn darts away.
    int outside = 0;
    for (double x = -50; x <= 50; x += 5)
        for (double z = -50; z <= 50; z += 5)
            outside += altitudeAt(s, x, z) > 4 || altitudeAt(s, x, z) < -6 || slopeAt(s, x, z) > 16;
    EXPECT_GT(outside, 50);
}

TEST(PlacementRules, MoisturePrefersValleysAndWetnessFollowsCurvature)
{
    scene::Scene s = load(hilly("[]"));
    s.terrain.height = 20;
    // Wetness is > 0 where the ground is lower than around it.
    int agree = 0, total = 0;
    for (double x = -50; x <= 50; x += 7)
        for (double z = -50; z <= 50; z += 7) {
            const double d = 10, h = altitudeAt(s, x, z);
            const double around = 0.25 * (altitudeAt(s, x + d, z) + altitudeAt(s, x - d, z) + altitudeAt(s, x, z + d) +
                                          altitudeAt(s, x, z - d));
            const double w = scene::groundWetness(s, x, z);
            EXPECT_GT(w, -1);
            EXPECT_LT(w, 1);
            agree += (around > h) == (w > 0);
            ++total;
        }
    EXPECT_EQ(agree, total);
    scene::Placement wet;
    wet.moisture = 1;
    double sumWet = 0, sumDry = 0;
    for (double x = -50; x <= 50; x += 3)
        for (double z = -50; z <= 50; z += 3) {
            const double w = scene::groundWetness(s, x, z);
            const double keep = scene::placementAcceptance(s, wet, x, z);
            EXPECT_NEAR(keep, 0.5 * (1 + w), 1e-12);
            (w > 0 ? sumWet : sumDry) += keep;
        }
    EXPECT_GT(sumWet, 0);
}

TEST(PlacementRules, ScattersWithoutRulesAmongTheirSpeciesDoNotChange)
{
    // A soft edge alone turns no dart away, and rules on a species the scatter does not use change nothing:
    // the scatter keeps today's stream. A real rule on one of its species moves its trees.
    scene::Scene a = load(hilly("[]"));
    scene::Scene b = a;
    b.species[0].placement = scene::Placement{std::nullopt, std::nullopt, 0, 0.3, 0};
    b.species.push_back(a.species[0]);
    b.species.back().name = "c";
    b.species.back().placement = scene::Placement{scene::Range{0, 1}, std::nullopt, 0, 0, 0};
    scene::Scene c = a;
    c.species[0].placement = scene::Placement{std::nullopt, std::nullopt, 0, 0, 0.5};
    scene::ExpandResult x = scene::expandScene(a), y = scene::expandScene(b), z = scene::expandScene(c);
    ASSERT_TRUE(x.errors.empty() && y.errors.empty() && z.errors.empty());
    ASSERT_EQ(x.trees.size(), y.trees.size());
    for (size_t i = 0; i < x.trees.size(); ++i) {
        EXPECT_EQ(x.trees[i].position, y.trees[i].position);
        EXPECT_TRUE(growth::sameSpec(x.trees[i].spec, y.trees[i].spec));
    }
    int moved = 0;
    for (size_t i = 0; i < std::min(x.trees.size(), z.trees.size()); ++i)
        moved += x.trees[i].position != z.trees[i].position;
    EXPECT_GT(moved, 30);
}

TEST(Ages, AnAgedTreeIsItsTemplateScaledAndSparser)
{
    scene::Scene s = load(hilly("[]"));
    scene::Species full = s.species[0];
    full.volumes[0].params.firstBuds = {8, 16};
    scene::Species young = full;
    young.age = scene::Range{0.25, 0.25};
    const uint64_t seed = 1234;
    std::vector<scene::Volume> a = scene::speciesTreeVolumes(full, seed), b = scene::speciesTreeVolumes(young, seed);
    ASSERT_EQ(a.size(), b.size());
    const auto& fa = std::get<scene::Frustum>(a[0].shape);
    const auto& fb = std::get<scene::Frustum>(b[0].shape);
    const double k = std::pow(0.25, 0.7);
    EXPECT_NEAR(fb.ct[1], fa.ct[1] * k, 1e-5);
    EXPECT_NEAR(fb.wb, fa.wb * k, 1e-5);
    EXPECT_NEAR(fb.wt, fa.wt * k, 1e-5);
    EXPECT_EQ(b[0].params.firstBuds, (scene::IntRange{4, 8}));
    // Age 1 is the template as written.
    scene::Species mature = full;
    mature.age = scene::Range{1, 1};
    EXPECT_EQ(scene::speciesTreeVolumes(mature, seed), a);
    // A stand mixes sizes: ages drawn per tree from the range.
    scene::Species mixed = full;
    mixed.age = scene::Range{0.1, 1};
    std::set<double> heights;
    for (uint64_t t = 0; t < 20; ++t)
        heights.insert(std::get<scene::Frustum>(scene::speciesTreeVolumes(mixed, t)[0].shape).ct[1]);
    EXPECT_EQ(heights.size(), 20u);
}

TEST(Ages, VariantsAgePerTemplateAndAnExplicitAgeWins)
{
    std::string text = hilly("[]", R"(, "age": [0.3, 1])");
    scene::Scene s = load(text);
    s.species[1].age = scene::Range{0.2, 0.9};
    s.trees[0].age = 0.5;
    scene::ExpandResult e = scene::expandScene(s);
    ASSERT_TRUE(e.errors.empty());
    std::map<uint64_t, const growth::TreeSpec*> byKey;
    for (const scene::ExpandedTree& t : e.trees) {
        if (t.variant >= 0) {
            auto [it, inserted] = byKey.emplace(t.templateKey, &t.spec);
            if (!inserted) {
                EXPECT_TRUE(growth::sameSpec(*it->second, t.spec));
            }
        }
        if (t.id == 1) {
            scene::Species a = s.species[0];
            std::vector<growth::Volume> v = scene::speciesVolumes(a, t.spec.seed, 0.5);
            EXPECT_EQ(v.size(), t.spec.volumes.size());
            EXPECT_EQ(v[0].ct, t.spec.volumes[0].ct);
        }
    }
    EXPECT_LE(byKey.size(), 3u);
    scene::Scene back = load(scene::serializeScene(s));
    EXPECT_EQ(back, s);
}

TEST(PaintLoad, RoundTripsEveryNewField)
{
    const std::string strokes = std::string(kPaint).substr(0, std::string(kPaint).size() - 1) + R"(,
   {"kind": "erase", "path": [[-35, -35]], "radius": 8},
   {"kind": "thin", "path": [[20, 20], [25, 25]], "radius": 30, "fraction": 0.25},
   {"kind": "reseed", "path": [[-20, 30]], "radius": 20, "seed": 9}])";
    scene::Scene s = load(hilly(strokes, R"(, "age": [0.5, 0.9], "placement": {"altitude": [-20, 20], "slope": 30, "moisture": -0.5, "softEdge": 0.1, "clustering": 0.25})"));
    s.trees[0].age = 0.75;
    s.paint[0].exclude = {200001, 200004};
    const std::string text = scene::serializeScene(s);
    scene::Scene back = load(text);
    EXPECT_EQ(back, s);
    EXPECT_EQ(scene::serializeScene(back), text);
}

TEST(PaintLoad, BadValuesAreRefusedWithTheirPointer)
{
    auto paint = [](const std::string& body) {
        return hilly(R"([{"kind": "paint", "path": [[0, 0], [10, 0]], "radius": 5, "density": 100, "minDistance": 3,
                         "species": {"a": 1}, "firstId": 200000)" + body + "}]");
    };
    EXPECT_TRUE(hasError(errorsOf(paint(R"(, "falloff": 1e999)")), "/paint/0/falloff", "number overflow"));
    EXPECT_TRUE(hasError(errorsOf(paint(R"(, "falloff": 1.5)")), "/paint/0/falloff", "must be in [0, 1]"));
    EXPECT_TRUE(hasError(errorsOf(paint(R"(, "seed": -1)")), "/paint/0/seed", "non-negative"));
    EXPECT_TRUE(hasError(errorsOf(paint(R"(, "exclude": [5])")), "/paint/0/exclude/0", "not one of this stroke's ids"));
    EXPECT_TRUE(hasError(errorsOf(paint(R"(, "exclude": [200001, 200000])")), "/paint/0/exclude/1", "increasing"));
    EXPECT_TRUE(hasError(errorsOf(paint(R"(, "fraction": 0.5)")), "/paint/0/fraction", "unknown key"));
    auto stroke = [](const std::string& s) { return hilly("[" + s + "]"); };
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "paint", "path": [[0, 0]], "radius": 0, "density": 100, "minDistance": 3, "species": {"a": 1}, "firstId": 9})")),
                         "/paint/0/radius", "(0, 1000]"));
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "paint", "path": [[0, 0]], "radius": 5, "density": 100, "minDistance": 3, "species": {"zz": 1}, "firstId": 9})")),
                         "/paint/0/species/zz", "unknown species"));
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "paint", "path": [[0, 0]], "radius": 5, "density": 0, "minDistance": 3, "species": {"a": 1}, "firstId": 9})")),
                         "/paint/0/density", "(0, 10000]"));
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "paint", "path": [[0, 0]], "radius": 5, "density": 100, "species": {"a": 1}, "firstId": 9})")),
                         "/paint/0/minDistance", "required"));
    // Absurd density x area: a stated bound on the darts.
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "paint", "path": [[-59, -59], [59, 59], [-59, 59], [59, -59]], "radius": 900, "density": 10000, "minDistance": 3, "species": {"a": 1}, "firstId": 9})")),
                         "/paint/0/density", "at most 200000"));
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "erase", "path": [[0, 0], [500, 0]], "radius": 5})")), "/paint/0/path/1", "off the"));
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "erase", "path": [[0, 0], [50, 0]], "radius": 0.004})")), "/paint/0/path", "radii long"));
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "erase", "path": [], "radius": 5})")), "/paint/0/path", "1 to 4096"));
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "erase", "path": [[0, 0]], "radius": 5, "seed": 3})")), "/paint/0/seed", "unknown key"));
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "smudge", "path": [[0, 0]], "radius": 5})")), "/paint/0/kind", "expected \"paint\""));
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "thin", "path": [[0, 0]], "radius": 5, "fraction": 0})")), "/paint/0/fraction", "(0, 1]"));
    std::string many = R"({"kind": "erase", "radius": 5, "path": [)";
    for (int i = 0; i < 4097; ++i)
        many += std::string(i ? "," : "") + "[0, 0]";
    EXPECT_TRUE(hasError(errorsOf(stroke(many + "]}")), "/paint/0/path", "1 to 4096 path points, got 4097"));
    // Ids: against the scatter's and explicit trees'.
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "paint", "path": [[0, 0]], "radius": 5, "density": 400, "minDistance": 1, "species": {"a": 1}, "firstId": 98})")),
                         "/paint/0/firstId", "overlap"));
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "paint", "path": [[0, 0]], "radius": 5, "density": 400, "minDistance": 1, "species": {"a": 1}, "firstId": 0})")),
                         "/trees/0/id", "is also given to a tree of /paint/0"));
    EXPECT_TRUE(hasError(errorsOf(stroke(R"({"kind": "paint", "path": [[0, 0]], "radius": 5, "density": 400, "minDistance": 1, "species": {"a": 1}, "firstId": 4294967294})")),
                         "/paint/0/firstId", "run past 4294967295"));
}

TEST(PaintLoad, BadPlacementAndAgesAreRefused)
{
    auto species = [](const std::string& extra) { return errorsOf(hilly("[]", extra)); };
    EXPECT_TRUE(hasError(species(R"(, "placement": {"slope": [0, 100]})"), "/species/0/placement/slope/1", "[0, 90]"));
    EXPECT_TRUE(hasError(species(R"(, "placement": {"altitude": [5, 1]})"), "/species/0/placement/altitude", "above max"));
    EXPECT_TRUE(hasError(species(R"(, "placement": {"moisture": 2})"), "/species/0/placement/moisture", "[-1, 1]"));
    EXPECT_TRUE(hasError(species(R"(, "placement": {"softEdge": 0.6})"), "/species/0/placement/softEdge", "[0, 0.5]"));
    EXPECT_TRUE(hasError(species(R"(, "placement": {"clustering": -0.5})"), "/species/0/placement/clustering", "[0, 1]"));
    EXPECT_TRUE(hasError(species(R"(, "placement": {"wet": 1})"), "/species/0/placement/wet", "unknown key"));
    EXPECT_TRUE(hasError(species(R"(, "age": [0.01, 1])"), "/species/0/age/0", "[0.05, 1]"));
    EXPECT_TRUE(hasError(species(R"(, "age": 2)"), "/species/0/age", "[0.05, 1]"));
    std::string text = hilly("[]");
    text.replace(text.find(R"("species": "a"})"), std::string(R"("species": "a"})").size(),
                 R"("volumes": [{"cb": [0, 0, 0], "ct": [0, 3, 0], "wb": 2, "wt": 1}], "age": 0.5})");
    EXPECT_TRUE(hasError(errorsOf(text), "/trees/0/age", "only a tree grown from its species"));
}

} // namespace
