// The thesis's Figures 3.1-3.8 as shipped replay scripts (scenes/scripts/sketch/), checked through the
// branch report `sylva inspect` prints (describeSketch).
#include "sketch_test_util.h"

#include "growth/scene/expand.h"
#include "growth/sketch/branch_axis.h"
#include "growth/sketch/shape_ratio.h"
#include "growth/sketch/sketch_camera.h"
#include "growth/sketch/spread.h"
#include "growth/tree_builder.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <set>

namespace {

using namespace sylva::sketch_testing;
using sketch::BranchInfo;

std::vector<const BranchInfo*> childrenOf(const std::map<uint32_t, BranchInfo>& bs, int64_t parent, const char* kind = nullptr)
{
    std::vector<const BranchInfo*> out;
    for (const auto& [id, b] : bs)
        if (b.parent == parent && (!kind || std::string(b.kind) == kind))
            out.push_back(&b);
    return out;
}

// Largest distance in pixels between the first view's picture of each drawn branch's axis as drawn
// and as it is now.
double worstReprojection(const sketch::SketchTree& t)
{
    sketch::CameraModel cam(*t.view);
    double worst = 0;
    for (const sketch::SketchBranch& b : t.branches) {
        if (!b.shape->drawn)
            continue;
        sketch::Axis now = sketch::axisOf(b.shape->outline), drawn = sketch::axisOf(*b.shape->drawn);
        for (size_t i = 0; i < now.points.size(); ++i)
            worst = std::max(worst, glm::length(cam.project(now.points[i]) - cam.project(drawn.points[i])));
    }
    return worst;
}

void expectSpreadSlots(const std::map<uint32_t, BranchInfo>& bs)
{
    // Right of the trunk, drawn 150, 120 and 90 px long; left, 140 and 110 px: 180 / 4 and 180 / 3
    // degree steps, the longer branch toward the viewer.
    const std::map<uint32_t, double> expected = {{1, 135}, {2, 90}, {3, 45}, {4, 120}, {5, 60}};
    for (const auto& [id, angle] : expected) {
        ASSERT_TRUE(bs.at(id).sightAzimuth) << id;
        EXPECT_NEAR(*bs.at(id).sightAzimuth, angle, 1.0) << "branch " << id;
    }
}

TEST(SketchFigures, Fig3_1TrunkFiveBranchesSpreadByTheBoundedRule)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_1.json");
    const sketch::SketchTree& t = sketchOf(doc);
    auto bs = branches(doc);
    ASSERT_EQ(bs.size(), 6u);
    EXPECT_EQ(bs.at(0).parent, -1);
    EXPECT_EQ(childrenOf(bs, 0).size(), 5u);
    EXPECT_TRUE(t.spread);
    expectSpreadSlots(bs);
    for (uint32_t id = 1; id <= 5; ++id) {
        ASSERT_TRUE(bs.at(id).drawnLength);
        // The bound: no point ends more than 1.25 times as far from the parent's line as drawn.
        EXPECT_LE(bs.at(id).length, sketch::kSpreadStretchLimit * *bs.at(id).drawnLength * 1.02) << id;
        EXPECT_GE(bs.at(id).length, *bs.at(id).drawnLength * 0.98) << id;
    }
}

TEST(SketchFigures, Fig3_1TheThesisRuleKeepsTheFirstViewWithinAPixel)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_1_thesis.json");
    const sketch::SketchTree& t = sketchOf(doc);
    EXPECT_EQ(t.spreadRule, sketch::SpreadRule::Thesis);
    EXPECT_LT(worstReprojection(t), 1.0);
    auto bs = branches(doc);
    expectSpreadSlots(bs);
    // What the thesis noticed: a branch turned 45 degrees from the screen grows by about 1 / sin 45.
    EXPECT_GT(bs.at(3).length / *bs.at(3).drawnLength, 1.3);
    scene::Scene bounded = replayed("scenes/scripts/sketch/fig3_1.json");
    EXPECT_LT(branches(bounded).at(3).length, bs.at(3).length);
}

