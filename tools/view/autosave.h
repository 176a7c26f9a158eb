// The window's autosave writer: one thread that makes the recovery file's bytes and writes them
// atomically (atomic_file.h), or removes the file, so a frame never waits on serialization or fsync
// (about 10 ms a write here). A single writer with a one-deep queue: a newer request replaces one not
// started yet (the newest history wins; a replaced request's bytes are never made), and the file always
// ends as the last request left it. The destructor finishes the pending request.
#pragma once

#include <condition_variable>
#include <filesystem>
#include <functional>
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

    // Replace the file with what `bytes()` returns (called on the autosave thread).
    void write(std::function<std::string()> bytes);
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
    // The request not started yet: what makes the bytes to write, or an empty function to remove.
    std::optional<std::function<std::string()>> pending_;
    bool busy_ = false, stop_ = false;
    std::string error_;
    size_t written_ = 0;
    double longestMs_ = 0;
    std::thread thread_;
};

} // namespace sylva
