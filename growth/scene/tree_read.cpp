#include "expand.h"
#include "growth_param_json.h"
#include "growth_param_table.h"
#include "load_parts.h"
#include "paint_json.h"
#include "scene_json.h"
#include "sketch_json.h"
#include "terrain.h"
#include "tree_reader.h"

#include "growth/sketch/sketch_check.h"

#include <cmath>
#include <limits>
#include <set>

namespace scene {
namespace detail {
namespace {

Vec3 midpoint(const std::array<Vec3, 2>& line)
{
    return {0.5 * (line[0][0] + line[1][0]), 0.5 * (line[0][1] + line[1][1]), 0.5 * (line[0][2] + line[1][2])};
}

Vec3 topCentre(const Volume& v)
{
    if (const auto* f = std::get_if<Frustum>(&v.shape))
        return f->ct;
    return midpoint(std::get<Lines>(v.shape).top);
}

} // namespace

double length(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Normalizes in place, leaving a vector that is already unit length to the last bits untouched, so
// loading a saved scene gives back the same numbers. False for the zero vector.
bool normalizeKeepingUnit(Vec3& v)
{
    double len = length(v);
    if (!(len > 1e-12))
        return false;
    if (std::abs(len - 1.0) > 1e-12)
        for (double& c : v)
            c /= len;
    return true;
}

void TreeReader::readParams(const Json& obj, const std::string& ptr, GrowthParams& g)
{
    readGrowthParams(r_, obj, ptr, {.ranges = false, .budget = budget_}, g);
}

bool TreeReader::readVolume(const Json& j, const std::string& ptr, Volume& v)
{
    if (!r_.object(j, ptr, {"name", "kind", "parent", "cb", "ct", "wb", "wt", "lines", "attach"}, growthKeys()))
        return false;
    r_.optional(j, ptr, "name", v.name, [&](const Json& x, const std::string& p, std::string& n) { return r_.string(x, p, n); });
    r_.field(j, ptr, "kind", false, [&](const Json& x, const std::string& p) {
        std::string k;
        if (!r_.string(x, p, k))
            return false;
        if (k == "stacked")
            v.kind = VolumeKind::Stacked;
        else if (k == "independent")
            v.kind = VolumeKind::Independent;
        else {
            r_.error(p, "expected \"stacked\" or \"independent\", got \"" + k + "\"");
            return false;
        }
        return true;
    });
    r_.field(j, ptr, "parent", false, [&](const Json& x, const std::string& p) {
        int64_t parent = 0;
        if (!r_.integer(x, p, std::numeric_limits<int64_t>::min(), std::numeric_limits<int64_t>::max(), parent))
            return false;
        if (parent < 0 || parent > int64_t(kMaxTreeVolumes)) {
            r_.error(p, "dangling parent " + std::to_string(parent) + ": no volume has that index");
            return false;
        }
        v.parent = int(parent);
        return true;
    });
    bool generated = j.contains("cb") || j.contains("ct") || j.contains("wb") || j.contains("wt");
    bool drawn = j.contains("lines");
    if (generated && drawn) {
        r_.error(ptr, "give either cb, ct, wb, wt or lines, not both");
    } else if (!generated && !drawn) {
        r_.error(ptr, "needs a shape: cb, ct, wb, wt (generated) or lines (drawn)");
    } else if (generated) {
        Frustum f;
        bool cb = r_.field(j, ptr, "cb", true, [&](const Json& x, const std::string& p) { return r_.vec(x, p, kLocal, f.cb); });
        bool ct = r_.field(j, ptr, "ct", true, [&](const Json& x, const std::string& p) { return r_.vec(x, p, kLocal, f.ct); });
        r_.field(j, ptr, "wb", true, [&](const Json& x, const std::string& p) { return r_.number(x, p, kWidth, f.wb); });
        r_.field(j, ptr, "wt", true, [&](const Json& x, const std::string& p) { return r_.number(x, p, kWidth, f.wt); });
        if (cb && ct && f.cb == f.ct)
            r_.error(key(ptr, "ct"), "must differ from cb");
        v.shape = f;
    } else {
        Lines l;
        readLines(j["lines"], key(ptr, "lines"), l);
        v.shape = l;
    }
    r_.optional(j, ptr, "attach", v.attach, [&](const Json& x, const std::string& p, Vec3& a) { return r_.vec(x, p, kLocal, a); });
    readParams(j, ptr, v.params);
    return true;
}

void TreeReader::readLines(const Json& j, const std::string& ptr, Lines& l)
{
    if (!r_.object(j, ptr, {"bottom", "top", "planeNormal"}))
        return;
    auto segment = [&](const char* name, std::array<Vec3, 2>& out) {
        return r_.field(j, ptr, name, true, [&](const Json& x, const std::string& p) {
            if (!x.is_array() || x.size() != 2) {
                if (x.is_array())
                    r_.error(p, "expected 2 end points [[x,y,z],[x,y,z]], got " + std::to_string(x.size()));
                else
                    r_.wrongType(x, p, "2 end points [[x,y,z],[x,y,z]]");
                return false;
            }
            bool a = r_.vec(x[0], idx(p, 0), kLocal, out[0]);
            return r_.vec(x[1], idx(p, 1), kLocal, out[1]) && a;
        });
    };
    bool bottom = segment("bottom", l.bottom);
    bool top = segment("top", l.top);
    bool normal = r_.field(j, ptr, "planeNormal", true, [&](const Json& x, const std::string& p) {
        Vec3 n{};
        if (!r_.vec(x, p, kWorld, n))
            return false;
        double len = length(n);
        if (!(len > 1e-12) || std::abs(n[1]) > 1e-6 * len) {
            r_.error(p, "must be a horizontal (y = 0), non-zero vector: the drawing plane is vertical");
            return false;
        }
        normalizeKeepingUnit(n);
        l.planeNormal = n;
        return true;
    });
    if (!bottom || !top)
        return;
    Vec3 mb = midpoint(l.bottom);
    Vec3 mt = midpoint(l.top);
    Vec3 axis = {mt[0] - mb[0], mt[1] - mb[1], mt[2] - mb[2]};
    double h = length(axis);
    if (!(h > 1e-9)) {
        r_.error(ptr, "the bottom and top lines need distinct midpoints");
        return;
    }
    if (normal) {
        const Vec3& n = l.planeNormal;
        Vec3 c = {axis[1] * n[2] - axis[2] * n[1], axis[2] * n[0] - axis[0] * n[2], axis[0] * n[1] - axis[1] * n[0]};
        if (length(c) < 0.1 * h)
            r_.error(key(ptr, "planeNormal"), "nearly parallel to the volume's axis: draw the lines on the plane");
    }
}

// Kinds, parents and attach points of one tree's volumes (docs/growth_model.md).
void TreeReader::checkVolumeGraph(const std::vector<Volume>& vs, const std::vector<bool>& readOk, const std::string& ptr)
{
    const int n = int(vs.size());
    std::vector<int> stackedChild(vs.size(), -1);
    for (int i = 0; i < n; ++i) {
        if (!readOk[size_t(i)])
            continue;
        const Volume& v = vs[size_t(i)];
        std::string vp = idx(ptr, size_t(i));
        if (v.kind == VolumeKind::Independent && !v.attach)
            r_.error(key(vp, "attach"), "required for an independent volume");
        if (v.kind == VolumeKind::Stacked && v.attach)
            r_.error(key(vp, "attach"), "only independent volumes have an attach point");
        if (i == 0) {
            if (v.kind != VolumeKind::Stacked)
                r_.error(key(vp, "kind"), "volume 0 is the tree's root: it must be stacked");
            if (v.parent >= 0)
                r_.error(key(vp, "parent"), "volume 0 is the tree's root: it has no parent");
            continue;
        }
        if (v.parent < 0) {
            r_.error(key(vp, "parent"), "required: the index of an earlier volume");
            continue;
        }
        if (v.parent >= n) {
            r_.error(key(vp, "parent"), "dangling parent " + std::to_string(v.parent) + ": this tree has " +
                                            std::to_string(n) + " volumes");
            continue;
        }
        // Follow the chain; coming back to i is a cycle.
        std::string chain = std::to_string(i);
        bool cyclic = false;
        for (int cur = v.parent, steps = 0; cur >= 0 && cur < n && steps <= n; cur = vs[size_t(cur)].parent, ++steps) {
            chain += " -> " + std::to_string(cur);
            if (cur == i) {
                cyclic = true;
                break;
            }
        }
        if (cyclic) {
            r_.error(key(vp, "parent"), "cyclic parent chain " + chain);
            continue;
        }
        if (v.parent > i) {
            r_.error(key(vp, "parent"), "parent " + std::to_string(v.parent) + " must come earlier than volume " +
                                            std::to_string(i) + " (parents are listed before their children)");
            continue;
        }
        if (v.kind != VolumeKind::Stacked)
            continue;
        int& child = stackedChild[size_t(v.parent)];
        if (child >= 0) {
            r_.error(key(vp, "parent"), "volume " + std::to_string(v.parent) + " already has a stacked child (volume " +
                                            std::to_string(child) + "); stack this one on it or make it independent");
            continue;
        }
        child = i;
        if (readOk[size_t(v.parent)] && topCentre(v) == topCentre(vs[size_t(v.parent)]))
            r_.error(vp, "its top centre coincides with the top of volume " + std::to_string(v.parent) +
                             ", which it is stacked on");
    }
}

void TreeReader::checkGrowable(const std::vector<Volume>& vs, const std::string& ptr)
{
    // validateSpec() names no volume: grow the list one volume at a time and the first refusal is
    // that volume's (at most kMaxTreeVolumes of them, so the repeats cost nothing).
    const std::vector<growth::Volume> grown = toGrowthVolumes(vs);
    growth::TreeSpec spec;
    for (size_t i = 0; i < grown.size(); ++i) {
        spec.volumes.push_back(grown[i]);
        if (const char* problem = growth::validateSpec(spec)) {
            r_.error(idx(ptr, i), std::string("the grower cannot take this volume: ") + problem);
            return;
        }
    }
}

bool TreeReader::readTree(const Json& j, const std::string& ptr, Tree& t, bool& idOk)
{
    if (!r_.object(j, ptr, {"id", "position", "seed", "rotation", "scale", "species", "volumes", "sketch", "age"}))
        return false;
    idOk = r_.field(j, ptr, "id", true, [&](const Json& v, const std::string& p) { return r_.u32(v, p, t.id); });
    r_.field(j, ptr, "position", true, [&](const Json& v, const std::string& p) {
        if (!r_.vec(v, p, kWorld, t.position))
            return false;
        if (!onTerrain(terrain_, t.position[0], t.position[1])) {
            r_.error(p, "(" + num(t.position[0]) + ", " + num(t.position[1]) + ") is off the " +
                            num(terrain_.size[0]) + " x " + num(terrain_.size[1]) + " m terrain");
            return false;
        }
        return true;
    });
    r_.optU64(j, ptr, "seed", t.seed);
    r_.optNumber(j, ptr, "rotation", {-360, 360}, t.rotation);
    r_.optNumber(j, ptr, "scale", {0, 100, true}, t.scale);
    r_.field(j, ptr, "species", false, [&](const Json& v, const std::string& p) {
        std::string s;
        if (!r_.string(v, p, s))
            return false;
        if (!species_.count(s)) {
            r_.error(p, "unknown species \"" + s + "\"");
            return false;
        }
        t.species = s;
        return true;
    });
    r_.field(j, ptr, "volumes", false, [&](const Json& v, const std::string& p) {
        if (!r_.array(v, p, "a tree", kMaxTreeVolumes, "volumes"))
            return false;
        t.volumes.resize(v.size());
        std::vector<bool> ok(v.size());
        const size_t errorsBefore = r_.errorCount();
        for (size_t i = 0; i < v.size(); ++i)
            ok[i] = readVolume(v[i], idx(p, i), t.volumes[i]);
        checkVolumeGraph(t.volumes, ok, p);
        if (r_.errorCount() == errorsBefore)
            checkGrowable(t.volumes, p);
        return true;
    });
    r_.field(j, ptr, "sketch", false, [&](const Json& v, const std::string& p) {
        if (!sketches_) {
            r_.error(p, "sketched trees need format version 2");
            return false;
        }
        // Volumes may go with a sketch (they grow a crown from its branches, docs/sketch-model.md); a
        // species may not.
        if (j.contains("species")) {
            r_.error(p, "a sketched tree has no species (its own volumes may go with it)");
            return false;
        }
        sketch::SketchTree sk;
        if (!readSketch(r_, v, p, sk))
            return false;
        t.sketch = std::move(sk);
        return true;
    });
    if (!j.contains("volumes") && !j.contains("species") && !j.contains("sketch"))
        r_.error(ptr, "needs a species, volumes or a sketch");
    r_.optNumber(j, ptr, "age", kAge, t.age);
    if (j.contains("age") && (j.contains("volumes") || j.contains("sketch")))
        r_.error(key(ptr, "age"), "only a tree grown from its species has an age (own volumes have their size)");
    return true;
}


} // namespace detail

using detail::Reader;

TreeCheck checkTree(const Scene& scene, const Tree& tree, const std::string& fileName, const std::string& pointer)
{
    TreeCheck check;
    try {
        std::set<std::string> species;
        for (const Species& sp : scene.species)
            species.insert(sp.name);
        Reader r(fileName, check.errors);
        Tree t;
        bool idOk = false;
        // A sketch is checked apart: its numbers go through JSON unchanged, and writing thousands of
        // branches out and back for every edit would cost more than the edit.
        detail::TreeReader(r, scene.branchBudget, scene.terrain, species).readTree(detail::treeJson(tree, false), pointer, t, idOk);
        // The same tree as the Document holds it now was checked when it got there: its unchanged
        // outlines need no second look.
        const sketch::SketchTree* before = nullptr;
        for (const Tree& old : scene.trees)
            if (old.id == tree.id && old.sketch)
                before = &*old.sketch;
        if (tree.sketch)
            if (sketch::SketchProblem p = sketch::checkSketch(*tree.sketch, before); !p.ok())
                check.errors.push_back({fileName, pointer + "/sketch" + p.pointer, p.reason});
        if (check.errors.empty()) {
            t.sketch = tree.sketch;
            check.tree = std::move(t);
        }
    } catch (const TooManyErrors&) { // the errors so far are the result
    } catch (const std::exception& e) {
        check.errors.push_back({fileName, pointer, std::string("internal error while checking: ") + e.what()});
    }
    return check;
}

} // namespace scene
