// Weber and Penn's ShapeRatio (1995, Sec. 4.3): the length of a trunk's child relative to the longest,
// as a function of where it sits. r = (L_trunk - offset) / (L_trunk - L_base): 1 at the lowest child,
// 0 at the tip. The thesis uses eight of the nine shapes (all but "envelope") in this order.
#pragma once

#include "sketch_tree.h"

#include <optional>
#include <string_view>

namespace sketch {

// r in [0, 1] (clamped).
double shapeRatio(CrownShape shape, double r);

// "conical", "spherical", "hemispherical", "cylindrical", "taperedCylindrical", "flame",
// "inverseConical", "tendFlame".
const char* shapeName(CrownShape shape);
std::optional<CrownShape> shapeFromName(std::string_view name);

// The next shape in the thesis's order, after tend flame conical again.
CrownShape nextShape(CrownShape shape);

} // namespace sketch
