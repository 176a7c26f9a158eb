#include "terrain_json.h"

#include <iterator>

namespace scene::detail {
namespace {

constexpr const char* kKindNames[] = {"raise", "lower", "smooth", "flatten"};
static_assert(std::size(kKindNames) == size_t(TerrainEditKind::Flatten) + 1, "one name per TerrainEditKind");

constexpr Bounds kRadius = {0, 1000, true};
constexpr Bounds kRaise = {0, 1000, true}; // metres, raise and lower
constexpr Bounds kBlend = {0, 1, true};    // a fraction, smooth and flatten
constexpr Bounds kFalloff = {0, 1};

bool readKind(Reader& r, const Json& v, const std::string& p, TerrainEditKind& out)
{
    std::string name;
    if (!r.string(v, p, name))
        return false;
    for (size_t k = 0; k < std::size(kKindNames); ++k)
        if (name == kKindNames[k]) {
            out = TerrainEditKind(k);
            return true;
        }
    r.error(p, "unknown edit kind \"" + name + "\" (expected raise, lower, smooth or flatten)");
    return false;
}

bool readPath(Reader& r, const Json& v, const std::string& p, std::vector<Vec2>& out)
{
    if (!r.array(v, p, "a terrain edit", kMaxEditPoints, "path points"))
        return false;
    bool ok = true;
    out.resize(v.size());
    for (size_t i = 0; i < v.size(); ++i)
        ok = r.vec(v[i], idx(p, i), kWorld, out[i]) && ok;
    return ok;
}

} // namespace

const char* terrainEditKindName(TerrainEditKind kind) { return kKindNames[size_t(kind)]; }

bool readTerrainEdit(Reader& r, const Json& j, const std::string& ptr, TerrainEdit& out)
{
    if (!r.object(j, ptr, {"kind", "path", "radius", "strength", "falloff"}))
        return false;
    TerrainEdit e;
    bool kindOk = r.field(j, ptr, "kind", true, [&](const Json& v, const std::string& p) { return readKind(r, v, p, e.kind); });
    bool ok = r.field(j, ptr, "path", true, [&](const Json& v, const std::string& p) { return readPath(r, v, p, e.path); });
    ok = r.optNumber(j, ptr, "radius", kRadius, e.radius) && ok;
    // The strength's meaning, and so its range, depends on the kind.
    const bool metres = e.kind == TerrainEditKind::Raise || e.kind == TerrainEditKind::Lower;
    if (kindOk)
        ok = r.optNumber(j, ptr, "strength", metres ? kRaise : kBlend, e.strength) && ok;
    ok = r.optNumber(j, ptr, "falloff", kFalloff, e.falloff) && ok;
    if (ok && kindOk)
        out = std::move(e);
    return ok && kindOk;
}

bool readTerrain(Reader& r, const Json& j, const std::string& ptr, Terrain& t)
{
    if (!r.object(j, ptr, {"size", "height", "featureSize", "seed", "resolution", "edits"}))
        return false;
    r.field(j, ptr, "size", false, [&](const Json& v, const std::string& p) { return r.vec(v, p, kTerrainSize, t.size); });
    r.optNumber(j, ptr, "height", kTerrainHeight, t.height);
    r.optNumber(j, ptr, "featureSize", kFeatureSize, t.featureSize);
    r.optU64(j, ptr, "seed", t.seed);
    r.optNumber(j, ptr, "resolution", kResolution, t.resolution);
    r.field(j, ptr, "edits", false, [&](const Json& v, const std::string& p) {
        if (!v.is_array()) {
            r.wrongType(v, p, "an array of terrain edits");
            return false;
        }
        if (v.size() > kMaxTerrainEdits) {
            r.error(p, "a terrain has at most " + std::to_string(kMaxTerrainEdits) + " edits, got " + std::to_string(v.size()));
            return false;
        }
        t.edits.clear();
        for (size_t i = 0; i < v.size(); ++i) {
            TerrainEdit e;
            if (readTerrainEdit(r, v[i], idx(p, i), e))
                t.edits.push_back(std::move(e));
        }
        return true;
    });
    return true;
}

OrderedJson terrainEditJson(const TerrainEdit& e)
{
    OrderedJson o = OrderedJson::object();
    o["kind"] = terrainEditKindName(e.kind);
    OrderedJson path = OrderedJson::array();
    for (const Vec2& p : e.path)
        path.push_back(vecJson(p));
    o["path"] = std::move(path);
    o["radius"] = e.radius;
    o["strength"] = e.strength;
    if (e.falloff != TerrainEdit{}.falloff)
        o["falloff"] = e.falloff;
    return o;
}

OrderedJson terrainJson(const Terrain& t)
{
    OrderedJson o = OrderedJson::object();
    o["size"] = vecJson(t.size);
    o["height"] = t.height;
    o["featureSize"] = t.featureSize;
    if (t.seed)
        o["seed"] = *t.seed;
    if (t.resolution != Terrain{}.resolution)
        o["resolution"] = t.resolution;
    if (!t.edits.empty()) {
        OrderedJson edits = OrderedJson::array();
        for (const TerrainEdit& e : t.edits)
            edits.push_back(terrainEditJson(e));
        o["edits"] = std::move(edits);
    }
    return o;
}

} // namespace scene::detail