TEST(SketchFigures, Fig3_2ABranchDrawnAfterRotatingLiesParallelToTheNewScreen)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_2.json");
    const sketch::SketchTree& t = sketchOf(doc);
    auto bs = branches(doc);
    ASSERT_EQ(bs.size(), 7u);
    EXPECT_EQ(bs.at(6).parent, 0);
    EXPECT_FALSE(bs.at(6).drawnLength); // drawn after the spread: not spread again
    const sketch::Outline& o = t.branches.back().shape->outline;
    const glm::dvec3 forward(-1, 0, 0); // the side camera looks along -x
    sketch::Axis axis = sketch::axisOf(o);
    for (glm::dvec3 p : o.left)
        EXPECT_NEAR(glm::dot(p - axis.points[0], forward), 0.0, 1e-6);
    // Its base sits on the trunk's axis.
    sketch::Axis trunk = sketch::axisOf(t.branches[0].shape->outline);
    EXPECT_LT(glm::length(axis.points[0] - sketch::pointAt(trunk, bs.at(6).position)), 1e-6);
}

TEST(SketchFigures, Fig3_3OneCrossingCutsTwoErase)
{
    scene::Scene doc = sylva::sketch_testing::canvas();
    scene::EditHistory history;
    replay(doc, "scenes/scripts/sketch/fig3_3.json", history);
    const scene::Scene afterErase = doc;
    ASSERT_TRUE(history.undo(doc).ok);
    const scene::Scene afterCut = doc;
    ASSERT_TRUE(history.undo(doc).ok);
    const scene::Scene before = doc;

    auto b0 = branches(before), b1 = branches(afterCut), b2 = branches(afterErase);
    ASSERT_EQ(b0.size(), 8u);
    ASSERT_EQ(b1.size(), 7u);
    EXPECT_LT(b1.at(1).length, b0.at(1).length * 0.8);
    EXPECT_FALSE(b1.count(7)); // the child beyond the cut went
    ASSERT_TRUE(b1.count(6));  // the one below stays where it was, its position rescaled
    const double c = b1.at(1).length / b0.at(1).length;
    EXPECT_NEAR(b1.at(6).position, b0.at(6).position / c, 1e-3);
    const sketch::SketchTree &s0 = sketchOf(before), &s1 = sketchOf(afterCut);
    EXPECT_EQ(*s1.branches[size_t(sketch::findBranch(s1, 6))].shape, *s0.branches[size_t(sketch::findBranch(s0, 6))].shape);
    for (uint32_t id : {0u, 2u, 3u, 4u, 5u})
        EXPECT_EQ(*s1.branches[size_t(sketch::findBranch(s1, id))].shape, *s0.branches[size_t(sketch::findBranch(s0, id))].shape) << id;

    ASSERT_EQ(b2.size(), 6u);
    EXPECT_FALSE(b2.count(4)); // the zigzag crossed branch 4 three times
    for (uint32_t id : {0u, 1u, 2u, 3u, 5u, 6u})
        EXPECT_TRUE(b2.count(id)) << id;
}

// Weber-Penn's lengths for the trunk's predicted children: L_trunk * ratio * ShapeRatio(shape, r),
// ratio the longest existing child over the trunk, r = (1 - t) / (1 - t_lowest).
void expectTrunkPredictionShape(const scene::Scene& doc, sketch::CrownShape shape)
{
    auto bs = branches(doc);
    const double trunk = bs.at(0).length;
    double ratio = 0, lowest = 1;
    for (const BranchInfo* c : childrenOf(bs, 0)) {
        if (std::string(c->kind) == "predicted")
            continue;
        ratio = std::max(ratio, c->length / trunk);
        lowest = std::min(lowest, c->position);
    }
    auto predicted = childrenOf(bs, 0, "predicted");
    ASSERT_GE(predicted.size(), 3u);
    for (const BranchInfo* p : predicted) {
        EXPECT_GT(p->position, lowest);
        double r = (1 - p->position) / (1 - lowest);
        double expected = std::max(1e-3, trunk * ratio * sketch::shapeRatio(shape, r));
        EXPECT_NEAR(p->length, expected, 0.01 * expected) << sketch::shapeName(shape) << " branch " << p->id;
    }
}

