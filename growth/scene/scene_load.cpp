#include "scene_load.h"

#include "expand.h"
#include "json_reader.h"
#include "scene_json.h"
#include "terrain.h"
#include "tree_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

namespace scene {
namespace {

using detail::Bounds;
using detail::escapePointer;
using detail::idx;
using detail::Json;
using detail::key;
using detail::kLocal;
using detail::kUnit;
using detail::kWidth;
using detail::kWorld;
using detail::num;
using detail::Reader;

constexpr int kFormatVersion = 1;
constexpr int kMaxBudget = 1000000;
constexpr size_t kMaxTreeVolumes = 64;
constexpr size_t kMaxTemplates = 16;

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

bool validName(const std::string& s)
{
    if (s.empty() || s.size() > 64)
        return false;
    for (char c : s) {
        bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
        if (!ok)
            return false;
    }
    return true;
}

const std::initializer_list<std::string_view> kGrowthKeys = {
    "firstBuds", "secondBuds", "branchAngle", "phyllotaxis", "azimuthJitter", "crownStart",
    "gravitropism", "phototropism", "lengthRatio", "maxLevel", "forces", "leaves"};

// The growth parameters present in obj (its other keys are checked by the caller).
void readGrowth(Reader& r, const Json& obj, const std::string& ptr, bool tropismRanges, int budget, GrowthParams& g)
{
    auto budgeted = [&](const char* name, int hi, IntRange& out) {
        r.field(obj, ptr, name, false, [&](const Json& v, const std::string& p) {
            if (!r.intRange(v, p, 0, hi, out))
                return false;
            if (out.max > budget)
                r.error(p, std::string(name) + " max " + std::to_string(out.max) + " exceeds the branch budget " +
                               std::to_string(budget));
            return true;
        });
    };
    budgeted("firstBuds", kMaxBudget, g.firstBuds);
    budgeted("secondBuds", 1000, g.secondBuds);
    r.field(obj, ptr, "branchAngle", false, [&](const Json& v, const std::string& p) {
        if (!r.object(v, p, {"bottom", "top", "jitter"}))
            return false;
        r.optNumber(v, p, "bottom", {0, 180}, g.branchAngle.bottom);
        r.optNumber(v, p, "top", {0, 180}, g.branchAngle.top);
        r.optNumber(v, p, "jitter", {0, 90}, g.branchAngle.jitter);
        return true;
    });
    r.optNumber(obj, ptr, "phyllotaxis", {0, 360}, g.phyllotaxis);
    r.optNumber(obj, ptr, "azimuthJitter", {0, 180}, g.azimuthJitter);
    r.optNumber(obj, ptr, "crownStart", {0, 1, false, true}, g.crownStart);
    auto tropism = [&](const char* name, Bounds b, Range& out) {
        r.field(obj, ptr, name, false, [&](const Json& v, const std::string& p) {
            if (tropismRanges)
                return r.range(v, p, b, out);
            double x = 0;
            if (!r.number(v, p, b, x))
                return false;
            out = {x, x};
            return true;
        });
    };
    tropism("gravitropism", {-1, 1}, g.gravitropism);
    tropism("phototropism", {0, 1}, g.phototropism);
    r.optNumber(obj, ptr, "lengthRatio", {0, 2, true}, g.lengthRatio);
    r.field(obj, ptr, "maxLevel", false,
            [&](const Json& v, const std::string& p) { return r.integer(v, p, 1, 4, g.maxLevel); });
    r.field(obj, ptr, "forces", false, [&](const Json& v, const std::string& p) {
        if (!r.object(v, p, {"slope", "tilt", "offset", "inclination", "a0", "a1"}))
            return false;
        r.optNumber(v, p, "slope", {0, 10}, g.forces.slope);
        r.optNumber(v, p, "tilt", {0, 10}, g.forces.tilt);
        r.optNumber(v, p, "offset", {0, 10}, g.forces.offset);
        r.optNumber(v, p, "inclination", {0, 10}, g.forces.inclination);
        r.optNumber(v, p, "a0", {0, 100, true}, g.forces.a0);
        r.optNumber(v, p, "a1", {0, 100}, g.forces.a1);
        return true;
    });
    r.field(obj, ptr, "leaves", false, [&](const Json& v, const std::string& p) {
        if (!r.object(v, p, {"perBranch", "size", "color", "colorJitter"}))
            return false;
        r.field(v, p, "perBranch", false,
                [&](const Json& x, const std::string& q) { return r.integer(x, q, 0, 256, g.leaves.perBranch); });
        r.optNumber(v, p, "size", {0, 5, true}, g.leaves.size);
        r.field(v, p, "color", false, [&](const Json& x, const std::string& q) { return r.vec(x, q, kUnit, g.leaves.color); });
        r.optNumber(v, p, "colorJitter", kUnit, g.leaves.colorJitter);
        return true;
    });
}

bool readTemplate(Reader& r, const Json& j, const std::string& ptr, int budget, VolumeTemplate& t)
{
    if (!r.object(j, ptr, {"height", "bottomWidth", "topWidth", "tilt"}, kGrowthKeys))
        return false;
    auto rangeField = [&](const char* name, bool required, Bounds b, Range& out) {
        r.field(j, ptr, name, required, [&](const Json& v, const std::string& p) { return r.range(v, p, b, out); });
    };
    rangeField("height", true, {0, 200, true}, t.height);
    rangeField("bottomWidth", true, kWidth, t.bottomWidth);
    rangeField("topWidth", true, kWidth, t.topWidth);
    rangeField("tilt", false, {0, 60}, t.tilt);
    readGrowth(r, j, ptr, true, budget, t.params);
    return true;
}

// The body of a species (inline in a scene, or under "species" in a preset file).
bool readSpeciesBody(Reader& r, const Json& j, const std::string& ptr, int budget, Species& s)
{
    if (!r.object(j, ptr, {"name", "variants", "stackCount", "volumes", "bark"}))
        return false;
    r.field(j, ptr, "name", true, [&](const Json& v, const std::string& p) {
        if (!r.string(v, p, s.name))
            return false;
        if (!validName(s.name)) {
            r.error(p, "species names are 1-64 characters of A-Z a-z 0-9 _ -, got \"" + s.name + "\"");
            return false;
        }
        return true;
    });
    r.field(j, ptr, "variants", false, [&](const Json& v, const std::string& p) { return r.integer(v, p, 0, 4096, s.variants); });
    bool stackOk = r.field(j, ptr, "stackCount", false,
                           [&](const Json& v, const std::string& p) { return r.intRange(v, p, 1, 16, s.stackCount); });
    bool volumesOk = r.field(j, ptr, "volumes", true, [&](const Json& v, const std::string& p) {
        if (!v.is_array()) {
            r.wrongType(v, p, "an array of volume templates");
            return false;
        }
        if (v.empty() || v.size() > kMaxTemplates) {
            r.error(p, "a species has 1 to 16 volume templates, got " + std::to_string(v.size()));
            return false;
        }
        bool ok = true;
        s.volumes.resize(v.size());
        for (size_t i = 0; i < v.size(); ++i)
            ok = readTemplate(r, v[i], idx(p, i), budget, s.volumes[i]) && ok;
        return ok;
    });
    if (stackOk && volumesOk && size_t(s.stackCount.max) > s.volumes.size())
        r.error(key(ptr, "stackCount"), "max " + std::to_string(s.stackCount.max) + " exceeds the " +
                                            std::to_string(s.volumes.size()) + " volume templates");
    r.field(j, ptr, "bark", false, [&](const Json& v, const std::string& p) {
        if (!r.object(v, p, {"color"}))
            return false;
        r.field(v, p, "color", false, [&](const Json& x, const std::string& q) { return r.vec(x, q, kUnit, s.bark.color); });
        return true;
    });
    return true;
}

// Checks "format" and "version" of a file; false (after reporting) when the rest cannot be read.
bool readHeader(Reader& r, const Json& root, std::string_view format)
{
    if (!root.is_object()) {
        r.error("", std::string("expected a JSON object at the top level, got ") + root.type_name());
        return false;
    }
    bool ok = r.field(root, "", "format", true, [&](const Json& v, const std::string& p) {
        std::string f;
        if (!r.string(v, p, f))
            return false;
        if (f != format) {
            r.error(p, "expected \"" + std::string(format) + "\", got \"" + f + "\"");
            return false;
        }
        return true;
    });
    if (!ok)
        return false;
    return r.field(root, "", "version", true, [&](const Json& v, const std::string& p) {
        if (!v.is_number_integer()) {
            r.wrongType(v, p, "an integer");
            return false;
        }
        if (v.is_number_unsigned() ? v.get<uint64_t>() != uint64_t(kFormatVersion) : true) {
            std::string n = v.is_number_unsigned() ? std::to_string(v.get<uint64_t>()) : std::to_string(v.get<int64_t>());
            r.error(p, "unsupported version " + n + " (this Sylva reads " + std::to_string(kFormatVersion) + ")");
            return false;
        }
        return true;
    });
}

} // namespace

namespace detail {

const std::initializer_list<std::string_view>& growthKeys() { return kGrowthKeys; }

void TreeReader::readParams(const Json& obj, const std::string& ptr, GrowthParams& g)
{
    readGrowth(r_, obj, ptr, false, budget_, g);
}

bool TreeReader::readVolume(const Json& j, const std::string& ptr, Volume& v)
{
    if (!r_.object(j, ptr, {"name", "kind", "parent", "cb", "ct", "wb", "wt", "lines", "attach"}, kGrowthKeys))
        return false;
    r_.field(j, ptr, "name", false, [&](const Json& x, const std::string& p) {
        std::string n;
        if (!r_.string(x, p, n))
            return false;
        v.name = n;
        return true;
    });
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
    r_.field(j, ptr, "attach", false, [&](const Json& x, const std::string& p) {
        Vec3 a{};
        if (!r_.vec(x, p, kLocal, a))
            return false;
        v.attach = a;
        return true;
    });
    readGrowth(r_, j, ptr, false, budget_, v.params);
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

// Kinds, parents and attach points of one tree's volumes (DESIGN.md section 2).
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

bool TreeReader::readTree(const Json& j, const std::string& ptr, Tree& t, bool& idOk)
{
    if (!r_.object(j, ptr, {"id", "position", "seed", "rotation", "scale", "species", "volumes"}))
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
    r_.field(j, ptr, "seed", false, [&](const Json& v, const std::string& p) {
        uint64_t s = 0;
        if (!r_.u64(v, p, s))
            return false;
        t.seed = s;
        return true;
    });
    r_.field(j, ptr, "rotation", false, [&](const Json& v, const std::string& p) {
        double a = 0;
        if (!r_.number(v, p, {-360, 360}, a))
            return false;
        t.rotation = a;
        return true;
    });
    r_.field(j, ptr, "scale", false, [&](const Json& v, const std::string& p) {
        double a = 0;
        if (!r_.number(v, p, {0, 100, true}, a))
            return false;
        t.scale = a;
        return true;
    });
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
        if (!v.is_array()) {
            r_.wrongType(v, p, "an array of volumes");
            return false;
        }
        if (v.empty() || v.size() > kMaxTreeVolumes) {
            r_.error(p, "a tree has 1 to 64 volumes, got " + std::to_string(v.size()));
            return false;
        }
        t.volumes.resize(v.size());
        std::vector<bool> ok(v.size());
        for (size_t i = 0; i < v.size(); ++i)
            ok[i] = readVolume(v[i], idx(p, i), t.volumes[i]);
        checkVolumeGraph(t.volumes, ok, p);
        return true;
    });
    if (!j.contains("volumes") && !j.contains("species"))
        r_.error(ptr, "needs a species or volumes");
    return true;
}

} // namespace detail

