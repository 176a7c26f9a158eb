#include "paint_json.h"

namespace scene::detail {

OrderedJson strokeJson(const Stroke& s)
{
    static constexpr const char* kinds[] = {"paint", "erase", "thin", "reseed"};
    OrderedJson o = OrderedJson::object();
    o["kind"] = kinds[int(s.kind)];
    OrderedJson path = OrderedJson::array();
    for (const Vec2& p : s.path)
        path.push_back(vecJson(p));
    o["path"] = std::move(path);
    o["radius"] = s.radius;
    if (s.kind == StrokeKind::Paint) {
        o["falloff"] = s.falloff;
        o["density"] = s.density;
        o["minDistance"] = s.minDistance;
        OrderedJson w = OrderedJson::object();
        for (const SpeciesWeight& x : s.species)
            w[x.species] = x.weight;
        o["species"] = std::move(w);
        o["firstId"] = s.firstId;
    }
    if (s.kind == StrokeKind::Thin)
        o["fraction"] = s.fraction;
    if (s.seed && s.kind != StrokeKind::Erase)
        o["seed"] = *s.seed;
    if (s.kind == StrokeKind::Paint && !s.exclude.empty())
        o["exclude"] = s.exclude;
    return o;
}

OrderedJson placementJson(const Placement& p)
{
    OrderedJson o = OrderedJson::object();
    if (p.altitude)
        o["altitude"] = minMaxJson(*p.altitude);
    if (p.slope)
        o["slope"] = minMaxJson(*p.slope);
    if (p.moisture != 0)
        o["moisture"] = p.moisture;
    if (p.softEdge != 0)
        o["softEdge"] = p.softEdge;
    if (p.clustering != 0)
        o["clustering"] = p.clustering;
    return o;
}

} // namespace scene::detail
