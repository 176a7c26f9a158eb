// What every fuzz target shares (docs/fuzzing.md): the source tree's folders, the checks that turn a
// broken promise of the loader or the edit commands into a crash libFuzzer reports, and the guard that
// keeps preset references inside the shipped scenes (no file outside them is ever read).
#pragma once

#include "growth/scene/load_error.h"
#include "growth/scene/scene.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace fuzz {

inline std::filesystem::path sourceDir() { return SYLVA_SOURCE_DIR; }

// Prints `what` (and `detail`) and aborts: a finding.
[[noreturn]] void fail(const std::string& what, const std::string& detail = {});

// A loader that caught an exception reports "internal error while loading": for the fuzzer a bug like
// a crash, since the reader should have refused the input with a reason first.
void checkErrors(const std::vector<scene::LoadError>& errors);

// False when the JSON in `text` names a preset (any "preset" key with a string value) that would not
// resolve, from `baseDir`, to a path inside the source tree's scenes/ folder: such inputs are skipped,
// so a target reads no device, FIFO or file of the machine. Text that does not parse is true (the
// loader then reads no preset).
bool presetsStayInScenes(std::string_view text, const std::filesystem::path& baseDir);

// Loads a shipped scene the targets start from (aborts if it does not load).
scene::Scene loadShipped(const std::filesystem::path& path);

// saveScene's text loads back (from `fileName`, so presets resolve) to a Document equal to `doc`, and
// saving that again gives the same bytes: the loader's and saver's promise (scene_save.h).
void checkSavesBack(const scene::Scene& doc, const std::string& fileName, const char* after);

// A Document small enough to expand on every input: few trees, strokes and terrain edits.
bool cheapToExpand(const scene::Scene& doc);

} // namespace fuzz
