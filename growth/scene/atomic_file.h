// Crash-safe file replacement: the file at `path` holds either its old bytes or all the new ones.
//
// Every file Sylva writes goes through here, and every writer asks destinationProblem() before it does
// any work. The rules (scenes/README.md, "Saving"):
// - A symbolic link is written through: the file it finally names (after a chain of links) is
//   replaced and the link stays a link. A dangling link is refused, as `cp` refuses it: the file it
//   would create could be anywhere.
// - The destination, if it exists, must be a regular file: a folder, a device, a FIFO or a socket is
//   refused and left alone.
// - A read-only destination (no write bit for anyone, or not writable by this user) or a read-only
//   folder is refused, also for root: replacing by rename ignores the file's own mode, so the mode bits
//   are checked here rather than left to the kernel.
//
// Writes a temporary file `.NAME.tmp-XXXXXX` in the target's folder (so rename() stays on one file
// system), holds an flock on it while writing, checks every write, fsyncs it, renames it over the
// target and fsyncs the folder. On any failure the temporary file is removed and the target is
// untouched. Temporary files of the same target that a killed run left behind are removed first: those
// no writer holds locked and that have not changed for kStaleTempSeconds (the lock is taken the instant
// after a temporary file is created; the delay covers that instant, so a concurrent writer's file is
// never taken). A new file gets mode 0644; a replaced one keeps its mode (and, where permitted, its
// owner). POSIX only. Thread-safe for different paths; safe between processes writing the same path
// (the last rename wins, each writer's file is whole).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace scene {

struct WriteResult {
    bool ok = true;
    std::string error; // when !ok: "what failed: strerror", or a destination problem ("cannot write P: ...")
};

struct AtomicWriteOptions {
    // Tests: >= 0 makes the write fail after min(this, size) bytes reached the temporary file.
    int64_t failAfterBytes = -1;
};

inline constexpr int kStaleTempSeconds = 2;

WriteResult writeFileAtomic(const std::filesystem::path& path, std::string_view bytes,
                            const AtomicWriteOptions& options = {});

// Why `path` cannot take a new file, told before any work is done ("cannot write P: ..."): its folder is
// missing, not a folder or not writable; it exists and is not a regular file ("not a regular file (a
// character device)", a block device, a FIFO, a socket, a folder) or is read-only; it is a dangling
// symbolic link or a loop of them. Through a link the message names its target too ("cannot write P
// (a link to T): ..."). Empty when it looks writable.
std::string destinationProblem(const std::filesystem::path& path);

// The file a write of `path` replaces: `path`, or the final target of the symbolic links it is (a
// relative link read from its own folder). `path` itself when it cannot be followed.
std::filesystem::path writeTarget(const std::filesystem::path& path);

} // namespace scene
