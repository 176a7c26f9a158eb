#include "weather_json.h"

namespace scene::detail {

bool readWind(Reader& r, const Json& j, const std::string& ptr, Wind& out)
{
    if (!r.object(j, ptr, {"strength", "direction", "gusts", "gustSpeed", "gustLength"}))
        return false;
    Wind w;
    bool ok = r.optNumber(j, ptr, "strength", kWindStrength, w.strength);
    ok = r.optNumber(j, ptr, "direction", kWindDirection, w.direction) && ok;
    ok = r.optNumber(j, ptr, "gusts", kWindGusts, w.gusts) && ok;
    ok = r.optNumber(j, ptr, "gustSpeed", kGustSpeed, w.gustSpeed) && ok;
    ok = r.optNumber(j, ptr, "gustLength", kGustLength, w.gustLength) && ok;
    if (ok)
        out = w;
    return ok;
}

bool readSky(Reader& r, const Json& j, const std::string& ptr, Sky& out)
{
    if (!r.object(j, ptr, {"timeOfDay", "latitude", "dayOfYear", "turbidity"}))
        return false;
    Sky s;
    bool ok = r.optNumber(j, ptr, "timeOfDay", kTimeOfDay, s.timeOfDay);
    ok = r.optNumber(j, ptr, "latitude", kLatitude, s.latitude) && ok;
    ok = r.optNumber(j, ptr, "dayOfYear", kDayOfYear, s.dayOfYear) && ok;
    ok = r.optNumber(j, ptr, "turbidity", kTurbidity, s.turbidity) && ok;
    if (ok)
        out = s;
    return ok;
}

OrderedJson windJson(const Wind& w)
{
    OrderedJson o = OrderedJson::object();
    o["strength"] = w.strength;
    o["direction"] = w.direction;
    o["gusts"] = w.gusts;
    o["gustSpeed"] = w.gustSpeed;
    o["gustLength"] = w.gustLength;
    return o;
}

OrderedJson skyJson(const Sky& s)
{
    OrderedJson o = OrderedJson::object();
    o["timeOfDay"] = s.timeOfDay;
    o["latitude"] = s.latitude;
    o["dayOfYear"] = s.dayOfYear;
    o["turbidity"] = s.turbidity;
    return o;
}

} // namespace scene::detail