TEST(SketchFigures, Fig3_4PredictThenPickAllWithALasso)
{
    scene::Scene doc = sylva::sketch_testing::canvas();
    scene::EditHistory history;
    replay(doc, "scenes/scripts/sketch/fig3_4.json", history);
    ASSERT_TRUE(history.undo(doc).ok);
    auto predictedState = branches(doc);
    EXPECT_EQ(childrenOf(predictedState, 0, "predicted").size(), 5u); // as many as the trunk has
    expectTrunkPredictionShape(doc, sketch::CrownShape::Conical);
    ASSERT_TRUE(history.redo(doc).ok);
    auto bs = branches(doc);
    EXPECT_EQ(childrenOf(bs, 0, "predicted").size(), 0u);
    EXPECT_EQ(childrenOf(bs, 0, "picked").size(), 5u);
}

TEST(SketchFigures, Fig3_5PickOneThePredictionsAreDrawnApart)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_5.json");
    auto bs = branches(doc);
    EXPECT_STREQ(bs.at(7).kind, "picked");
    EXPECT_EQ(childrenOf(bs, 0, "predicted").size(), 4u);
    scene::ExpandResult e = scene::expandScene(doc);
    ASSERT_EQ(e.trees.size(), 1u);
    growth::TreeResult r;
    growth::TreeBuilder().build(e.trees[0].spec, r);
    ASSERT_GT(r.predictedTubes, 0u);
    ASSERT_GT(r.predictedVertices, 0u);
    for (size_t v = 0; v < r.bark.vertices.size(); ++v)
        EXPECT_EQ(r.bark.vertices[v].position[3], v >= r.bark.vertices.size() - r.predictedVertices ? growth::kSuggestion : 0);
}

TEST(SketchFigures, Fig3_6DoubleClickingTheTrunkAgainCyclesTheEightShapes)
{
    scene::Scene doc = sylva::sketch_testing::canvas();
    scene::EditHistory history;
    replay(doc, "scenes/scripts/sketch/fig3_6.json", history);
    for (int i = 0; i < 8; ++i)
        ASSERT_TRUE(history.undo(doc).ok);
    sketch::CrownShape shape = sketch::CrownShape::Conical;
    for (int k = 0; k < 9; ++k) {
        EXPECT_EQ(sketchOf(doc).prediction.shape, shape) << k;
        expectTrunkPredictionShape(doc, shape);
        shape = sketch::nextShape(shape);
        if (k < 8) {
            ASSERT_TRUE(history.redo(doc).ok);
        }
    }
    EXPECT_EQ(sketchOf(doc).prediction.shape, sketch::CrownShape::Conical); // and back to the first
    // Seeded: the same document and the same clicks give the same branches.
    EXPECT_EQ(doc, replayed("scenes/scripts/sketch/fig3_6.json"));
}

TEST(SketchFigures, Fig3_8PredictOnAChildLassoAndPropagate)
{
    scene::Scene doc = replayed("scenes/scripts/sketch/fig3_8.json");
    auto bs = branches(doc);
    auto source = childrenOf(bs, 1);
    ASSERT_EQ(source.size(), 3u);
    for (uint32_t sibling : {2u, 3u, 4u, 5u}) {
        auto copies = childrenOf(bs, sibling);
        ASSERT_EQ(copies.size(), source.size()) << sibling;
        const double scale = bs.at(sibling).length / bs.at(1).length;
        for (size_t i = 0; i < copies.size(); ++i) {
            EXPECT_NEAR(copies[i]->position, source[i]->position, 1e-9);
            EXPECT_NEAR(copies[i]->length, source[i]->length * scale, 0.01 * source[i]->length * scale);
            EXPECT_STREQ(copies[i]->kind, "picked");
        }
    }
    // Leaves on every terminal branch.
    scene::ExpandResult e = scene::expandScene(doc);
    growth::TreeResult r;
    growth::TreeBuilder().build(e.trees[0].spec, r);
    size_t terminal = 0;
    for (const auto& [id, b] : bs)
        terminal += b.children == 0 && b.parent >= 0;
    EXPECT_EQ(r.leaves.size(), terminal * size_t(sketch::SketchLeaves{}.perBranch));
}

} // namespace

