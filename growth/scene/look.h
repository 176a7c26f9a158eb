// How a scene's trees look, not how they grow (scenes/README.md, "Looks and seasons"): a species' look
// (its bark, leaf and autumn colour) and the scene's season. The renderer and exporter read them; no
// tree's shape, placement or hash depends on them.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace scene {

enum class SpeciesLook : uint8_t { Broadleaf, Birch, Conifer, Poplar };

// "broadleaf", "birch", "conifer", "poplar", in SpeciesLook's order.
inline constexpr std::string_view kSpeciesLookNames[] = {"broadleaf", "birch", "conifer", "poplar"};

inline std::string_view speciesLookName(SpeciesLook look) { return kSpeciesLookNames[size_t(look)]; }

std::optional<SpeciesLook> speciesLookFromName(std::string_view name);

// The scene's season, [0, 3]: 0 spring, 1 summer, 2 autumn, 3 winter; values between blend the two
// seasons either side. Missing: summer.
inline constexpr double kSeasonMin = 0, kSeasonMax = 3, kSummer = 1;

} // namespace scene
