#include "inspect_fill.h"

#include <cstdio>

namespace sylva {

namespace {

using Json = nlohmann::ordered_json;

Json volumeJson(size_t index, const growth::VolumeFill& f, const std::vector<std::string>& names)
{
    Json o = Json::object();
    o["volume"] = index;
    if (index < names.size() && !names[index].empty())
        o["name"] = names[index];
    o["fill"] = f.fill;
    o["gaps"] = 1.0 - f.fill;
    o["minSlice"] = f.minSlice;
    o["minSliceIndex"] = f.minSliceIndex;
    o["slices"] = f.slices;
    return o;
}

Json volumesJson(const std::vector<growth::VolumeFill>& fills, const std::vector<std::string>& names)
{
    Json volumes = Json::array();
    for (size_t i = 0; i < fills.size(); ++i)
        volumes.push_back(volumeJson(i, fills[i], names));
    return volumes;
}

std::string percent(double x)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * x);
    return buf;
}

} // namespace

Json fillJson(uint32_t id, const growth::CrownFill& fill, const std::vector<std::string>& names)
{
    Json o = Json::object();
    o["id"] = id;
    o["pixel"] = fill.pixel;
    o["spill"] = fill.spill;
    o["volumes"] = volumesJson(fill.mean, names);
    Json views = Json::array();
    for (const growth::ViewFill& v : fill.views) {
        Json vj = Json::object();
        vj["azimuth"] = v.azimuth;
        vj["spill"] = v.spill;
        vj["silhouettePixels"] = v.silhouettePixels;
        vj["volumes"] = volumesJson(v.volumes, names);
        views.push_back(std::move(vj));
    }
    o["views"] = std::move(views);
    return o;
}

std::string fillText(uint32_t id, const growth::CrownFill& fill, const std::vector<std::string>& names)
{
    char buf[256];
    std::string out;
    std::snprintf(buf, sizeof buf, "tree %u (%.2f m pixels): spill %s (", id, fill.pixel, percent(fill.spill).c_str());
    out += buf;
    for (size_t k = 0; k < fill.views.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%s%d°: %s", k ? ", " : "", int(fill.views[k].azimuth), percent(fill.views[k].spill).c_str());
        out += buf;
    }
    out += ")\n";
    for (size_t i = 0; i < fill.mean.size(); ++i) {
        const growth::VolumeFill& m = fill.mean[i];
        const char* name = i < names.size() ? names[i].c_str() : "";
        std::snprintf(buf, sizeof buf, "  volume %zu%s%s%s: fill %s, gaps %s, least slice %s (slice %d of %d)\n    per view fill / least slice:",
                      i, *name ? " \"" : "", name, *name ? "\"" : "", percent(m.fill).c_str(), percent(1.0 - m.fill).c_str(),
                      percent(m.minSlice).c_str(), m.minSliceIndex + 1, m.slices);
        out += buf;
        for (const growth::ViewFill& v : fill.views) {
            std::snprintf(buf, sizeof buf, " %d°: %s / %s", int(v.azimuth), percent(v.volumes[i].fill).c_str(),
                          percent(v.volumes[i].minSlice).c_str());
            out += buf;
        }
        out += "\n";
    }
    return out;
}

} // namespace sylva
