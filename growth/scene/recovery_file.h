// The window's recovery file (`sylva view` autosave, README "Recovery"): the edits not yet in the scene
// file, as a sylva-script, with what identifies the scene file they apply to. After a crash the window
// finds it and offers to replay the edits on the scene.
//
//   {"format": "sylva-recovery", "version": 1,
//    "scene": "/abs/path/scene.json",            the scene the edits apply to
//    "sceneBytes": 1234, "sceneHash": "0123456789abcdef",  that file as the edits found it
//    "written": "2025-05-01 12:03:04 UTC", "edits": 3,     when, and the edits in effect
//    "script": {"format": "sylva-script", ...}}          replayed in order on the scene
//
// Read strictly (unknown keys, wrong types, a script that does not parse are errors naming the file and
// the JSON pointer). Never throws. Thread-safe.
#pragma once

#include "command_json.h"
#include "load_error.h"
#include "scene.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace scene {

struct RecoveryFile {
    std::string scene;       // absolute path of the scene file
    uint64_t sceneBytes = 0; // its size and content hash (contentHash) when the edits started from it
    uint64_t sceneHash = 0;
    std::string written;     // UTC, "YYYY-MM-DD HH:MM:SS UTC"
    uint64_t edits = 0;      // edits in effect after the script (what the window offers to restore)
    Script script;
    bool operator==(const RecoveryFile&) const = default;
};

struct RecoveryLoadResult {
    std::optional<RecoveryFile> recovery; // set exactly when errors is empty
    std::vector<LoadError> errors;
};

// 64-bit FNV-1a of a file's bytes: tells whether the scene file changed since the recovery was written.
uint64_t contentHash(std::string_view bytes);

// A file's size and contentHash; nullopt when it cannot be read.
struct FileStamp {
    uint64_t bytes = 0, hash = 0;
    bool operator==(const FileStamp&) const = default;
};
std::optional<FileStamp> stampFile(const std::filesystem::path& path);

// `context` is the scene the script is checked against, as parseScript() does.
RecoveryLoadResult parseRecovery(std::string_view text, const std::string& fileName, const Scene& context);
RecoveryLoadResult loadRecovery(const std::filesystem::path& path, const Scene& context);
std::string serializeRecovery(const RecoveryFile& recovery);

// The current time as RecoveryFile::written gives it.
std::string utcNow();

} // namespace scene
