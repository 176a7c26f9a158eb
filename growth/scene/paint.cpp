#include "paint.h"

#include "placed_trees.h"
#include "placement_rules.h"
#include "scatter_plan.h"
#include "spacing_grid.h"
#include "swath.h"
#include "terrain.h"

#include "growth/rng.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scene {
namespace detail {
namespace {

constexpr uint64_t kDartSalt = 0xda27; // dart k of a paint stroke: Pcg32(hash64(stroke seed, 0xda27, k))

bool listed(const std::vector<uint32_t>& sorted, uint32_t id) { return std::binary_search(sorted.begin(), sorted.end(), id); }

bool inRange(uint32_t first, int64_t count, uint32_t id) { return id >= first && int64_t(id) - int64_t(first) < count; }

bool inScatter(const Scatter& sc, uint32_t id) { return inRange(sc.firstId, sc.count, id); }

// Uniform in [0, 1) from the top 53 bits of a hash: thinning's draw per tree.
double unitOf(uint64_t h) { return double(h >> 11) * (1.0 / 9007199254740992.0); }

int64_t darts(const Stroke& s, const Swath& swath)
{
    const double area = double(swath.cells().size()) * swath.cellSize() * swath.cellSize();
    return int64_t(std::floor(s.density * area / 10000.0 + 0.5));
}

// Explicit trees that take room from painting: those that replace no scattered or painted tree (an edited
// or moved tree's room is the one its scatter or stroke placed it in, so editing it moves no other tree).
std::vector<const Tree*> standAlone(const Scene& scene)
{
    std::vector<std::pair<uint32_t, int64_t>> ranges; // first id, count
    for (const Scatter& sc : scene.scatter)
        ranges.push_back({sc.firstId, sc.count});
    for (const Stroke& st : scene.paint)
        ranges.push_back({st.firstId, paintDarts(st)});
    std::vector<const Tree*> out;
    for (const Tree& t : scene.trees) {
        bool replaces = false;
        for (const auto& [first, count] : ranges)
            replaces = replaces || inRange(first, count, t.id);
        if (!replaces)
            out.push_back(&t);
    }
    return out;
}

class Painter {
public:
    Painter(const Scene& scene, const std::string& file, std::vector<LoadError>& errors)
        : scene_(scene), file_(file), errors_(errors), explicit_(standAlone(scene))
    {
        for (const Tree& t : scene.trees)
            explicitIds_.push_back(t.id);
        std::sort(explicitIds_.begin(), explicitIds_.end());
    }

    bool run(std::vector<PlacedTree>& trees)
    {
        for (size_t s = 0; s < scene_.paint.size(); ++s)
            if (!apply(s, trees))
                return false;
        return true;
    }

    // Erase, thin or reseed stroke s on the trees under it.
    void touch(size_t s, const Swath& swath, std::vector<PlacedTree>& trees) const
    {
        const Stroke& st = scene_.paint[s];
        const uint64_t seed = strokeSeed(scene_, s);
        std::vector<PlacedTree> kept;
        kept.reserve(trees.size());
        for (PlacedTree& t : trees) {
            // An edited tree (excluded, an explicit tree holding its id) stays as it is, room included.
            const bool edited = t.excluded && listed(explicitIds_, t.id);
            if (edited || !swath.contains(t.position[0], t.position[1])) {
                kept.push_back(t);
                continue;
            }
            if (st.kind == StrokeKind::Reseed)
                t.seed = growth::hash64(seed, t.id);
            const bool gone = st.kind == StrokeKind::Erase ||
                              (st.kind == StrokeKind::Thin && unitOf(growth::hash64(seed, t.id)) < st.fraction);
            if (!gone)
                kept.push_back(t);
        }
        trees = std::move(kept);
    }

private:
    bool apply(size_t s, std::vector<PlacedTree>& trees)
    {
        const Stroke& st = scene_.paint[s];
        Swath swath(st.path, st.radius);
        if (st.kind != StrokeKind::Paint) {
            touch(s, swath, trees);
            return true;
        }
        return paint(s, swath, trees);
    }

