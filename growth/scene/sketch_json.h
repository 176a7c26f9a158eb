// Private to sylva_scene: a sketched tree and the sketch commands' arguments in JSON (scenes/README.md,
// "Sketched trees"), read with the loader's Reader and written in the saver's form.
#pragma once

#include "json_reader.h"
#include "json_write.h"

#include "growth/sketch/sketch_tree.h"

#include <glm/vec2.hpp>

#include <string>
#include <vector>

namespace scene::detail {

inline constexpr size_t kMaxStrokePoints = 100000;

// The "sketch" object of a tree. False when j is not an object.
bool readSketch(Reader& r, const Json& j, const std::string& ptr, sketch::SketchTree& out);

// {position, target, fovY, width, height}.
bool readSketchCamera(Reader& r, const Json& j, const std::string& ptr, sketch::SketchCamera& out);

// A leaves object's "color", "size" and "perBranch" (a sketch's leaves, the sketchLeaves command);
// the keys not given keep `out`'s values.
bool readLeafFields(Reader& r, const Json& j, const std::string& ptr, bool colorRequired, sketch::SketchLeaves& out);

// "bounded" or "thesis".
bool readSpreadRule(Reader& r, const Json& j, const std::string& ptr, sketch::SpreadRule& out);

// An array of [x, y] pixel positions, at least `least` of them.
bool readStroke(Reader& r, const Json& j, const std::string& ptr, size_t least, std::vector<glm::dvec2>& out);

OrderedJson sketchJson(const sketch::SketchTree& tree);
OrderedJson sketchCameraJson(const sketch::SketchCamera& camera);
OrderedJson strokeJson(const std::vector<glm::dvec2>& stroke);

} // namespace scene::detail
