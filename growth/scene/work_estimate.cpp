#include "work_estimate.h"

#include "expand.h"
#include "paint.h"

#include "growth/bark_mesher.h"
#include "growth/leaves.h"
#include "growth/skeleton.h"

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdio>

namespace scene {
namespace {

// Counts saturate here, so that no product of the Document's maxima overflows.
constexpr uint64_t kSaturated = uint64_t(1) << 62;

uint64_t add(uint64_t a, uint64_t b) { return std::min(kSaturated, a + b); }
uint64_t mul(uint64_t a, uint64_t b) { return a == 0 || b == 0 ? 0 : (a > kSaturated / b ? kSaturated : a * b); }

// The grower's constants that bound a branch (growth/grower.cpp): internodes per branch by level, and
// per stack volume for a trunk; levels stop at 4 (maxLevel <= 4).
constexpr std::array<uint64_t, 5> kSegmentsByLevel = {12, 8, 5, 3, 3};
constexpr uint64_t kTrunkSegmentsPerVolume = 12;
constexpr int kLevels = 5;
// What the grower keeps per branch beyond its skeleton (TreeGrower's BranchState, padded) and per
// planned child (ChildPlan), and what the mesher keeps per branch and per node.
constexpr uint64_t kBranchStateBytes = 48;
constexpr uint64_t kPlanBytes = 16;
constexpr uint64_t kMesherBranchBytes = 12;
constexpr uint64_t kMesherNodeBytes = 13;
// Vectors grown by push_back or resize may hold up to twice what they use.
constexpr uint64_t kSlack = 2;

// What the branches of one tree add up to at most.
struct Counts {
    uint64_t branches = 0, nodes = 0, vertices = 0, barkTriangles = 0, leaves = 0, plans = 0;
};

// Bark of `count` branches of `segments` internodes with `sides` sides in all, meshed with the default
// bark options (bark_mesher.h): at most maxSubdivisions rings per internode, a ring of sides + 1
// vertices, a tip vertex, two triangles per side between rings and one per side to the tip.
struct Bark {
    uint64_t vertices = 0, triangles = 0;
};

Bark barkOf(uint64_t count, uint64_t segments, uint64_t sides)
{
    const uint64_t rings = 1 + segments * uint64_t(growth::BarkMeshOptions{}.maxSubdivisions);
    return {add(mul(rings, add(sides, count)), count), mul(2 * rings - 1, sides)};
}

uint64_t maxSides() { return uint64_t(growth::BarkMeshOptions{}.maxSides); }

// Adds `count` branches of `segments` internodes with at most maxSides sides each.
void addBark(Counts& c, uint64_t count, uint64_t segments)
{
    const Bark b = barkOf(count, segments, mul(count, maxSides()));
    c.branches = add(c.branches, count);
    c.nodes = add(c.nodes, mul(count, segments + 1));
    c.vertices = add(c.vertices, b.vertices);
    c.barkTriangles = add(c.barkTriangles, b.triangles);
}

// The children a branch of `level` in a volume with these parameters plans at most (TreeGrower::plan):
// secondBuds below level 2; deeper, floor(0.6 x drawn + carry) with the carry below 1.
uint64_t childrenAt(const GrowthParams& p, int level)
{
    if (level >= p.maxLevel)
        return 0;
    const int most = p.secondBuds.max;
    if (level <= 1 || most == 0)
        return uint64_t(most);
    return uint64_t(std::floor(0.6 * most)) + 1;
}

// What bounds one tree: the parameters of the volumes it may have, and its sketch.
struct TreeShape {
    std::vector<const GrowthParams*> volumes;
    uint64_t trunks = 1;                     // stack roots: volume 0 and the independent volumes
    const sketch::SketchTree* sketch = nullptr;
    int budget = 20000;
    double height = 0; // metres, at least the main stack's height (0: not known, sides not bounded by it)
};

// Level of each sketch branch (the trunk 0), by index; parents precede their children.
std::vector<int> sketchLevels(const sketch::SketchTree& s)
{
    std::vector<int> level(s.branches.size(), 0);
    const std::vector<int> index = sketch::indexById(s);
    for (size_t i = 0; i < s.branches.size(); ++i) {
        const uint32_t parent = s.branches[i].parent;
        if (parent < index.size() && index[parent] >= 0)
            level[i] = std::min(255, level[size_t(index[parent])] + 1);
    }
    return level;
}

// The sketch's own branches, as the sketch mesher makes them: one per drawn branch, a node per sample.
void addSketch(Counts& c, const sketch::SketchTree& s)
{
    for (const sketch::SketchBranch& b : s.branches)
        addBark(c, 1, std::max<uint64_t>(b.shape->outline.left.size(), 1) - 1);
    if (s.leaves)
        c.leaves = add(c.leaves, mul(s.branches.size(), uint64_t(std::max(0, s.leaves->perBranch))));
}

// Grown branches per level before the budget caps them, and the most children a branch of level L - 1
// plans (a trunk child belongs to whichever volume holds it: the largest over the tree's volumes).
struct Levels {
    std::array<uint64_t, kLevels> planned{};
    std::array<uint64_t, kLevels> perParent{};
};

// The trunks, 12 internodes per stack volume (each volume is in exactly one stack), and their children.
void addTrunks(Counts& c, Levels& l, const TreeShape& t)
{
    const uint64_t volumes = t.volumes.size();
    const uint64_t rings = t.trunks + volumes * kTrunkSegmentsPerVolume * uint64_t(growth::BarkMeshOptions{}.maxSubdivisions);
    c.branches = t.trunks;
    c.nodes = t.trunks + volumes * kTrunkSegmentsPerVolume;
    c.vertices = rings * (maxSides() + 1) + t.trunks;
    c.barkTriangles = (rings - t.trunks) * maxSides() * 2 + t.trunks * maxSides();
    for (const GrowthParams* p : t.volumes)
        l.planned[1] = add(l.planned[1], uint64_t(p->firstBuds.max));
    c.plans = l.planned[1];
}

// A sketch branch hosting a volume plans children as a grown branch of its level does.
void addSeedChildren(Levels& l, const TreeShape& t)
{
    for (int level : sketchLevels(*t.sketch)) {
        uint64_t most = 0;
        for (const GrowthParams* p : t.volumes)
            most = std::max(most, level < p->maxLevel ? uint64_t(p->secondBuds.max) : 0);
        if (level + 1 < kLevels)
            l.planned[size_t(level + 1)] = add(l.planned[size_t(level + 1)], most);
    }
}

// The grown branches below the trunks (or the seeds), `budgetLeft` of them at most.
//
// The budget stops sprouting once the skeleton holds `budget` branches: the costliest levels (the
// shallowest, with the most internodes) are assumed to take what it leaves.
//
// Sides: a branch gets ceil(2 pi r / sideLength) sides in [minSides, maxSides], r its base radius.
// The pipe model gives r = r1 sqrt(s / N), r1 = H / 80 the trunk's, s the branches of its subtree,
// N the tree's; the subtrees of one level are disjoint, so the sides of the n branches of a level add
// up to at most 3 n + (2 pi r1 / sideLength) sqrt(n) (Cauchy-Schwarz). Both that and maxSides per
// branch bound the bark; each figure takes the smaller.
void addLevels(Counts& c, const Levels& l, const TreeShape& t, uint64_t budgetLeft)
{
    uint64_t leavesPerBranch = 0;
    for (const GrowthParams* p : t.volumes)
        leavesPerBranch = std::max(leavesPerBranch, growth::leafBoundPerBranch(p->leaves.perBranch, p->leaves.perNode));
    const double sidesPerRoot = 2.0 * 3.14159265358979 * (t.height / 80.0) / double(growth::BarkMeshOptions{}.sideLength);
    Bark wide, thin;
    uint64_t left = budgetLeft;
    for (int level = 1; level < kLevels; ++level) {
        const uint64_t n = std::min(l.planned[size_t(level)], left);
        const uint64_t most = std::min(l.planned[size_t(level)], budgetLeft);
        const uint64_t segments = kSegmentsByLevel[size_t(level)];
        left -= n;
        const double extra = std::ceil(sidesPerRoot * std::sqrt(double(most)));
        const Bark w = barkOf(n, segments, mul(n, maxSides()));
        const Bark th = barkOf(n, segments, add(mul(n, 3), extra < 1e18 ? uint64_t(extra) : kSaturated));
        wide = {add(wide.vertices, w.vertices), add(wide.triangles, w.triangles)};
        thin = {add(thin.vertices, th.vertices), add(thin.triangles, th.triangles)};
        c.branches = add(c.branches, n);
        c.nodes = add(c.nodes, mul(n, segments + 1));
        c.leaves = add(c.leaves, mul(n, leavesPerBranch));
        if (level + 1 < kLevels)
            c.plans = add(c.plans, mul(n, l.perParent[size_t(level + 1)]));
    }
    const bool radiusKnown = !t.sketch && t.height > 0; // grown on a sketch: radii follow its branches
    c.vertices = add(c.vertices, radiusKnown ? std::min(wide.vertices, thin.vertices) : wide.vertices);
    c.barkTriangles = add(c.barkTriangles, radiusKnown ? std::min(wide.triangles, thin.triangles) : wide.triangles);
}

Counts countsOf(const TreeShape& t)
{
    Counts c;
    Levels l;
    for (int level = 1; level < kLevels; ++level)
        for (const GrowthParams* p : t.volumes)
            l.perParent[size_t(level)] = std::max(l.perParent[size_t(level)], childrenAt(*p, level - 1));
    uint64_t fixed = 0; // branches there whatever the budget: the sketch's, or the main trunk
    if (t.sketch) {
        addSketch(c, *t.sketch);
        fixed = t.sketch->branches.size();
        if (!t.volumes.empty())
            addSeedChildren(l, t);
    } else if (!t.volumes.empty()) {
        addTrunks(c, l, t);
        fixed = 1; // independent trunks count against the budget like any branch
    }
    for (int level = 2; level < kLevels; ++level)
        l.planned[size_t(level)] = add(l.planned[size_t(level)], mul(l.planned[size_t(level - 1)], l.perParent[size_t(level)]));
    addLevels(c, l, t, uint64_t(t.budget) > fixed ? uint64_t(t.budget) - fixed : 0);
    return c;
}

TreeWork workOf(const Counts& c, bool sketched)
{
    TreeWork w;
    w.branches = c.branches;
    w.leaves = c.leaves;
    w.vertices = add(c.vertices, mul(4, c.leaves));
    w.triangles = add(c.barkTriangles, mul(2, c.leaves));
    const uint64_t skeleton = add(mul(c.branches, sizeof(growth::Branch)), mul(c.nodes, sizeof(growth::Node)));
    const uint64_t bark = add(mul(c.vertices, sizeof(growth::BarkVertex)), mul(c.branches, sizeof(growth::BarkTube)));
    const uint64_t leaves = mul(c.leaves, sizeof(growth::LeafInstance));
    w.bytes = add(add(skeleton, bark), mul(kSlack, leaves));
    // The grower's skeleton, branch states and plans; the mesher's per-branch and per-node tables. A
    // sketched tree also keeps each branch's mesh in the sketch mesher and, with volumes, a copy of the
    // grown part before it is merged.
    uint64_t working = mul(kSlack, add(add(skeleton, mul(c.branches, kBranchStateBytes)), mul(c.plans, kPlanBytes)));
    working = add(working, add(mul(c.branches, kMesherBranchBytes), mul(c.nodes, kMesherNodeBytes)));
    if (sketched)
        working = add(working, mul(2, w.bytes));
    w.peakBytes = add(w.bytes, working);
    return w;
}

TreeWork max(const TreeWork& a, const TreeWork& b)
{
    return {std::max(a.branches, b.branches), std::max(a.leaves, b.leaves),       std::max(a.vertices, b.vertices),
            std::max(a.triangles, b.triangles), std::max(a.bytes, b.bytes), std::max(a.peakBytes, b.peakBytes)};
}

void accumulate(TreeWork& sum, const TreeWork& each, uint64_t times)
{
    sum.branches = add(sum.branches, mul(each.branches, times));
    sum.leaves = add(sum.leaves, mul(each.leaves, times));
    sum.vertices = add(sum.vertices, mul(each.vertices, times));
    sum.triangles = add(sum.triangles, mul(each.triangles, times));
    sum.bytes = add(sum.bytes, mul(each.bytes, times));
    sum.peakBytes = add(sum.peakBytes, mul(each.peakBytes, times));
}

// A species tree: its templates up to the largest stack count, stacked on one trunk (an age only
// lowers bud counts and sizes).
TreeWork speciesWork(const Species& s, int budget)
{
    TreeShape t;
    t.budget = budget;
    const size_t levels = std::min(s.volumes.size(), size_t(std::max(1, s.stackCount.max)));
    for (size_t k = 0; k < levels; ++k) {
        t.volumes.push_back(&s.volumes[k].params);
        t.height += s.volumes[k].height.max * (1 + 1e-6); // drawn in float: a hair above the largest
    }
    return workOf(countsOf(t), false);
}

// What expanding one tree with `volumes` volumes takes: its ExpandedTree (twice: the result vector
// grows by doubling) with its growth volumes, and its share of a scatter's plan (a point, a species and
// the Poisson grid's four cells and link).
uint64_t expandBytesOf(uint64_t volumes)
{
    return 2 * sizeof(ExpandedTree) + volumes * sizeof(growth::Volume) + sizeof(Vec2) + sizeof(void*) + 5 * sizeof(int32_t);
}

// A sketched tree's expansion also copies its sketch and, with volumes, every branch's nodes as seeds.
uint64_t sketchExpandBytes(const sketch::SketchTree& s, bool withVolumes)
{
    uint64_t b = sizeof(sketch::SketchTree) + s.branches.size() * sizeof(sketch::SketchBranch);
    if (withVolumes)
        for (const sketch::SketchBranch& br : s.branches)
            b = add(b, sizeof(growth::SeedBranch) + br.shape->outline.left.size() * sizeof(growth::Node));
    return b;
}

struct SpeciesInfo {
    TreeWork each;
    uint64_t expandEach = 0;
    bool used = false; // a scatter or stroke stands trees of it (its templates then grow once each)
};

class Estimator {
public:
    explicit Estimator(const Scene& scene) : scene_(scene)
    {
        for (const Species& s : scene.species)
            species_.push_back({speciesWork(s, scene.branchBudget),
                                expandBytesOf(std::min(s.volumes.size(), size_t(std::max(1, s.stackCount.max)))),
                                false});
    }

