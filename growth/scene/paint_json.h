// Private to sylva_scene: brush strokes and placement rules as JSON, read by the scene loader, the
// edit-script reader and the brushStroke command's check (paint_read.cpp), written by the saver and the
// script writer (paint_save.cpp).
#pragma once

#include "json_reader.h"
#include "json_write.h"
#include "scene.h"

#include <set>
#include <string>

namespace scene::detail {

inline constexpr size_t kMaxStrokes = 10000;
inline constexpr size_t kMaxPathPoints = 4096;
inline constexpr size_t kMaxPaintPoints = 1000000; // path points over all of a Document's strokes

// What a stroke is checked against: its path lies on the terrain, its species are the scene's.
struct StrokeContext {
    const Terrain& terrain;
    const std::set<std::string>& species;
};

// One stroke object (scenes/README.md, "Painting"), its keys depending on its "kind". False when j is
// not an object or has no usable kind; every problem is reported through the Reader.
bool readStroke(Reader& r, const Json& j, const std::string& ptr, const StrokeContext& context, Stroke& s);

// A species' "placement" object.
bool readPlacement(Reader& r, const Json& j, const std::string& ptr, Placement& p);

// A species' or tree's "age" (a range or a number in [0.05, 1]).
inline constexpr Bounds kAge = {0.05, 1};

OrderedJson strokeJson(const Stroke& s);
OrderedJson placementJson(const Placement& p);

} // namespace scene::detail
