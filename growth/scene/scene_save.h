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
#include <optional>
#include <string>

namespace scene {

std::string serializeScene(const Scene& scene);

// A `sylva-species` preset file holding `species` (its preset field is ignored).
std::string serializeSpeciesFile(const Species& species);

struct SaveOptions {
    int64_t failAfterBytes = -1; // tests: >= 0 simulates a write failing after that many bytes
    // The folder the scene was read from, which its relative preset paths are relative to. Set, and the
    // scene saved into another folder, those paths are rewritten relative to the folder of `path` (as
    // named: through a symbolic link, the link's folder), so the saved file finds the same presets.
    // Unset: written as they are (a Document built in memory, or one saved beside where it was read).
    std::optional<std::filesystem::path> presetFolder = std::nullopt;
};

// serializeScene() written with writeFileAtomic() (its destination rules: symbolic links written
// through, devices, folders and read-only files refused): on failure `path` keeps its old bytes and no
// temporary file is left behind. Saved into the folder it was read from, a scene loads back operator==
// equal; saved elsewhere with presetFolder, its preset paths differ as text but name the same files.
WriteResult saveScene(const Scene& scene, const std::filesystem::path& path, const SaveOptions& options = {});

} // namespace scene
