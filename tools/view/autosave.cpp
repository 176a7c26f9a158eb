#include "view/autosave.h"

#include "growth/scene/atomic_file.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

namespace sylva {

Autosaver::Autosaver(std::filesystem::path file) : file_(std::move(file)), thread_([this] { run(); }) {}

Autosaver::~Autosaver()
{
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
}

void Autosaver::write(std::function<std::string()> bytes)
{
    {
        std::lock_guard lock(mutex_);
        pending_.emplace(std::move(bytes));
    }
    wake_.notify_one();
}

void Autosaver::remove()
{
    {
        std::lock_guard lock(mutex_);
        pending_.emplace(nullptr);
    }
    wake_.notify_one();
}

void Autosaver::flush()
{
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return !pending_ && !busy_; });
}

std::string Autosaver::lastError() const
{
    std::lock_guard lock(mutex_);
    return error_;
}

size_t Autosaver::written() const
{
    std::lock_guard lock(mutex_);
    return written_;
}

double Autosaver::longestMs() const
{
    std::lock_guard lock(mutex_);
    return longestMs_;
}

// Stops only once nothing is pending: the last request always reaches the disk.
void Autosaver::run()
{
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return pending_ || stop_; });
        if (!pending_)
            return;
        std::function<std::string()> request = std::move(*pending_);
        pending_.reset();
        busy_ = true;
        lock.unlock();
        const auto start = std::chrono::steady_clock::now();
        std::string error;
        if (request) {
            scene::WriteResult w = scene::writeFileAtomic(file_, request());
            error = w.ok ? "" : "autosave " + file_.string() + ": " + w.error;
        } else if (::unlink(file_.c_str()) != 0 && errno != ENOENT) {
            error = "autosave " + file_.string() + ": cannot remove: " + std::strerror(errno);
        }
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        lock.lock();
        longestMs_ = std::max(longestMs_, ms);
        busy_ = false;
        error_ = std::move(error);
        ++written_;
        idle_.notify_all();
    }
}

} // namespace sylva
