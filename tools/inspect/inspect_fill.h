// sylva inspect --fill: how well each tree fills its growth volumes (growth/crown_fill.h), per
// volume, per view and averaged, as text or JSON.
#pragma once

#include "growth/crown_fill.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace sylva {

// One tree's measurement as JSON: {"id", "pixel", "spill", "volumes": [{"volume", "name"?, "fill",
// "gaps", "minSlice", "minSliceIndex", "slices"}], "views": [{"azimuth", "spill", "volumes": [...]}]}.
nlohmann::ordered_json fillJson(uint32_t id, const growth::CrownFill& fill, const std::vector<std::string>& names);

// The same as a few lines of text.
std::string fillText(uint32_t id, const growth::CrownFill& fill, const std::vector<std::string>& names);

} // namespace sylva
