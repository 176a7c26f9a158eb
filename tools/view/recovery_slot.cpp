#include "view/recovery_slot.h"

#include "growth/scene/recovery_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace sylva {

namespace {

// "forest.json-0123456789abcdef" plus "-2" for the second slot.
std::string slotName(const std::filesystem::path& scene, int index)
{
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016" PRIx64, scene::contentHash(scene.string()));
    std::string name = scene.filename().string() + "-" + hash;
    return index == 0 ? name : name + "-" + std::to_string(index + 1);
}

// Opens and locks `lock` without waiting; -1 when another process holds it (or it cannot be opened).
int tryLock(const std::filesystem::path& lock, std::string& problem)
{
    int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
        problem = "cannot open " + lock.string() + ": " + std::strerror(errno);
        return -1;
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        ::close(fd);
        return -1;
    }
    return fd;
}

} // namespace

std::filesystem::path RecoverySlot::folder()
{
    const char* state = std::getenv("XDG_STATE_HOME");
    if (state && *state == '/')
        return std::filesystem::path(state) / "sylva";
    const char* home = std::getenv("HOME");
    return std::filesystem::path(home && *home ? home : "/tmp") / ".local/state/sylva";
}

RecoverySlot::RecoverySlot(const std::filesystem::path& scene)
{
    std::error_code ec;
    scene_ = std::filesystem::weakly_canonical(std::filesystem::absolute(scene, ec), ec);
    const std::filesystem::path dir = folder();
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        problem_ = "cannot create " + dir.string() + ": " + ec.message();
        return;
    }
    // The first free slot with a file wins over the first free one.
    int firstFree = -1, firstFreeFd = -1;
    for (int i = 0; i < kSlots && fd_ < 0; ++i) {
        const std::string name = slotName(scene_, i);
        int fd = tryLock(dir / (name + ".lock"), problem_);
        if (fd < 0)
            continue;
        const std::filesystem::path file = dir / (name + ".recovery.json");
        if (std::filesystem::exists(file, ec)) {
            fd_ = fd, index_ = i, file_ = file;
        } else if (firstFree < 0) {
            firstFree = i, firstFreeFd = fd;
        } else {
            ::close(fd);
        }
    }
    if (fd_ >= 0) {
        if (firstFreeFd >= 0)
            ::close(firstFreeFd);
    } else if (firstFree >= 0) {
        fd_ = firstFreeFd, index_ = firstFree, file_ = dir / (slotName(scene_, firstFree) + ".recovery.json");
    } else if (problem_.empty()) {
        problem_ = std::to_string(kSlots) + " other windows have " + scene_.string() + " open";
    }
    if (fd_ >= 0)
        problem_.clear();
}

RecoverySlot::~RecoverySlot()
{
    if (fd_ >= 0)
        ::close(fd_);
}

} // namespace sylva