    WorkEstimate run()
    {
        for (size_t i = 0; i < scene_.trees.size(); ++i)
            explicitTree(i);
        for (size_t i = 0; i < scene_.scatter.size(); ++i) {
            const Scatter& sc = scene_.scatter[i];
            const uint64_t excluded = std::min<uint64_t>(sc.exclude.size(), uint64_t(std::max(0, sc.count)));
            placed("/scatter/" + std::to_string(i), uint64_t(std::max(0, sc.count)) - excluded, sc.species);
        }
        for (size_t i = 0; i < scene_.paint.size(); ++i) {
            const Stroke& st = scene_.paint[i];
            if (st.kind != StrokeKind::Paint)
                continue;
            const uint64_t darts = uint64_t(std::max<int64_t>(0, paintDarts(st)));
            placed("/paint/" + std::to_string(i), darts - std::min<uint64_t>(darts, st.exclude.size()), st.species);
        }
        for (size_t i = 0; i < scene_.species.size(); ++i)
            if (species_[i].used && scene_.species[i].variants > 0)
                part({"/species/" + std::to_string(i), "/species/" + std::to_string(i), 0,
                      uint64_t(scene_.species[i].variants), species_[i].each, 0});
        return std::move(out_);
    }

private:
    int speciesIndex(const std::string& name) const
    {
        for (size_t i = 0; i < scene_.species.size(); ++i)
            if (scene_.species[i].name == name)
                return int(i);
        return -1;
    }

