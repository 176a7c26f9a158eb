// Private to sylva_scene: reading and writing the document's "understory" (understory_layer.h), for
// scene_read.cpp and scene_save.cpp, and its parts for the understory commands (understory_commands.cpp,
// command_json.cpp).
#pragma once

#include "json_reader.h"
#include "json_write.h"

#include <optional>
#include <string>
#include <vector>

namespace scene::detail {

// Reads the "understory" array into `out`, checking each field's bounds, unique names and that the
// layers' tufts stay within kMaxTufts on `terrain`.
bool readUnderstory(Reader& r, const Json& j, const std::string& ptr, const Terrain& terrain,
                    std::vector<UnderstoryLayer>& out);

// One layer, its name unique among `others`; true when it read without error.
bool readUnderstoryLayer(Reader& r, const Json& j, const std::string& ptr, const std::vector<UnderstoryLayer>& others,
                         UnderstoryLayer& out);
bool readCoverStroke(Reader& r, const Json& j, const std::string& ptr, CoverStroke& out);
bool readLayerName(Reader& r, const Json& j, const std::string& ptr, std::string& out);

// Why these layers would hold more than kMaxTufts tufts on `terrain`, or nullopt when they fit.
std::optional<std::string> tuftBoundError(const std::vector<UnderstoryLayer>& layers, const Terrain& terrain);

OrderedJson understoryLayerJson(const UnderstoryLayer& layer);
OrderedJson coverStrokeJson(const CoverStroke& stroke);

// The layers as saved: name and kind always, other fields where they differ from the defaults.
OrderedJson understoryJson(const std::vector<UnderstoryLayer>& layers);

} // namespace scene::detail