namespace {

class SceneReader {
public:
    SceneReader(std::string file, std::vector<LoadError>& errors)
        : r_(file, errors), errors_(errors), baseDir_(std::filesystem::path(file).parent_path())
    {
    }

    void read(const Json& root)
    {
        if (!readHeader(r_, root, "sylva-scene"))
            return;
        r_.object(root, "", {"format", "version", "seed", "branchBudget", "light", "terrain", "cameras", "species",
                             "trees", "scatter"});
        r_.field(root, "", "seed", false, [&](const Json& v, const std::string& p) { return r_.u64(v, p, scene_.seed); });
        r_.field(root, "", "branchBudget", false,
                 [&](const Json& v, const std::string& p) { return r_.integer(v, p, 1, kMaxBudget, scene_.branchBudget); });
        r_.field(root, "", "light", false, [&](const Json& v, const std::string& p) { return readLight(v, p); });
        r_.field(root, "", "terrain", false, [&](const Json& v, const std::string& p) { return readTerrain(v, p); });
        readArray(root, "cameras", [&](const Json& v, const std::string& p) { readCamera(v, p); });
        readArray(root, "species", [&](const Json& v, const std::string& p) { readSpecies(v, p); });
        readArray(root, "trees", [&](const Json& v, const std::string& p) { readTree(v, p); });
        readArray(root, "scatter", [&](const Json& v, const std::string& p) { readScatter(v, p); });
        checkIds();
    }

