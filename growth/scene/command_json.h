// Edit scripts: `sylva-script` files, a JSON list of edit commands with undo and redo
// (scenes/README.md, Edit scripts), read as strictly as scenes: unknown and duplicate keys, wrong types,
// out-of-range values and malformed volumes or trees are errors naming the file and the JSON pointer.
// Ids and volume indices can only be checked against the Document as the commands apply
// (applyCommand() reports them with the command's pointer). Never throws. Thread-safe.
#pragma once

#include "edit_command.h"
#include "load_error.h"
#include "scene.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace scene {

struct ScriptStep {
    enum class Kind : uint8_t { Apply, Undo, Redo } kind = Kind::Apply;
    Command command;     // Kind::Apply only
    std::string pointer; // "/commands/3"
    bool operator==(const ScriptStep&) const = default;
};

struct Script {
    std::vector<ScriptStep> steps;
    bool operator==(const Script&) const = default;
};

struct ScriptLoadResult {
    std::optional<Script> script;  // set exactly when errors is empty
    std::vector<LoadError> errors;
};

// `context` gives what commands are checked against: the branch budget, the terrain (tree positions)
// and the species names (a tree's species).
ScriptLoadResult parseScript(std::string_view text, const std::string& fileName, const Scene& context);
ScriptLoadResult loadScript(const std::filesystem::path& path, const Scene& context);

// A script's text (pointers are not written; parseScript() sets them again). parseScript() of it gives
// an equal Script.
std::string serializeScript(const Script& script);

} // namespace scene