    bool paint(size_t s, const Swath& swath, std::vector<PlacedTree>& trees)
    {
        const Stroke& st = scene_.paint[s];
        std::vector<const Species*> species;
        double total = 0;
        for (const SpeciesWeight& w : st.species) {
            species.push_back(findSpecies(scene_, w.species));
            total += w.weight;
        }
        if (species.empty() || std::find(species.begin(), species.end(), nullptr) != species.end()) {
            errors_.push_back({file_, "/paint/" + std::to_string(s) + "/species", "names a species this scene does not have"});
            return false;
        }
        std::vector<SpeciesWeight> weights = st.species;
        orderBySeedName(weights, species);
        const double md = st.minDistance;
        const Vec2 lo{swath.lo()[0] - md, swath.lo()[1] - md}, hi{swath.hi()[0] + md, swath.hi()[1] + md};
        auto near = [&](const Vec2& p) { return p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1]; };
        const int64_t count = darts(st, swath);
        // The trees already there, and per species of the stroke those of it (clustering's parents).
        std::vector<std::vector<Vec2>> parents(species.size());
        std::vector<Vec2> there;
        auto parentOf = [&](const Species* sp, const Vec2& p) {
            for (size_t i = 0; i < species.size(); ++i)
                if (species[i] == sp)
                    parents[i].push_back(p);
        };
        for (const PlacedTree& t : trees)
            if (near(t.position)) {
                there.push_back(t.position);
                parentOf(t.species, t.position);
            }
        for (const Tree* t : explicit_)
            if (near(t->position)) {
                there.push_back(t->position);
                if (t->species && t->volumes.empty() && !t->sketch)
                    parentOf(findSpecies(scene_, *t->species), t->position);
            }
        SpacingGrid grid(lo, hi, md, there.size() + size_t(count));
        for (const Vec2& p : there)
            grid.add(p[0], p[1]);
        const uint64_t seed = strokeSeed(scene_, s);
        const auto& cells = swath.cells();
        const double c = swath.cellSize();
        for (int64_t k = 0; k < count; ++k) {
            growth::Pcg32 rng(growth::hash64(seed, kDartSalt, uint64_t(k)));
            const Dart d = drawDart(rng);
            const double cellU = double(rng.next()) * (1.0 / 4294967296.0);
            const size_t sp = pickWeighted(weights, total, d.species);
            Vec2 p;
            if (!clusterDart(*species[sp], d, parents[sp], md, p)) {
                const auto& cell = cells[std::min(cells.size() - 1, size_t(cellU * double(cells.size())))];
                p = {(double(cell[0]) + d.a) * c, (double(cell[1]) + d.b) * c};
            }
            if (!onTerrain(scene_.terrain, p[0], p[1]))
                continue;
            const double dist = swath.distance(p[0], p[1]);
            if (!(dist <= st.radius))
                continue;
            const double fade = st.falloff * st.radius;
            double keep = fade > 0 ? std::clamp((st.radius - dist) / fade, 0.0, 1.0) : 1.0;
            if (keep > 0 && species[sp]->placement)
                keep *= placementAcceptance(scene_, *species[sp]->placement, p[0], p[1]);
            if (!(d.keep < keep) || !grid.clear(p[0], p[1]))
                continue;
            grid.add(p[0], p[1]);
            parents[sp].push_back(p);
            PlacedTree t;
            t.id = uint32_t(uint64_t(st.firstId) + uint64_t(k));
            t.position = p;
            t.species = species[sp];
            t.seed = growth::hash64(scene_.seed, t.id);
            t.stroke = int(s);
            t.excluded = listed(st.exclude, t.id);
            trees.push_back(t);
        }
        return true;
    }

    const Scene& scene_;
    const std::string& file_;
    std::vector<LoadError>& errors_;
    std::vector<const Tree*> explicit_;
    std::vector<uint32_t> explicitIds_; // sorted
};

PlacedTree scatteredAt(const Scene& scene, size_t i, const ScatterPlan& plan, size_t k)
{
    const Scatter& sc = scene.scatter[i];
    PlacedTree t;
    t.id = uint32_t(sc.firstId + k);
    t.position = plan.points[k];
    t.species = plan.species[k];
    t.seed = growth::hash64(scene.seed, t.id);
    t.scatter = int(i);
    t.excluded = listed(sc.exclude, t.id);
    return t;
}

} // namespace

