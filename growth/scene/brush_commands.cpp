#include "brush_commands.h"

#include "expand.h"
#include "paint.h"
#include "paint_json.h"
#include "scene_load.h"

#include "growth/rng.h"

#include <algorithm>
#include <limits>

namespace scene {
namespace detail {
namespace {

bool fail(ApplyResult& result, const ApplyOptions& options, const std::string& field, std::string reason)
{
    result.error = {options.file, options.pointer + field, std::move(reason)};
    return false;
}

// The stroke as saving and loading it back gives it, or the loader's first complaint.
std::optional<Stroke> checkedStroke(const Scene& scene, const Stroke& stroke, const ApplyOptions& options, ApplyResult& result)
{
    std::set<std::string> species;
    for (const Species& sp : scene.species)
        species.insert(sp.name);
    std::vector<LoadError> errors;
    Reader r(options.file, errors);
    Stroke s;
    const Json j(strokeJson(stroke)); // non-finite numbers stay numbers, so the reader reports their range
    readStroke(r, j, options.pointer + "/stroke", {scene.terrain, species}, s);
    if (!errors.empty()) {
        result.error = errors[0];
        return std::nullopt;
    }
    return s;
}

// Whether a new paint stroke's ids are all free: no scatter's or other stroke's range overlaps them and
// no explicit tree holds one that the stroke does not exclude.
bool idsFree(const Scene& scene, const Stroke& s, const ApplyOptions& options, ApplyResult& result)
{
    const int64_t n = paintDarts(s);
    if (n <= 0)
        return true;
    const uint64_t first = s.firstId, last = first + uint64_t(n) - 1;
    auto overlap = [&](uint64_t a, uint64_t b) { return a <= last && first <= b; };
    const std::string ids = "its ids " + std::to_string(first) + ".." + std::to_string(last);
    for (size_t i = 0; i < scene.scatter.size(); ++i) {
        const Scatter& sc = scene.scatter[i];
        if (sc.count > 0 && overlap(sc.firstId, uint64_t(sc.firstId) + uint64_t(sc.count) - 1))
            return fail(result, options, "/stroke/firstId", ids + " overlap those of /scatter/" + std::to_string(i));
    }
    for (size_t i = 0; i < scene.paint.size(); ++i) {
        const int64_t m = paintDarts(scene.paint[i]);
        if (m > 0 && overlap(scene.paint[i].firstId, uint64_t(scene.paint[i].firstId) + uint64_t(m) - 1))
            return fail(result, options, "/stroke/firstId", ids + " overlap those of /paint/" + std::to_string(i));
    }
    for (const Tree& t : scene.trees)
        if (t.id >= first && t.id <= last && !std::binary_search(s.exclude.begin(), s.exclude.end(), t.id))
            return fail(result, options, "/stroke/firstId", ids + " include explicit tree " + std::to_string(t.id));
    return true;
}

// The whole paint list's bounds, as the loader checks them, with `s` appended.
bool withinTotals(const Scene& scene, const Stroke& s, const ApplyOptions& options, ApplyResult& result)
{
    if (scene.paint.size() + 1 > kMaxStrokes)
        return fail(result, options, "", "a scene has at most " + std::to_string(kMaxStrokes) + " strokes");
    size_t points = s.path.size();
    int64_t darts = paintDarts(s);
    for (const Stroke& other : scene.paint) {
        points += other.path.size();
        darts += paintDarts(other);
    }
    if (points > kMaxPaintPoints)
        return fail(result, options, "/stroke/path", "the strokes would have " + std::to_string(points) +
                                                         " path points in all: at most " + std::to_string(kMaxPaintPoints));
    if (darts > kMaxPaintDarts)
        return fail(result, options, "/stroke/density", "the paint strokes would throw " + std::to_string(darts) +
                                                            " darts in all: at most " + std::to_string(kMaxPaintDarts));
    return true;
}

} // namespace

void excludeFromStroke(Scene& scene, size_t stroke, uint32_t id, Revert& revert)
{
    std::vector<uint32_t>& ex = scene.paint[stroke].exclude;
    revert.steps.push_back({Revert::Step::Kind::Restore, stroke, {}, {}, [stroke, old = ex](Scene& s) {
                                s.paint[stroke].exclude = old;
                            }});
    ex.insert(std::lower_bound(ex.begin(), ex.end(), id), id);
}

bool applyBrushStroke(Scene& scene, const BrushStroke& c, const ApplyOptions& options, ApplyResult& result)
{
    std::optional<Stroke> s = checkedStroke(scene, c.stroke, options, result);
    if (!s || !withinTotals(scene, *s, options, result) || (s->kind == StrokeKind::Paint && !idsFree(scene, *s, options, result)))
        return false;
    const size_t before = scene.paint.size();
    scene.paint.push_back(std::move(*s));
    result.revert.steps.push_back({Revert::Step::Kind::Restore, before, {}, {}, [before](Scene& sc) { sc.paint.resize(before); }});
    return true;
}

bool applyPlaceTree(Scene& scene, const PlaceTree& c, const ApplyOptions& options, ApplyResult& result)
{
    if (!c.position && !c.rotation && !c.scale)
        return fail(result, options, "", "give a position, rotation or scale");
    int index = -1;
    for (size_t i = 0; i < scene.trees.size() && index < 0; ++i)
        if (scene.trees[i].id == c.tree)
            index = int(i);
    std::vector<LoadError> errors;
    std::optional<PlacedTree> placed;
    if (index < 0) {
        placed = placedTree(scene, c.tree, options.file, errors);
        if (!placed || placed->excluded)
            return fail(result, options, "/tree", errors.empty() ? "no tree with id " + std::to_string(c.tree) : errors[0].reason);
    }
    Tree t = index >= 0 ? scene.trees[size_t(index)] : *explicitTreeOf(scene, c.tree);
    if (c.position)
        t.position = *c.position;
    if (c.rotation)
        t.rotation = *c.rotation;
    if (c.scale)
        t.scale = *c.scale;
    const size_t slot = index >= 0 ? size_t(index) : scene.trees.size();
    TreeCheck check = checkTree(scene, t, options.file, "/trees/" + std::to_string(slot));
    if (!check.tree)
        return fail(result, options, "", "tree " + std::to_string(c.tree) + " would be invalid: " + check.errors[0].pointer +
                                             ": " + check.errors[0].reason);
    if (index >= 0) {
        result.revert.steps.push_back({Revert::Step::Kind::RestoreTree, slot, std::move(scene.trees[slot]), {}, {}});
        scene.trees[slot] = std::move(*check.tree);
        return true;
    }
    if (placed->scatter >= 0) {
        std::vector<uint32_t>& ex = scene.scatter[size_t(placed->scatter)].exclude;
        result.revert.steps.push_back({Revert::Step::Kind::RestoreExclude, size_t(placed->scatter), {}, ex, {}});
        ex.insert(std::lower_bound(ex.begin(), ex.end(), c.tree), c.tree);
    } else {
        excludeFromStroke(scene, size_t(placed->stroke), c.tree, result.revert);
    }
    scene.trees.push_back(std::move(*check.tree));
    result.revert.steps.push_back({Revert::Step::Kind::RemoveTree, slot, {}, {}, {}});
    return true;
}

} // namespace detail

std::optional<Tree> explicitTreeOf(const Scene& scene, uint32_t id)
{
    for (const Tree& t : scene.trees)
        if (t.id == id)
            return t;
    std::vector<LoadError> errors;
    std::optional<detail::PlacedTree> p = detail::placedTree(scene, id, {}, errors);
    if (!p || p->excluded)
        return std::nullopt;
    Tree t;
    t.id = id;
    t.position = p->position;
    t.species = p->species->name;
    if (p->seed != growth::hash64(scene.seed, id))
        t.seed = p->seed;
    return t;
}

std::optional<Tree> duplicateOf(const Scene& scene, uint32_t id, uint32_t newId)
{
    std::optional<Tree> t = explicitTreeOf(scene, id);
    if (t) {
        t->seed = treeSeed(scene, *t);
        t->id = newId;
    }
    return t;
}

} // namespace scene