    Scene& scene() { return scene_; }

private:
    template <class F>
    void readArray(const Json& root, const char* name, F&& readOne)
    {
        r_.field(root, "", name, false, [&](const Json& v, const std::string& p) {
            if (!v.is_array()) {
                r_.wrongType(v, p, "an array");
                return false;
            }
            for (size_t i = 0; i < v.size(); ++i)
                readOne(v[i], idx(p, i));
            return true;
        });
    }

    bool readLight(const Json& j, const std::string& ptr)
    {
        if (!r_.object(j, ptr, {"direction"}))
            return false;
        r_.field(j, ptr, "direction", false, [&](const Json& v, const std::string& p) {
            Vec3 d{};
            if (!r_.vec(v, p, kWorld, d))
                return false;
            if (!normalizeKeepingUnit(d)) {
                r_.error(p, "must not be zero");
                return false;
            }
            scene_.light.direction = d;
            return true;
        });
        return true;
    }

    bool readTerrain(const Json& j, const std::string& ptr)
    {
        if (!r_.object(j, ptr, {"size", "height", "featureSize", "seed"}))
            return false;
        Terrain& t = scene_.terrain;
        r_.field(j, ptr, "size", false, [&](const Json& v, const std::string& p) { return r_.vec(v, p, {0, 100000, true}, t.size); });
        r_.optNumber(j, ptr, "height", {0, 1000}, t.height);
        r_.optNumber(j, ptr, "featureSize", {0, 100000, true}, t.featureSize);
        r_.field(j, ptr, "seed", false, [&](const Json& v, const std::string& p) {
            uint64_t s = 0;
            if (!r_.u64(v, p, s))
                return false;
            t.seed = s;
            return true;
        });
        return true;
    }