PlacedTrees placeTrees(const Scene& scene, const std::string& fileName, std::vector<LoadError>& errors)
{
    PlacedTrees out;
    bool ok = true;
    for (size_t i = 0; i < scene.scatter.size(); ++i) {
        ScatterPlan plan = planScatter(scene, i, fileName, errors);
        ok = ok && plan.ok;
        if (plan.ok)
            for (size_t k = 0; k < plan.points.size(); ++k)
                out.trees.push_back(scatteredAt(scene, i, plan, k));
    }
    if (!ok)
        return out;
    out.ok = Painter(scene, fileName, errors).run(out.trees);
    return out;
}

std::optional<PlacedTree> placedTree(const Scene& scene, uint32_t id, const std::string& fileName,
                                     std::vector<LoadError>& errors)
{
    for (size_t i = 0; i < scene.scatter.size(); ++i) {
        if (!inScatter(scene.scatter[i], id))
            continue;
        ScatterPlan plan = planScatter(scene, i, fileName, errors);
        if (!plan.ok)
            return std::nullopt;
        // Only erase, thin and reseed strokes change a scattered tree: paint strokes never remove one.
        std::vector<PlacedTree> one{scatteredAt(scene, i, plan, id - scene.scatter[i].firstId)};
        Painter painter(scene, fileName, errors);
        for (size_t s = 0; s < scene.paint.size() && !one.empty(); ++s)
            if (scene.paint[s].kind != StrokeKind::Paint)
                painter.touch(s, Swath(scene.paint[s].path, scene.paint[s].radius), one);
        return one.empty() ? std::nullopt : std::optional<PlacedTree>(one[0]);
    }
    if (strokeOf(scene, id) < 0)
        return std::nullopt;
    PlacedTrees all = placeTrees(scene, fileName, errors);
    for (const PlacedTree& t : all.trees)
        if (t.id == id)
            return t;
    return std::nullopt;
}

int strokeOf(const Scene& scene, uint32_t id)
{
    for (size_t s = 0; s < scene.paint.size(); ++s) {
        const Stroke& st = scene.paint[s];
        if (st.kind == StrokeKind::Paint && id >= st.firstId && inRange(st.firstId, paintDarts(st), id))
            return int(s);
    }
    return -1;
}

} // namespace detail

int64_t paintDarts(const Stroke& stroke)
{
    if (stroke.kind != StrokeKind::Paint || stroke.path.empty() || !(stroke.radius > 0))
        return 0;
    return detail::darts(stroke, detail::Swath(stroke.path, stroke.radius));
}

bool idTaken(const Scene& scene, uint32_t id)
{
    for (const Tree& t : scene.trees)
        if (t.id == id)
            return true;
    for (const Scatter& sc : scene.scatter)
        if (detail::inScatter(sc, id) && !detail::listed(sc.exclude, id))
            return true;
    const int s = detail::strokeOf(scene, id);
    return s >= 0 && !detail::listed(scene.paint[size_t(s)].exclude, id);
}

uint32_t nextFreeId(const Scene& scene)
{
    uint64_t next = 0;
    for (const Tree& t : scene.trees)
        next = std::max<uint64_t>(next, uint64_t(t.id) + 1);
    for (const Scatter& sc : scene.scatter)
        if (sc.count > 0)
            next = std::max<uint64_t>(next, uint64_t(sc.firstId) + uint64_t(sc.count));
    for (const Stroke& st : scene.paint)
        if (int64_t n = paintDarts(st); n > 0)
            next = std::max<uint64_t>(next, uint64_t(st.firstId) + uint64_t(n));
    return uint32_t(std::min<uint64_t>(next, std::numeric_limits<uint32_t>::max()));
}

} // namespace scene
