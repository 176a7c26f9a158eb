#include "load_parts.h"
#include "paint.h"
#include "paint_json.h"
#include "swath.h"
#include "terrain.h"

#include <limits>

namespace scene::detail {
namespace {

constexpr const char* kKindNames[] = {"paint", "erase", "thin", "reseed"};

class StrokeReader {
public:
    StrokeReader(Reader& r, const StrokeContext& context) : r_(r), c_(context) {}

    bool read(const Json& j, const std::string& ptr, Stroke& s)
    {
        if (!j.is_object()) {
            r_.wrongType(j, ptr, "a stroke object");
            return false;
        }
        if (!r_.field(j, ptr, "kind", true, [&](const Json& v, const std::string& p) { return kind(v, p, s.kind); }))
            return false;
        switch (s.kind) {
        case StrokeKind::Paint:
            r_.object(j, ptr, {"kind", "path", "radius", "falloff", "density", "minDistance", "species", "firstId", "seed", "exclude"});
            break;
        case StrokeKind::Erase:
            r_.object(j, ptr, {"kind", "path", "radius"});
            break;
        case StrokeKind::Thin:
            r_.object(j, ptr, {"kind", "path", "radius", "fraction", "seed"});
            break;
        case StrokeKind::Reseed:
            r_.object(j, ptr, {"kind", "path", "radius", "seed"});
            break;
        }
        bool pathOk = r_.field(j, ptr, "path", true, [&](const Json& v, const std::string& p) { return path(v, p, s.path); });
        bool radiusOk = r_.field(j, ptr, "radius", true,
                                 [&](const Json& v, const std::string& p) { return r_.number(v, p, {0, 1000, true}, s.radius); });
        if (pathOk && radiusOk && lengthInRadii(s.path, s.radius) > kMaxStrokeLengthInRadii) {
            r_.error(key(ptr, "path"), "is " + num(lengthInRadii(s.path, s.radius)) + " radii long: at most " +
                                           num(kMaxStrokeLengthInRadii) + " (split the stroke or widen it)");
            pathOk = false;
        }
        r_.optU64(j, ptr, "seed", s.seed);
        r_.optNumber(j, ptr, "fraction", {0, 1, true}, s.fraction);
        if (s.kind == StrokeKind::Paint)
            readPaint(j, ptr, pathOk && radiusOk, s);
        return true;
    }

private:
    bool kind(const Json& v, const std::string& p, StrokeKind& out)
    {
        std::string k;
        if (!r_.string(v, p, k))
            return false;
        for (size_t i = 0; i < std::size(kKindNames); ++i)
            if (k == kKindNames[i]) {
                out = StrokeKind(i);
                return true;
            }
        r_.error(p, "expected \"paint\", \"erase\", \"thin\" or \"reseed\", got \"" + k + "\"");
        return false;
    }

    bool path(const Json& v, const std::string& p, std::vector<Vec2>& out)
    {
        if (!r_.array(v, p, "a stroke", kMaxPathPoints, "path points"))
            return false;
        bool ok = true;
        out.resize(v.size());
        for (size_t i = 0; i < v.size(); ++i) {
            if (!r_.vec(v[i], idx(p, i), kWorld, out[i])) {
                ok = false;
            } else if (!onTerrain(c_.terrain, out[i][0], out[i][1])) {
                // Appended piece by piece: GCC 12 warns (-Wrestrict) on "(" + std::string&& when inlined.
                std::string where("(");
                where += num(out[i][0]) + ", " + num(out[i][1]) + ") is off the " + num(c_.terrain.size[0]) + " x " +
                         num(c_.terrain.size[1]) + " m terrain";
                r_.error(idx(p, i), std::move(where));
                ok = false;
            }
        }
        return ok;
    }

