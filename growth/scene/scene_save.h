// Writes a Document back as `sylva-scene` v1 text, and saves it atomically.
//
// The output is canonical: keys in a fixed order, two-space indentation, arrays of numbers on one
// line, numbers in their shortest round-trip form, and only what differs from a default (growth
// parameters equal to the defaults, unset seeds and a default terrain or light are left out). A
// species loaded from a preset is written as its {"preset": path} reference. So loading the result
// gives an equal Document, and serializing twice gives identical bytes. Never throws.
#pragma once

#include "atomic_file.h"
#include "scene.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace scene {

std::string serializeScene(const Scene& scene);

// A `sylva-species` preset file holding `species` (its preset field is ignored).
std::string serializeSpeciesFile(const Species& species);

struct SaveOptions {
    int64_t failAfterBytes = -1; // tests: >= 0 simulates a write failing after that many bytes
};

// serializeScene() written with writeFileAtomic(): on failure `path` keeps its old bytes and no
// temporary file is left behind.
WriteResult saveScene(const Scene& scene, const std::filesystem::path& path, const SaveOptions& options = {});

} // namespace scene
