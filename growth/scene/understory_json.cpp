#include "understory_json.h"

#include <algorithm>

namespace scene::detail {
namespace {

bool validLayerName(const std::string& s)
{
    if (s.empty() || s.size() > 64)
        return false;
    return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; });
}

bool readKind(Reader& r, const Json& v, const std::string& p, CoverKind& kind)
{
    std::string s;
    if (!r.string(v, p, s))
        return false;
    if (s != "grass" && s != "shrub") {
        r.error(p, "must be \"grass\" or \"shrub\", got \"" + s + "\"");
        return false;
    }
    kind = s == "grass" ? CoverKind::Grass : CoverKind::Shrub;
    return true;
}

} // namespace

bool readCoverStroke(Reader& r, const Json& j, const std::string& ptr, CoverStroke& s)
{
    if (!r.object(j, ptr, {"mode", "path", "radius", "falloff"}))
        return false;
    bool ok = r.field(j, ptr, "mode", true, [&](const Json& v, const std::string& p) {
        std::string m;
        if (!r.string(v, p, m))
            return false;
        if (m != "add" && m != "remove") {
            r.error(p, "must be \"add\" or \"remove\", got \"" + m + "\"");
            return false;
        }
        s.remove = m == "remove";
        return true;
    });
    ok = r.field(j, ptr, "path", true, [&](const Json& v, const std::string& p) {
             if (!r.array(v, p, "a stroke's path", kMaxStrokePoints, "points"))
                 return false;
             bool all = true;
             for (size_t i = 0; i < v.size(); ++i) {
                 std::array<double, 2> pt{};
                 all = r.vec(v[i], idx(p, i), kWorld, pt) && all;
                 s.path.push_back(pt);
             }
             return all;
         }) && ok;
    ok = r.field(j, ptr, "radius", true, [&](const Json& v, const std::string& p) {
             return r.number(v, p, {0, 10000, true}, s.radius);
         }) && ok;
    ok = r.optNumber(j, ptr, "falloff", kUnit, s.falloff) && ok;
    return ok;
}

bool readLayerName(Reader& r, const Json& v, const std::string& p, std::string& name)
{
    if (!r.string(v, p, name))
        return false;
    if (!validLayerName(name)) {
        r.error(p, "layer names are 1-64 characters of A-Z a-z 0-9 _ -, got \"" + name + "\"");
        return false;
    }
    return true;
}

namespace {

bool readHeight(Reader& r, const Json& v, const std::string& p, std::array<double, 2>& h)
{
    Range range;
    if (!r.range(v, p, {0, 10, true}, range))
        return false;
    h = {range.min, range.max};
    return true;
}

} // namespace

bool readUnderstoryLayer(Reader& r, const Json& j, const std::string& ptr, const std::vector<UnderstoryLayer>& others,
                         UnderstoryLayer& l)
{
    const size_t errors = r.errorCount();
    if (!r.object(j, ptr, {"name", "kind", "density", "height", "width", "color", "colorJitter", "cover", "maxSlope",
                           "shade", "patchSize", "patchCover", "seed", "strokes"}))
        return false;
    r.field(j, ptr, "name", true, [&](const Json& v, const std::string& p) {
        if (!readLayerName(r, v, p, l.name))
            return false;
        for (const UnderstoryLayer& other : others)
            if (other.name == l.name) {
                r.error(p, "duplicate understory layer name \"" + l.name + "\"");
                return false;
            }
        return true;
    });
    r.field(j, ptr, "kind", true, [&](const Json& v, const std::string& p) { return readKind(r, v, p, l.kind); });
    r.optNumber(j, ptr, "density", {0, 100, true}, l.density);
    r.field(j, ptr, "height", false, [&](const Json& v, const std::string& p) { return readHeight(r, v, p, l.height); });
    r.optNumber(j, ptr, "width", {0, 10, true}, l.width);
    r.field(j, ptr, "color", false, [&](const Json& v, const std::string& p) { return r.vec(v, p, kUnit, l.color); });
    r.optNumber(j, ptr, "colorJitter", kUnit, l.colorJitter);
    r.optNumber(j, ptr, "cover", kUnit, l.cover);
    r.optNumber(j, ptr, "maxSlope", {0, 90}, l.maxSlope);
    r.optNumber(j, ptr, "shade", kUnit, l.shade);
    r.optNumber(j, ptr, "patchSize", {0, 10000}, l.patchSize);
    r.optNumber(j, ptr, "patchCover", {0, 1, true}, l.patchCover);
    r.optU64(j, ptr, "seed", l.seed);
    r.field(j, ptr, "strokes", false, [&](const Json& v, const std::string& p) {
        if (!v.is_array()) {
            r.wrongType(v, p, "an array of strokes");
            return false;
        }
        if (v.size() > kMaxStrokes) {
            r.error(p, "a layer has at most " + std::to_string(kMaxStrokes) + " strokes, got " + std::to_string(v.size()));
            return false;
        }
        for (size_t i = 0; i < v.size(); ++i) {
            CoverStroke s;
            if (readCoverStroke(r, v[i], idx(p, i), s))
                l.strokes.push_back(std::move(s));
        }
        return true;
    });
    return r.errorCount() == errors;
}