    void explicitTree(size_t i)
    {
        const Tree& tree = scene_.trees[i];
        const std::string ptr = "/trees/" + std::to_string(i);
        if (tree.volumes.empty() && !tree.sketch) {
            const int s = tree.species ? speciesIndex(*tree.species) : -1;
            const TreeWork each = s >= 0 ? species_[size_t(s)].each : TreeWork{};
            part({ptr, s >= 0 ? "/species/" + std::to_string(s) : ptr, 1, 1, each,
                  s >= 0 ? species_[size_t(s)].expandEach : expandBytesOf(0)});
            return;
        }
        TreeShape t;
        t.budget = scene_.branchBudget;
        t.sketch = tree.sketch ? &*tree.sketch : nullptr;
        t.trunks = 1;
        for (const Volume& v : tree.volumes) {
            t.volumes.push_back(&v.params);
            t.trunks += v.kind == VolumeKind::Independent ? 1 : 0;
        }
        if (!t.sketch) // the heights as the grower sees them (a lines volume's is derived from its lines)
            for (const growth::Volume& g : toGrowthVolumes(tree.volumes))
                t.height += double(g.height) * (1 + 1e-6);
        const uint64_t expand = add(expandBytesOf(tree.volumes.size()),
                                    t.sketch ? sketchExpandBytes(*t.sketch, !tree.volumes.empty()) : 0);
        part({ptr, ptr, 1, 1, workOf(countsOf(t), t.sketch != nullptr), expand});
    }

