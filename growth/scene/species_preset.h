// Saving a species as a `sylva-species` preset file, the format of scenes/species/*.json, so another
// scene can refer to it ({"preset": path}).
#pragma once

#include "atomic_file.h"
#include "scene.h"

#include <filesystem>
#include <string>

namespace scene {

struct PresetSaveResult {
    bool ok = true;
    // Refused before writing anything (exit code 2 for a command): the destination's folder is missing or
    // not a folder, the destination exists and is not a regular file (a folder, a device, a FIFO), or the
    // species breaks the loader's rules. Else a write that failed (exit code 1).
    bool refused = false;
    std::string error;
};

// The preset text for `species`: serializeSpeciesFile() without its preset reference and seed name (a
// preset is a fresh recipe: in another scene its trees are keyed by its name). Loading it gives the
// species back with those two unset.
std::string speciesPresetText(const Species& species);

// Writes speciesPresetText() to `path` atomically (writeFileAtomic: on failure `path` keeps its old
// bytes), after checking the species as a preset file is checked (loadSpeciesFile) and the destination.
PresetSaveResult saveSpeciesPreset(const Species& species, const std::filesystem::path& path,
                                   const AtomicWriteOptions& options = {});

} // namespace scene