    void readCamera(const Json& j, const std::string& ptr)
    {
        if (!r_.object(j, ptr, {"name", "position", "target", "fovY"}))
            return;
        Camera c;
        r_.field(j, ptr, "name", true, [&](const Json& v, const std::string& p) {
            if (!r_.string(v, p, c.name))
                return false;
            if (c.name.empty()) {
                r_.error(p, "must not be empty");
                return false;
            }
            for (const Camera& other : scene_.cameras)
                if (other.name == c.name) {
                    r_.error(p, "duplicate camera name \"" + c.name + "\"");
                    return false;
                }
            return true;
        });
        bool pos = r_.field(j, ptr, "position", true, [&](const Json& v, const std::string& p) { return r_.vec(v, p, kWorld, c.position); });
        bool tgt = r_.field(j, ptr, "target", true, [&](const Json& v, const std::string& p) { return r_.vec(v, p, kWorld, c.target); });
        if (pos && tgt && c.position == c.target)
            r_.error(key(ptr, "target"), "must differ from position");
        r_.optNumber(j, ptr, "fovY", {1, 179, true, true}, c.fovY);
        scene_.cameras.push_back(std::move(c));
    }

    void readSpecies(const Json& j, const std::string& ptr)
    {
        Species s;
        if (j.is_object() && j.contains("preset")) {
            if (!r_.object(j, ptr, {"preset"}))
                return;
            std::string preset;
            if (!r_.string(j["preset"], key(ptr, "preset"), preset))
                return;
            if (preset.empty()) {
                r_.error(key(ptr, "preset"), "must not be empty");
                return;
            }
            if (!readPreset(preset, key(ptr, "preset"), s))
                return;
            s.preset = preset;
        } else if (!readSpeciesBody(r_, j, ptr, scene_.branchBudget, s)) {
            return;
        }
        if (!s.name.empty()) {
            if (findSpecies(scene_, s.name)) {
                r_.error(s.preset ? key(ptr, "preset") : key(ptr, "name"), "duplicate species name \"" + s.name + "\"");
                return;
            }
            declaredSpecies_.insert(s.name);
        }
        scene_.species.push_back(std::move(s));
    }

