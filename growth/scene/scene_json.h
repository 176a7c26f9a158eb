// Private to sylva_scene: pieces of a Document as the JSON the saver writes, for code that checks them
// with the loader's own readers (checkTree, command_json.cpp).
#pragma once

#include "scene.h"

#include <nlohmann/json.hpp>

namespace scene::detail {

// Exactly what serializeScene() writes for one tree or one volume (non-finite numbers stay numbers, so
// the reader reports them as out of range).
// With sketchBody false a sketched tree's "sketch" is written empty ({}), for checks that look at the
// sketch apart (checkTree).
nlohmann::json treeJson(const Tree& tree, bool sketchBody = true);
nlohmann::json volumeJson(const Volume& volume);
// An inline species as serializeScene() writes it (never its preset reference).
nlohmann::json speciesJson(const Species& species);

} // namespace scene::detail
