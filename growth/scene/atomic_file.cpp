#include "atomic_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace scene {
namespace {

WriteResult failure(const std::string& what, int err)
{
    return {false, what + ": " + std::strerror(err)};
}

} // namespace

WriteResult writeFileAtomic(const std::filesystem::path& path, std::string_view bytes,
                            const AtomicWriteOptions& options)
{
    std::filesystem::path dir = path.parent_path();
    if (dir.empty())
        dir = ".";
    std::string name = ".";
    name += path.filename().string();
    name += ".tmp-XXXXXX";
    std::string tmpl = (dir / name).string();
    int fd = ::mkstemp(tmpl.data());
    if (fd < 0)
        return failure("cannot create a temporary file in " + dir.string(), errno);

    // Everything after mkstemp fails through here: the temporary file never outlives a failure.
    auto abandon = [&](const std::string& what, int err) {
        if (fd >= 0)
            ::close(fd);
        ::unlink(tmpl.c_str());
        return failure(what, err);
    };

    struct stat old {};
    mode_t mode = ::stat(path.c_str(), &old) == 0 ? (old.st_mode & 07777) : 0644;
    if (::fchmod(fd, mode) != 0)
        return abandon("cannot set the mode of " + tmpl, errno);

    const bool simulateFailure = options.failAfterBytes >= 0;
    const size_t limit =
        simulateFailure ? std::min<size_t>(bytes.size(), size_t(options.failAfterBytes)) : bytes.size();
    size_t done = 0;
    while (done < limit) {
        ssize_t n = ::write(fd, bytes.data() + done, limit - done);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return abandon("cannot write " + tmpl, errno);
        }
        done += size_t(n);
    }
    if (simulateFailure)
        return abandon("cannot write " + tmpl + " (simulated failure after " + std::to_string(done) +
                           " bytes)",
                       EIO);
    if (::fsync(fd) != 0)
        return abandon("cannot sync " + tmpl, errno);
    int closed = ::close(fd);
    fd = -1;
    if (closed != 0)
        return abandon("cannot close " + tmpl, errno);
    if (::rename(tmpl.c_str(), path.c_str()) != 0)
        return abandon("cannot rename " + tmpl + " to " + path.string(), errno);

    // The rename is durable only once the folder's entry is on disk.
    int dirFd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirFd < 0)
        return failure("cannot open folder " + dir.string() + " to sync it", errno);
    int synced = ::fsync(dirFd);
    int err = errno;
    ::close(dirFd);
    if (synced != 0)
        return failure("cannot sync folder " + dir.string(), err);
    return {};
}

std::string destinationProblem(const std::filesystem::path& path)
{
    std::filesystem::path dir = path.parent_path();
    if (dir.empty())
        dir = ".";
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0)
        return "cannot write " + path.string() + ": folder " + dir.string() + " does not exist";
    if (!S_ISDIR(st.st_mode))
        return "cannot write " + path.string() + ": " + dir.string() + " is not a folder";
    if (::access(dir.c_str(), W_OK) != 0)
        return "cannot write " + path.string() + ": folder " + dir.string() + " is not writable";
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
        return "cannot write " + path.string() + ": not a regular file";
    return {};
}

} // namespace scene
