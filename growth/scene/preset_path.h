// Preset references of a scene saved into another folder: {"preset": path} is relative to the scene
// file, so a scene read from one folder and saved into another must give each such path anew.
#pragma once

#include <filesystem>
#include <string>

namespace scene {

// `preset` as written in a scene read from folder `from`, given so that a scene in folder `to` names the
// same file: unchanged when it is absolute or both folders are the same (as the file system resolves
// them), else relative to `to` (kept relative, so a project folder can still be moved as a whole).
// Both folders may be relative to the working folder; empty means the working folder.
std::string rebasePresetPath(const std::string& preset, const std::filesystem::path& from,
                             const std::filesystem::path& to);

} // namespace scene
