#include "atomic_file.h"
#include "file_kind.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace scene {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxLinks = 40; // as the kernel's limit on a chain of symbolic links

WriteResult failure(const std::string& what, int err)
{
    return {false, what + ": " + std::strerror(err)};
}

fs::path folderOf(const fs::path& path)
{
    fs::path dir = path.parent_path();
    return dir.empty() ? fs::path(".") : dir;
}

// The file a write replaces, or why the symbolic links of `path` cannot be followed.
struct Target {
    fs::path path;
    std::string problem;
};

Target follow(const fs::path& path)
{
    fs::path p = path;
    for (int hops = 0; hops <= kMaxLinks; ++hops) {
        struct stat st {};
        if (::lstat(p.c_str(), &st) != 0) {
            if (hops == 0)
                return {p, {}}; // a new file, or a folder problem that the folder checks report
            return {p, "it is a symbolic link to " + p.string() +
                           (errno == ENOENT ? ", which does not exist" : ", which cannot be reached: " + std::string(std::strerror(errno)))};
        }
        if (!S_ISLNK(st.st_mode))
            return {p, {}};
        std::error_code ec;
        fs::path to = fs::read_symlink(p, ec);
        if (ec)
            return {p, "cannot read the symbolic link " + p.string() + ": " + ec.message()};
        p = to.is_absolute() ? to : p.parent_path() / to;
    }
    return {path, "too many levels of symbolic links"};
}

std::string cannotWrite(const fs::path& path, const Target& t)
{
    return "cannot write " + path.string() + (t.path != path ? " (a link to " + t.path.string() + ")" : "") + ": ";
}

// Root passes access(W_OK) for any file: a file or folder with no write bit for anyone is read-only for
// root too, as the user meant by chmod a-w.
bool readOnly(const fs::path& path, const struct stat& st)
{
    return (st.st_mode & 0222) == 0 || ::access(path.c_str(), W_OK) != 0;
}

// What the kernel would not stop: rename() replaces a read-only file or a device node as readily as
// any file, and root writes into a read-only folder. A missing folder is left to the caller.
std::string targetProblem(const fs::path& path, const Target& t)
{
    if (path.empty())
        return "cannot write an empty path";
    if (!t.problem.empty())
        return "cannot write " + path.string() + ": " + t.problem;
    struct stat st {};
    if (::stat(t.path.c_str(), &st) == 0) {
        if (!S_ISREG(st.st_mode))
            return cannotWrite(path, t) + "not a regular file (" + fileKind(st.st_mode) + ")";
        if ((st.st_mode & 0222) == 0)
            return cannotWrite(path, t) + "the file is read-only";
        if (::access(t.path.c_str(), W_OK) != 0)
            return cannotWrite(path, t) + "the file is not writable";
    }
    const fs::path dir = folderOf(t.path);
    if (::stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode) && readOnly(dir, st))
        return cannotWrite(path, t) + "folder " + dir.string() + " is not writable";
    return {};
}

// A temporary file a killed run left: regular, not locked by a writer, unchanged for a while (a
// writer locks its file right after creating it), and still the file that was checked.
void removeIfStale(const fs::path& temp)
{
    int fd = ::open(temp.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return;
    struct stat st {};
    struct stat now {};
    const bool stale = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
                       std::time(nullptr) - st.st_mtime >= kStaleTempSeconds && ::flock(fd, LOCK_EX | LOCK_NB) == 0;
    if (stale && ::lstat(temp.c_str(), &now) == 0 && now.st_dev == st.st_dev && now.st_ino == st.st_ino)
        ::unlink(temp.c_str());
    ::close(fd); // releases the lock
}

void removeStaleTemps(const fs::path& dir, const std::string& prefix)
{
    std::vector<fs::path> candidates;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() == prefix.size() + 6 && name.starts_with(prefix))
            candidates.push_back(it->path());
    }
    for (const fs::path& temp : candidates)
        removeIfStale(temp);
}

} // namespace

fs::path writeTarget(const fs::path& path) { return follow(path).path; }

WriteResult writeFileAtomic(const fs::path& path, std::string_view bytes, const AtomicWriteOptions& options)
{
    const Target target = follow(path);
    if (std::string problem = targetProblem(path, target); !problem.empty())
        return {false, problem};
    const fs::path dir = folderOf(target.path);
    std::string prefix = "."; // appended, not "." + name: GCC 12's -Wrestrict misreads that at -O3
    prefix += target.path.filename().string();
    prefix += ".tmp-";
    removeStaleTemps(dir, prefix);
    std::string tmpl = (dir / (prefix + "XXXXXX")).string();
    int fd = ::mkstemp(tmpl.data());
    if (fd < 0)
        return failure("cannot create a temporary file in " + dir.string(), errno);
    // Held until the file is renamed or removed, so another writer's clean-up leaves it alone. Where the
    // file system has no flock, nobody can take the lock and no temporary file counts as stale.
    ::flock(fd, LOCK_EX | LOCK_NB);

    // Everything after mkstemp fails through here: the temporary file never outlives a failure. It is
    // removed while still locked.
    auto abandon = [&](const std::string& what, int err) {
        ::unlink(tmpl.c_str());
        ::close(fd);
        return failure(what, err);
    };

    struct stat old {};
    const bool replacing = ::stat(target.path.c_str(), &old) == 0;
    // Root replacing another user's file keeps its owner. Anyone else may not: the new file is theirs.
    if (replacing && (old.st_uid != ::geteuid() || old.st_gid != ::getegid()) && ::fchown(fd, old.st_uid, old.st_gid) != 0)
        errno = 0;
    mode_t mode = replacing ? (old.st_mode & 07777) : 0644;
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
    // Renamed while still open and locked: a closed, unlocked temporary file could be taken for stale.
    if (::rename(tmpl.c_str(), target.path.c_str()) != 0)
        return abandon("cannot rename " + tmpl + " to " + target.path.string(), errno);
    // The bytes are on disk (fsync succeeded); a late error from close has nothing left to report.
    ::close(fd);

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

std::string destinationProblem(const fs::path& path)
{
    const Target target = follow(path);
    if (!target.problem.empty())
        return targetProblem(path, target);
    const fs::path dir = folderOf(target.path);
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0)
        return cannotWrite(path, target) + "folder " + dir.string() + " does not exist";
    if (!S_ISDIR(st.st_mode))
        return cannotWrite(path, target) + dir.string() + " is not a folder";
    return targetProblem(path, target);
}

} // namespace scene