    void readPaint(const Json& j, const std::string& ptr, bool shapeOk, Stroke& s)
    {
        r_.optNumber(j, ptr, "falloff", {0, 1}, s.falloff);
        bool densityOk = r_.field(j, ptr, "density", true,
                                  [&](const Json& v, const std::string& p) { return r_.number(v, p, {0, 10000, true}, s.density); });
        r_.field(j, ptr, "minDistance", true,
                 [&](const Json& v, const std::string& p) { return r_.number(v, p, {0, 1000, true}, s.minDistance); });
        r_.field(j, ptr, "species", true, [&](const Json& v, const std::string& p) { return weights(v, p, s.species); });
        bool firstOk = r_.field(j, ptr, "firstId", true, [&](const Json& v, const std::string& p) { return r_.u32(v, p, s.firstId); });
        int64_t darts = -1;
        if (shapeOk && densityOk) {
            darts = paintDarts(s);
            if (darts > kMaxStrokeDarts) {
                r_.error(key(ptr, "density"), "the stroke would throw " + std::to_string(darts) + " darts (density x area): at most " +
                                                  std::to_string(kMaxStrokeDarts) + "; lower the density or shorten the stroke");
                darts = -1;
            } else if (firstOk && darts > 0 && uint64_t(s.firstId) + uint64_t(darts) - 1 > std::numeric_limits<uint32_t>::max()) {
                r_.error(key(ptr, "firstId"), "ids " + std::to_string(s.firstId) + " + " + std::to_string(darts) +
                                                  " darts run past 4294967295");
                darts = -1;
            }
        }
        r_.field(j, ptr, "exclude", false, [&](const Json& v, const std::string& p) {
            return exclude(v, p, firstOk && darts >= 0 ? darts : -1, s);
        });
    }

    bool weights(const Json& v, const std::string& p, std::vector<SpeciesWeight>& out)
    {
        if (!v.is_object()) {
            r_.wrongType(v, p, "an object of species weights");
            return false;
        }
        if (v.empty()) {
            r_.error(p, "needs at least one species");
            return false;
        }
        for (const auto& [name, weight] : v.items()) {
            const std::string wp = key(p, name);
            double w = 0;
            bool ok = r_.number(weight, wp, {0, 1e6, true}, w);
            if (!c_.species.count(name)) {
                r_.error(wp, "unknown species \"" + name + "\"");
                ok = false;
            }
            if (ok)
                out.push_back({name, w});
        }
        return true;
    }

    // `darts` < 0: the id range is not known, so ids are not checked against it.
    bool exclude(const Json& v, const std::string& p, int64_t darts, Stroke& s)
    {
        return readExcludeIds(r_, v, p, [&](uint32_t id) {
            if (darts < 0 || (id >= s.firstId && int64_t(id) - int64_t(s.firstId) < darts))
                return std::string();
            return "tree id " + std::to_string(id) + " is not one of this stroke's ids " +
                   (darts > 0 ? std::to_string(s.firstId) + ".." + std::to_string(int64_t(s.firstId) + darts - 1)
                              : std::string("(it throws no darts)"));
        }, s.exclude);
    }

    Reader& r_;
    const StrokeContext& c_;
};

} // namespace

bool readStroke(Reader& r, const Json& j, const std::string& ptr, const StrokeContext& context, Stroke& s)
{
    return StrokeReader(r, context).read(j, ptr, s);
}

bool readPlacement(Reader& r, const Json& j, const std::string& ptr, Placement& p)
{
    if (!r.object(j, ptr, {"altitude", "slope", "moisture", "softEdge", "clustering"}))
        return false;
    r.optional(j, ptr, "altitude", p.altitude, [&](const Json& v, const std::string& q, Range& x) { return r.range(v, q, kWorld, x); });
    r.optional(j, ptr, "slope", p.slope, [&](const Json& v, const std::string& q, Range& x) { return r.range(v, q, {0, 90}, x); });
    r.optNumber(j, ptr, "moisture", {-1, 1}, p.moisture);
    r.optNumber(j, ptr, "softEdge", {0, 0.5}, p.softEdge);
    r.optNumber(j, ptr, "clustering", {0, 1}, p.clustering);
    return true;
}

} // namespace scene::detail