    bool readPreset(const std::string& preset, const std::string& ptr, Species& s)
    {
        std::filesystem::path path = (baseDir_ / preset).lexically_normal();
        std::string error;
        std::optional<std::string> text = detail::readFile(path.string(), error);
        if (!text) {
            r_.error(ptr, "preset " + path.string() + ": " + error);
            return false;
        }
        size_t before = errors_.size();
        detail::StrictParse parsed = detail::parseStrict(*text, path.string());
        errors_.insert(errors_.end(), parsed.errors.begin(), parsed.errors.end());
        if (!parsed.root)
            return false;
        Reader pr(path.string(), errors_);
        if (readHeader(pr, *parsed.root, "sylva-species")) {
            pr.object(*parsed.root, "", {"format", "version", "species"});
            pr.field(*parsed.root, "", "species", true, [&](const Json& v, const std::string& p) {
                return readSpeciesBody(pr, v, p, scene_.branchBudget, s);
            });
        }
        if (!s.name.empty())
            declaredSpecies_.insert(s.name);
        return errors_.size() == before;
    }

    void readTree(const Json& j, const std::string& ptr)
    {
        Tree t;
        bool idOk = false;
        if (!detail::TreeReader(r_, scene_.branchBudget, scene_.terrain, declaredSpecies_).readTree(j, ptr, t, idOk))
            return;
        if (idOk)
            explicitIds_.push_back({t.id, ptr});
        scene_.trees.push_back(std::move(t));
    }

    void readScatter(const Json& j, const std::string& ptr)
    {
        if (!r_.object(j, ptr, {"count", "seed", "firstId", "area", "minDistance", "species", "exclude"}))
            return;
        Scatter s;
        bool countOk = r_.field(j, ptr, "count", true, [&](const Json& v, const std::string& p) { return r_.integer(v, p, 0, 1000000, s.count); });
        bool firstOk = r_.field(j, ptr, "firstId", true, [&](const Json& v, const std::string& p) { return r_.u32(v, p, s.firstId); });
        r_.field(j, ptr, "seed", false, [&](const Json& v, const std::string& p) {
            uint64_t x = 0;
            if (!r_.u64(v, p, x))
                return false;
            s.seed = x;
            return true;
        });
        bool areaOk = r_.field(j, ptr, "area", false, [&](const Json& v, const std::string& p) {
            if (!r_.object(v, p, {"center", "size"}))
                return false;
            Area a;
            bool c = r_.field(v, p, "center", true, [&](const Json& x, const std::string& q) { return r_.vec(x, q, kWorld, a.center); });
            bool z = r_.field(v, p, "size", true, [&](const Json& x, const std::string& q) { return r_.vec(x, q, {0, 100000, true}, a.size); });
            if (!c || !z)
                return false;
            const Vec2& ts = scene_.terrain.size;
            if (std::abs(a.center[0]) + 0.5 * a.size[0] > 0.5 * ts[0] + 1e-9 ||
                std::abs(a.center[1]) + 0.5 * a.size[1] > 0.5 * ts[1] + 1e-9) {
                r_.error(p, "the area must lie on the " + num(ts[0]) + " x " + num(ts[1]) + " m terrain");
                return false;
            }
            s.area = a;
            return true;
        });
        bool distOk = r_.field(j, ptr, "minDistance", true,
                               [&](const Json& v, const std::string& p) { return r_.number(v, p, {0, 1000, true}, s.minDistance); });
        r_.field(j, ptr, "species", true, [&](const Json& v, const std::string& p) {
            if (!v.is_object()) {
                r_.wrongType(v, p, "an object of species weights");
                return false;
            }
            if (v.empty()) {
                r_.error(p, "needs at least one species");
                return false;
            }
            for (const auto& [name, weight] : v.items()) {
                std::string wp = key(p, name);
                double w = 0;
                bool ok = r_.number(weight, wp, {0, 1e6, true}, w);
                if (!declaredSpecies_.count(name)) {
                    r_.error(wp, "unknown species \"" + name + "\"");
                    ok = false;
                }
                if (ok)
                    s.species.push_back({name, w});
            }
            return true;
        });
        if (countOk && firstOk && s.count > 0 &&
            uint64_t(s.firstId) + uint64_t(s.count) - 1 > std::numeric_limits<uint32_t>::max())
            r_.error(key(ptr, "firstId"), "ids " + std::to_string(s.firstId) + " + " + std::to_string(s.count) +
                                              " trees run past 4294967295");
        if (countOk && distOk && areaOk) {
            Vec2 size = s.area ? s.area->size : scene_.terrain.size;
            double d = s.minDistance;
            // Hexagonal packing, the densest there is, puts one tree per d^2 * sqrt(3)/2.
            double most = size[0] * size[1] / (d * d * 0.8660254037844386);
            if (double(s.count) > most)
                r_.error(key(ptr, "count"), std::to_string(s.count) + " trees " + num(d) + " m apart cannot fit in " +
                                                num(size[0]) + " x " + num(size[1]) + " m (at most " +
                                                std::to_string(int64_t(most)) + ")");
        }
        r_.field(j, ptr, "exclude", false, [&](const Json& v, const std::string& p) {
            if (!v.is_array()) {
                r_.wrongType(v, p, "an array of tree ids");
                return false;
            }
            for (size_t i = 0; i < v.size(); ++i) {
                uint32_t id = 0;
                if (!r_.u32(v[i], idx(p, i), id))
                    continue;
                if (countOk && firstOk && (id < s.firstId || uint64_t(id) >= uint64_t(s.firstId) + uint64_t(s.count))) {
                    r_.error(idx(p, i), "tree id " + std::to_string(id) + " is not one of this scatter's ids " +
                                            std::to_string(s.firstId) + ".." +
                                            std::to_string(uint64_t(s.firstId) + uint64_t(s.count) - 1));
                    continue;
                }
                if (!s.exclude.empty() && id <= s.exclude.back()) {
                    r_.error(idx(p, i), "ids must be listed in increasing order without repeats, got " +
                                            std::to_string(id) + " after " + std::to_string(s.exclude.back()));
                    continue;
                }
                s.exclude.push_back(id);
            }
            return true;
        });
        if (countOk && firstOk && s.count > 0)
            scatterIds_.push_back({s.firstId, uint64_t(s.firstId) + uint64_t(s.count) - 1, ptr, s.exclude});
        scene_.scatter.push_back(std::move(s));
    }

