// Private to sylva_scene: reading and writing the document's "understory" (understory_layer.h), for
// scene_read.cpp and scene_save.cpp.
#pragma once

#include "json_reader.h"
#include "json_write.h"

#include <string>
#include <vector>

namespace scene::detail {

// Reads the "understory" array into `out`, checking each field's bounds, unique names and that the
// layers' tufts stay within kMaxTufts on `terrain`.
bool readUnderstory(Reader& r, const Json& j, const std::string& ptr, const Terrain& terrain,
                    std::vector<UnderstoryLayer>& out);

// The layers as saved: name and kind always, other fields where they differ from the defaults.
OrderedJson understoryJson(const std::vector<UnderstoryLayer>& layers);

} // namespace scene::detail
