// Private to sylva_scene: the "wind" and "sky" objects (weather.h, scenes/README.md) read with the
// loader's Reader and written in the saver's form; their commands read the same.
#pragma once

#include "json_reader.h"
#include "json_write.h"

#include <string>

namespace scene::detail {

inline constexpr Bounds kWindStrength = {0, 3};
inline constexpr Bounds kWindDirection = {0, 360, false, true};
inline constexpr Bounds kWindGusts = {0, 1};
inline constexpr Bounds kGustSpeed = {0, 50, true};
inline constexpr Bounds kGustLength = {1, 1000};
inline constexpr Bounds kTimeOfDay = {0, 24};
inline constexpr Bounds kLatitude = {-90, 90};
inline constexpr Bounds kDayOfYear = {1, 366};
inline constexpr Bounds kTurbidity = {1.7, 10};

// The whole object into `out` (keys not given keep out's values, the defaults).
bool readWind(Reader& r, const Json& j, const std::string& ptr, Wind& out);
bool readSky(Reader& r, const Json& j, const std::string& ptr, Sky& out);

// Every field, so a saved object loads back equal.
OrderedJson windJson(const Wind& wind);
OrderedJson skyJson(const Sky& sky);

} // namespace scene::detail
