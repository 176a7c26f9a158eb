// The window's autosave writer: one thread that writes the recovery file atomically (atomic_file.h)
// or removes it, so a frame never waits on fsync. A single writer with a one-deep queue: a newer request
// replaces one not started yet (the newest history wins), and the file always ends as the last request
// left it. The destructor finishes the pending request.
#pragma once

#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace sylva {

class Autosaver {
public:
    explicit Autosaver(std::filesystem::path file);
    ~Autosaver();
    Autosaver(const Autosaver&) = delete;
    Autosaver& operator=(const Autosaver&) = delete;

    void write(std::string bytes); // replace the file with `bytes`
    void remove();                 // remove the file
    // Blocks until the pending request is done (tests, exit).
    void flush();
    // The last failure ("autosave PATH: ..."), empty when the last request succeeded.
    std::string lastError() const;
    // Requests carried out (a replaced one is not), and the longest one took, in milliseconds.
    size_t written() const;
    double longestMs() const;

private:
    void run();

    std::filesystem::path file_;
    mutable std::mutex mutex_;
    std::condition_variable wake_, idle_;
    // The request not started yet: bytes to write, or nullopt to remove.
    std::optional<std::optional<std::string>> pending_;
    bool busy_ = false, stop_ = false;
    std::string error_;
    size_t written_ = 0;
    double longestMs_ = 0;
    std::thread thread_;
};

} // namespace sylva