    void checkIds()
    {
        std::map<uint32_t, std::string> seen;
        for (const auto& [id, ptr] : explicitIds_) {
            auto [it, inserted] = seen.emplace(id, ptr);
            if (!inserted) {
                r_.error(key(ptr, "id"), "duplicate tree id " + std::to_string(id) + " (also " + it->second + ")");
                continue;
            }
            for (const ScatterIds& s : scatterIds_)
                if (id >= s.first && id <= s.last && !std::binary_search(s.exclude.begin(), s.exclude.end(), id))
                    r_.error(key(ptr, "id"), "tree id " + std::to_string(id) + " is also given to a tree of " + s.ptr +
                                                 " (ids " + std::to_string(s.first) + ".." + std::to_string(s.last) +
                                                 "; list it in the scatter's \"exclude\" to replace that tree)");
        }
        for (size_t b = 0; b < scatterIds_.size(); ++b)
            for (size_t a = 0; a < b; ++a) {
                const ScatterIds& x = scatterIds_[a];
                const ScatterIds& y = scatterIds_[b];
                if (y.first <= x.last && x.first <= y.last)
                    r_.error(key(y.ptr, "firstId"), "ids " + std::to_string(y.first) + ".." + std::to_string(y.last) +
                                                        " overlap those of " + x.ptr + " (" + std::to_string(x.first) +
                                                        ".." + std::to_string(x.last) + ")");
            }
    }

    struct ScatterIds {
        uint64_t first;
        uint64_t last;
        std::string ptr;
        std::vector<uint32_t> exclude; // sorted
    };

