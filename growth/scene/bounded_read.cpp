#include "bounded_read.h"
#include "file_kind.h"

#include <cerrno>
#include <cstring>
#include <new>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace scene {
namespace {

constexpr uint64_t kMiB = uint64_t(1) << 20;

// Scenes and scripts hold sketched trees (a 100,000-branch sketch is about 90 MB); a preset is one
// species (a few KB); an image's pixels are bounded apart (tools/fit/silhouette.h), this only its file.
constexpr InputLimit kLimits[] = {
    {InputKind::Scene, "a scene", 128 * kMiB},
    {InputKind::Script, "an edit script", 128 * kMiB},
    {InputKind::Preset, "a species preset", 4 * kMiB},
    {InputKind::Image, "an image", 128 * kMiB},
};

std::string notRegular(mode_t mode) { return std::string("not a regular file (") + fileKind(mode) + ")"; }

std::string tooLarge(const std::string& size, const InputLimit& limit)
{
    return "too large: " + size + " (" + limit.name + " is at most " + capText(limit.maxBytes) + ")";
}

class Fd {
public:
    explicit Fd(int fd) : fd_(fd) {}
    ~Fd()
    {
        if (fd_ >= 0)
            ::close(fd_);
    }
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    int get() const { return fd_; }

private:
    int fd_;
};

InputRead failure(std::string error) { return {std::nullopt, std::move(error)}; }

std::string errnoText(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

} // namespace

std::span<const InputLimit> inputLimits() { return kLimits; }

const InputLimit& inputLimit(InputKind kind)
{
    for (const InputLimit& l : kLimits)
        if (l.kind == kind)
            return l;
    return kLimits[0];
}

std::string capText(uint64_t bytes) { return std::to_string(bytes / kMiB) + " MiB"; }

InputRead readInput(const std::filesystem::path& path, InputKind kind)
{
    const InputLimit& limit = inputLimit(kind);
    // stat first: opening some devices has effects of its own (a tape rewinds, a terminal attaches).
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        return failure(errnoText("cannot open"));
    if (!S_ISREG(st.st_mode))
        return failure(notRegular(st.st_mode));
    // O_NONBLOCK: should a FIFO take the file's place after stat(), opening it does not wait for a
    // writer; fstat() below then refuses it.
    Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK));
    if (fd.get() < 0)
        return failure(errnoText("cannot open"));
    if (::fstat(fd.get(), &st) != 0)
        return failure(errnoText("cannot read"));
    if (!S_ISREG(st.st_mode))
        return failure(notRegular(st.st_mode));
    if (uint64_t(st.st_size) > limit.maxBytes)
        return failure(tooLarge(std::to_string(st.st_size) + " bytes", limit));
    std::string text;
    try {
        text.reserve(size_t(st.st_size));
    } catch (const std::bad_alloc&) {
        return failure("out of memory reading " + std::to_string(st.st_size) + " bytes");
    }
    char buffer[1 << 16];
    for (;;) {
        ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            return failure(errnoText("cannot read"));
        if (n == 0)
            break;
        if (text.size() + size_t(n) > limit.maxBytes) // it grew while being read
            return failure(tooLarge("more than " + capText(limit.maxBytes), limit));
        try {
            text.append(buffer, size_t(n));
        } catch (const std::bad_alloc&) {
            return failure("out of memory reading more than " + std::to_string(text.size()) + " bytes");
        }
    }
    return {std::move(text), {}};
}

} // namespace scene