    // Trees a scatter or paint stroke stands: each of one of its species. Unique species grow each
    // tree; a species with variants grows its templates once for the whole scene (its own part).
    void placed(const std::string& ptr, uint64_t trees, const std::vector<SpeciesWeight>& weights)
    {
        WorkPart p{ptr, ptr, trees, 0, {}, 0};
        TreeWork largestUnique;
        bool anyUnique = false;
        for (const SpeciesWeight& w : weights) {
            const int s = speciesIndex(w.species);
            if (s < 0)
                continue;
            const TreeWork& each = species_[size_t(s)].each;
            if (each.peakBytes >= p.each.peakBytes)
                p.treePointer = "/species/" + std::to_string(s);
            p.each = max(p.each, each);
            p.expandEach = std::max(p.expandEach, species_[size_t(s)].expandEach);
            species_[size_t(s)].used = true;
            if (scene_.species[size_t(s)].variants <= 0) {
                largestUnique = max(largestUnique, each);
                anyUnique = true;
            }
        }
        p.grown = anyUnique ? trees : 0;
        part(p, largestUnique);
    }

    // Adds a part: its trees to the totals, its grown results (each at most `grownEach`) to what is held.
    void part(const WorkPart& p) { part(p, p.each); }
    void part(const WorkPart& p, const TreeWork& grownEach)
    {
        out_.trees = add(out_.trees, p.trees);
        out_.expandBytes = add(out_.expandBytes, mul(p.trees, p.expandEach));
        out_.grown = add(out_.grown, p.grown);
        out_.perTree = max(out_.perTree, p.each);
        accumulate(out_.allTrees, p.each, p.trees);
        accumulate(out_.held, grownEach, p.grown);
        out_.parts.push_back(p);
    }