std::optional<std::string> tuftBoundError(const std::vector<UnderstoryLayer>& layers, const Terrain& terrain)
{
    // Placement makes at most density x area tufts a layer (cover, patches and strokes only thin it).
    double area = terrain.size[0] * terrain.size[1], tufts = 0;
    for (const UnderstoryLayer& l : layers)
        tufts += l.density * area;
    if (tufts <= kMaxTufts)
        return std::nullopt;
    return "the layers' densities over the " + num(terrain.size[0]) + " x " + num(terrain.size[1]) + " m terrain allow " +
           num(std::round(tufts)) + " tufts, more than the " + num(kMaxTufts) + " the understory may hold";
}

bool readUnderstory(Reader& r, const Json& j, const std::string& ptr, const Terrain& terrain,
                    std::vector<UnderstoryLayer>& out)
{
    if (!j.is_array()) {
        r.wrongType(j, ptr, "an array of understory layers");
        return false;
    }
    if (j.size() > kMaxUnderstoryLayers) {
        r.error(ptr, "the understory has at most " + std::to_string(kMaxUnderstoryLayers) + " layers, got " +
                         std::to_string(j.size()));
        return false;
    }
    for (size_t i = 0; i < j.size(); ++i) {
        UnderstoryLayer l;
        readUnderstoryLayer(r, j[i], idx(ptr, i), out, l);
        out.push_back(std::move(l));
    }
    if (std::optional<std::string> bound = tuftBoundError(out, terrain)) {
        r.error(ptr, *bound);
        return false;
    }
    return true;
}

namespace {

OrderedJson pointsJson(const std::vector<std::array<double, 2>>& path)
{
    OrderedJson a = OrderedJson::array();
    for (const auto& pt : path)
        a.push_back(vecJson(pt));
    return a;
}

} // namespace

OrderedJson coverStrokeJson(const CoverStroke& s)
{
    OrderedJson j = OrderedJson::object();
    j["mode"] = s.remove ? "remove" : "add";
    j["path"] = pointsJson(s.path);
    j["radius"] = s.radius;
    if (s.falloff != CoverStroke{}.falloff)
        j["falloff"] = s.falloff;
    return j;
}

OrderedJson understoryLayerJson(const UnderstoryLayer& l)
{
    const UnderstoryLayer d;
    OrderedJson o = OrderedJson::object();
    o["name"] = l.name;
    o["kind"] = l.kind == CoverKind::Grass ? "grass" : "shrub";
    auto number = [&](const char* k, double v, double def) {
        if (v != def)
            o[k] = v;
    };
    number("density", l.density, d.density);
    if (l.height != d.height)
        o["height"] = minMaxJson(Range{l.height[0], l.height[1]});
    number("width", l.width, d.width);
    if (l.color != d.color)
        o["color"] = vecJson(l.color);
    number("colorJitter", l.colorJitter, d.colorJitter);
    number("cover", l.cover, d.cover);
    number("maxSlope", l.maxSlope, d.maxSlope);
    number("shade", l.shade, d.shade);
    number("patchSize", l.patchSize, d.patchSize);
    number("patchCover", l.patchCover, d.patchCover);
    if (l.seed)
        o["seed"] = *l.seed;
    if (!l.strokes.empty()) {
        OrderedJson ss = OrderedJson::array();
        for (const CoverStroke& s : l.strokes)
            ss.push_back(coverStrokeJson(s));
        o["strokes"] = std::move(ss);
    }
    return o;
}

OrderedJson understoryJson(const std::vector<UnderstoryLayer>& layers)
{
    OrderedJson a = OrderedJson::array();
    for (const UnderstoryLayer& l : layers)
        a.push_back(understoryLayerJson(l));
    return a;
}

} // namespace scene::detail