    Reader r_;
    std::vector<LoadError>& errors_;
    std::filesystem::path baseDir_;
    Scene scene_;
    std::set<std::string> declaredSpecies_; // names of species read, even with errors (no cascades)
    std::vector<std::pair<uint32_t, std::string>> explicitIds_;
    std::vector<ScatterIds> scatterIds_;
};

LoadResult sceneFromRoot(const Json& root, const std::string& fileName, std::vector<LoadError> errors)
{
    LoadResult result;
    SceneReader reader(fileName, errors);
    reader.read(root);
    if (errors.empty())
        result.scene = std::move(reader.scene());
    result.errors = std::move(errors);
    return result;
}

SpeciesLoadResult speciesFromRoot(const Json& root, const std::string& fileName, std::vector<LoadError> errors)
{
    SpeciesLoadResult result;
    Reader r(fileName, errors);
    Species s;
    if (readHeader(r, root, "sylva-species")) {
        r.object(root, "", {"format", "version", "species"});
        r.field(root, "", "species", true,
                [&](const Json& v, const std::string& p) { return readSpeciesBody(r, v, p, kMaxBudget, s); });
    }
    if (errors.empty())
        result.species = std::move(s);
    result.errors = std::move(errors);
    return result;
}

template <class Result, class FromRoot>
Result parseWith(std::string_view text, const std::string& fileName, FromRoot fromRoot)
{
    try {
        detail::StrictParse parsed = detail::parseStrict(text, fileName);
        if (!parsed.root) {
            Result r;
            r.errors = std::move(parsed.errors);
            return r;
        }
        return fromRoot(*parsed.root, fileName, std::move(parsed.errors));
    } catch (const std::exception& e) {
        Result r;
        r.errors.push_back({fileName, "", std::string("internal error while loading: ") + e.what()});
        return r;
    }
}

} // namespace

LoadResult parseScene(std::string_view text, std::string fileName)
{
    return parseWith<LoadResult>(text, fileName, sceneFromRoot);
}

LoadResult loadScene(const std::filesystem::path& path)
{
    std::string error;
    std::optional<std::string> text = detail::readFile(path.string(), error);
    if (!text) {
        LoadResult r;
        r.errors.push_back({path.string(), "", error});
        return r;
    }
    return parseScene(*text, path.string());
}

SpeciesLoadResult parseSpeciesFile(std::string_view text, std::string fileName)
{
    return parseWith<SpeciesLoadResult>(text, fileName, speciesFromRoot);
}

SpeciesLoadResult loadSpeciesFile(const std::filesystem::path& path)
{
    std::string error;
    std::optional<std::string> text = detail::readFile(path.string(), error);
    if (!text) {
        SpeciesLoadResult r;
        r.errors.push_back({path.string(), "", error});
        return r;
    }
    return parseSpeciesFile(*text, path.string());
}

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
        detail::TreeReader(r, scene.branchBudget, scene.terrain, species).readTree(detail::treeJson(tree), pointer, t, idOk);
        if (check.errors.empty())
            check.tree = std::move(t);
    } catch (const std::exception& e) {
        check.errors.push_back({fileName, pointer, std::string("internal error while checking: ") + e.what()});
    }
    return check;
}

FileCheck checkFile(const std::filesystem::path& path)
{
    FileCheck check;
    const std::string file = path.string();
    std::string error;
    std::optional<std::string> text = detail::readFile(file, error);
    if (!text) {
        check.errors.push_back({file, "", error});
        return check;
    }
    detail::StrictParse parsed;
    try {
        parsed = detail::parseStrict(*text, file);
    } catch (const std::exception& e) {
        check.errors.push_back({file, "", std::string("internal error while loading: ") + e.what()});
        return check;
    }
    if (!parsed.root) {
        check.errors = std::move(parsed.errors);
        return check;
    }
    const Json& root = *parsed.root;
    if (root.is_object() && root.contains("format") && root["format"] == "sylva-species") {
        SpeciesLoadResult r = speciesFromRoot(root, file, std::move(parsed.errors));
        check.errors = std::move(r.errors);
        if (r.species)
            check.summary = "species preset \"" + r.species->name + "\", " + std::to_string(r.species->volumes.size()) +
                            " volume templates";
        return check;
    }
    LoadResult r = sceneFromRoot(root, file, std::move(parsed.errors));
    check.errors = std::move(r.errors);
    if (!r.scene)
        return check;
    ExpandResult e = expandScene(*r.scene, file);
    check.errors = std::move(e.errors);
    if (check.errors.empty())
        check.summary = "scene: " + std::to_string(r.scene->species.size()) + " species, " +
                        std::to_string(e.trees.size()) + " trees (" + std::to_string(r.scene->trees.size()) +
                        " explicit, " + std::to_string(e.trees.size() - r.scene->trees.size()) + " scattered)";
    return check;
}

} // namespace scene
