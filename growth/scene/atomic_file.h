// Crash-safe file replacement: the file at `path` holds either its old bytes or all the new ones.
//
// Writes a temporary file in the same folder (so rename() stays on one file system), checks every
// write, fsyncs it, renames it over `path` and fsyncs the folder. On any failure the temporary file
// is removed and `path` is untouched. A new file gets mode 0644; a replaced one keeps its mode.
// POSIX only. Thread-safe for different paths.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace scene {

struct WriteResult {
    bool ok = true;
    std::string error; // when !ok: "what failed: strerror"
};

struct AtomicWriteOptions {
    // Tests: >= 0 makes the write fail after min(this, size) bytes reached the temporary file.
    int64_t failAfterBytes = -1;
};

WriteResult writeFileAtomic(const std::filesystem::path& path, std::string_view bytes,
                            const AtomicWriteOptions& options = {});

// Why `path` cannot take a new file, told before any work is done ("cannot write P: ..."): its folder is
// missing, not a folder or not writable, or it exists and is not a regular file (a folder, a device, a
// FIFO). Empty when it looks writable.
std::string destinationProblem(const std::filesystem::path& path);

} // namespace scene