namespace {

double distanceToPolyline(const std::vector<glm::dvec2>& line, glm::dvec2 p, bool closed)
{
    double best = 1e300;
    const size_t n = line.size();
    for (size_t i = 0; i + (closed ? 0 : 1) < n; ++i) {
        glm::dvec2 a = line[i], b = line[(i + 1) % n], d = b - a;
        double u = std::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0, 1.0);
        best = std::min(best, glm::length(p - (a + u * d)));
    }
    return best;
}

std::vector<glm::dvec2> strokeOf(const scene::Scene& doc, const std::string& script, size_t command)
{
    scene::ScriptLoadResult s = scene::loadScript(source(script), doc);
    const auto* edit = std::get_if<scene::SketchEdit>(&s.script->steps[command].command);
    if (!edit || edit->points.empty()) {
        ADD_FAILURE() << "command " << command << " of " << script << " has no stroke";
        return {{0, 0}};
    }
    return edit->points;
}

TEST(SketchWishes, ATwigFromOneStrokeAndAnEnvelopeThatStretchesTheLimbs)
{
    const std::string script = "scenes/scripts/sketch/wishes.json";
    scene::Scene doc = sylva::sketch_testing::canvas();
    scene::EditHistory history;
    replay(doc, script, history);
    const scene::Scene fitted = doc;
    ASSERT_TRUE(history.undo(doc).ok);
    const scene::Scene spread = doc;
    ASSERT_TRUE(history.undo(doc).ok);
    const scene::Scene twig = doc;

    // The twig: one stroke, a child of the branch it starts on, half its parent's radius there,
    // tapering to 15%, lying on the stroke in the first view.
    const sketch::SketchTree& t = sketchOf(twig);
    const sketch::SketchBranch& b = t.branches.back();
    EXPECT_EQ(b.parent, 1u);
    sketch::Axis axis = sketch::axisOf(b.shape->outline);
    sketch::Axis parent = sketch::axisOf(t.branches[1].shape->outline);
    EXPECT_NEAR(axis.radius.front(), 0.5 * sketch::radiusAt(parent, b.position), 1e-9);
    EXPECT_NEAR(axis.radius.back(), 0.15 * axis.radius.front(), 1e-9);
    sketch::CameraModel view(*t.view);
    const std::vector<glm::dvec2> stroke = strokeOf(twig, script, 7);
    const glm::dvec2 shift = view.project(axis.points.front()) - stroke.front(); // the base snapped onto the branch
    EXPECT_LT(glm::length(shift), 3.0);
    for (glm::dvec3 p : axis.points)
        EXPECT_LT(distanceToPolyline(stroke, view.project(p) - shift, false), 0.5);

    // The envelope: every limb's tip on the polygon as the first view sees it, its radii unchanged,
    // and its children still on it.
    const std::vector<glm::dvec2> polygon = strokeOf(twig, script, 9);
    const sketch::SketchTree &before = sketchOf(spread), &after = sketchOf(fitted);
    for (uint32_t id = 1; id <= 5; ++id) {
        sketch::Axis was = sketch::axisOf(before.branches[id].shape->outline);
        sketch::Axis now = sketch::axisOf(after.branches[id].shape->outline);
        EXPECT_LT(distanceToPolyline(polygon, view.project(now.points.back()), true), 1.0) << id;
        EXPECT_GT(now.length(), was.length()) << id;
        EXPECT_NEAR(now.radius.front(), was.radius.front(), 1e-9) << id;
    }
    sketch::Axis limb = sketch::axisOf(after.branches[1].shape->outline);
    sketch::Axis child = sketch::axisOf(after.branches.back().shape->outline);
    EXPECT_LT(glm::length(child.points.front() - sketch::pointAt(limb, after.branches.back().position)), 1e-9);
}

} // namespace