    const Scene& scene_;
    std::vector<SpeciesInfo> species_;
    WorkEstimate out_;
};

// 1234567 as "1234567"; bytes as "12.3 GiB", "45.6 MiB" or "789 bytes".
std::string bytes(uint64_t b)
{
    char buffer[48];
    if (b >= (uint64_t(1) << 30))
        std::snprintf(buffer, sizeof(buffer), "%.1f GiB", double(b) / double(uint64_t(1) << 30));
    else if (b >= (uint64_t(1) << 20))
        std::snprintf(buffer, sizeof(buffer), "%.1f MiB", double(b) / double(uint64_t(1) << 20));
    else
        std::snprintf(buffer, sizeof(buffer), "%" PRIu64 " bytes", b);
    return buffer;
}

std::string count(uint64_t n) { return n >= kSaturated ? "more than 4.6e18" : std::to_string(n); }

// The part that contributes most by `measure`.
template <class Measure>
const WorkPart& largest(const WorkEstimate& e, Measure measure)
{
    return *std::max_element(e.parts.begin(), e.parts.end(),
                             [&](const WorkPart& a, const WorkPart& b) { return measure(a) < measure(b); });
}

const char* what(const WorkPart& p)
{
    if (p.pointer.starts_with("/scatter/"))
        return "this scatter";
    if (p.pointer.starts_with("/paint/"))
        return "this paint stroke";
    if (p.pointer.starts_with("/species/"))
        return "this species' templates";
    return "this tree";
}

} // namespace

WorkEstimate estimateWork(const Scene& scene) { return Estimator(scene).run(); }

std::vector<LoadError> checkWork(const WorkEstimate& e, WorkUse use, const std::string& file, const WorkBudget& budget)
{
    std::vector<LoadError> errors;
    if (e.parts.empty())
        return errors;
    if (e.trees > budget.trees) {
        const WorkPart& p = largest(e, [](const WorkPart& q) { return q.trees; });
        errors.push_back({file, p.pointer + (p.pointer.starts_with("/scatter/") ? "/count" : ""),
                          std::string(what(p)) + " implies " + count(p.trees) + " trees; a scene may hold at most " +
                              std::to_string(budget.trees) + " trees (the whole scene implies " + count(e.trees) + ")"});
        return errors; // the other figures grow with the tree count: this is the one to fix first
    }
    if (e.expandBytes > budget.expandBytes) {
        const WorkPart& p = largest(e, [](const WorkPart& q) { return mul(q.trees, q.expandEach); });
        errors.push_back({file, p.pointer,
                          std::string(what(p)) + " takes up to " + bytes(mul(p.trees, p.expandEach)) +
                              " to expand; a scene may take at most " + bytes(budget.expandBytes) +
                              " (the whole scene takes up to " + bytes(e.expandBytes) + ")"});
        return errors;
    }
    if (use < WorkUse::GrowOne)
        return errors;
    if (e.perTree.peakBytes > budget.treeBytes) {
        const WorkPart& p = largest(e, [](const WorkPart& q) { return q.each.peakBytes; });
        errors.push_back({file, p.treePointer,
                          std::string(p.treePointer.starts_with("/species/") ? "a tree of this species" : "this tree") +
                              " may grow up to " + count(p.each.branches) + " branches and take " +
                              bytes(p.each.peakBytes) + " while it grows; one tree may take at most " +
                              bytes(budget.treeBytes) + " (lower branchBudget or the bud counts)"});
    }
    if (use < WorkUse::Stream)
        return errors;
    // Growing time: branches over the distinct results.
    uint64_t grownBranches = 0;
    for (const WorkPart& p : e.parts)
        grownBranches = add(grownBranches, mul(p.grown, p.each.branches));
    if (grownBranches > budget.grownBranches) {
        const WorkPart& p = largest(e, [](const WorkPart& q) { return mul(q.grown, q.each.branches); });
        errors.push_back({file, p.pointer,
                          std::string(what(p)) + " may grow up to " + count(mul(p.grown, p.each.branches)) +
                              " branches; a scene may grow at most " + std::to_string(budget.grownBranches) +
                              " branches (the whole scene may grow " + count(grownBranches) + ")"});
    }
    if (use == WorkUse::Hold && e.held.bytes > budget.heldBytes) {
        const WorkPart& p = largest(e, [](const WorkPart& q) { return mul(q.grown, q.each.bytes); });
        errors.push_back({file, p.pointer,
                          std::string(what(p)) + " may hold up to " + bytes(mul(p.grown, p.each.bytes)) +
                              " of grown trees; a scene may hold at most " + bytes(budget.heldBytes) +
                              " to render, view or export (the whole scene may hold " + bytes(e.held.bytes) +
                              "; sylva grow streams it)"});
    }
    return errors;
}

std::string describeWork(const WorkEstimate& e)
{
    return "estimate: " + count(e.trees) + " trees (" + count(e.grown) + " grown), at most " +
           count(e.allTrees.branches) + " branches, " + count(e.allTrees.triangles) + " triangles, " +
           bytes(e.held.bytes) + " of grown trees held, " + bytes(e.perTree.peakBytes) + " to grow the largest";
}

} // namespace scene
