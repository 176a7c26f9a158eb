// The one reader for every file Sylva takes as input: scenes, edit scripts, species presets and images.
//
// Only regular files are read: a device (/dev/zero would never end), a FIFO (it would block until a
// writer comes), a socket or a folder is refused by name without reading from it. Each kind of input
// has a size cap, checked against the file's size before reading and again while reading (a file may
// grow, and /proc files report no size), so no input costs more memory than its cap. The caps leave
// room for large hand-made documents: a sketched tree of 8,000 branches saves to about 7 MB.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

namespace scene {

enum class InputKind : uint8_t { Scene, Script, Preset, Image };

struct InputLimit {
    InputKind kind;
    const char* name;  // "a scene", for messages: "(a scene is at most 128 MiB)"
    uint64_t maxBytes; // a whole number of MiB
};

// Every kind's cap, in one table (scenes/README.md, "Limits", lists them).
std::span<const InputLimit> inputLimits();
const InputLimit& inputLimit(InputKind kind);

struct InputRead {
    std::optional<std::string> bytes; // the whole file, at most the kind's cap
    std::string error;                // when !bytes, one lower-case phrase without the file name:
                                      // "cannot open: No such file or directory",
                                      // "not a regular file (a character device)",
                                      // "too large: 300000000 bytes (a scene is at most 128 MiB)"
};

// Reads the regular file at `path` whole. Never blocks on a FIFO and never reads a device. Thread-safe.
InputRead readInput(const std::filesystem::path& path, InputKind kind);

// The cap as text: "128 MiB".
std::string capText(uint64_t bytes);

} // namespace scene
