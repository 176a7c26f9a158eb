// Where a write lands (atomic_file.h): symbolic links written through, devices, FIFOs, sockets, folders
// and read-only files refused with the same message up front (destinationProblem) and at the write
// (writeFileAtomic), temporary files never left behind, stale ones of killed runs removed, a concurrent
// writer's kept; and preset paths rewritten when a scene is saved into another folder.
#include "scene_test_util.h"
#include "test_paths.h"

#include "growth/scene/atomic_file.h"
#include "growth/scene/preset_path.h"
#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <ctime>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> entries(const fs::path& dir)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// The same refusal before any work and at the write itself, and the destination left as it was.
void expectRefused(const fs::path& path, const std::string& message)
{
    EXPECT_EQ(scene::destinationProblem(path), message);
    scene::WriteResult w = scene::writeFileAtomic(path, "new bytes");
    EXPECT_FALSE(w.ok);
    EXPECT_EQ(w.error, message);
}

void setAge(const fs::path& path, int seconds)
{
    struct timespec times[2];
    times[0].tv_sec = times[1].tv_sec = std::time(nullptr) - seconds;
    times[0].tv_nsec = times[1].tv_nsec = 0;
    ASSERT_EQ(::utimensat(AT_FDCWD, path.c_str(), times, AT_SYMLINK_NOFOLLOW), 0) << std::strerror(errno);
}

TEST(WriteDestination, ASymbolicLinkIsWrittenThroughAndStaysALink)
{
    scene_test::TempDir tmp;
    fs::create_directory(tmp.path() / "real");
    scene_test::writeBytes(tmp.path() / "real/scene.json", "old");
    fs::create_symlink("real/scene.json", tmp.path() / "link.json");
    fs::create_symlink("link.json", tmp.path() / "link2.json"); // a chain of two

    EXPECT_EQ(scene::destinationProblem(tmp.path() / "link2.json"), "");
    EXPECT_EQ(scene::writeTarget(tmp.path() / "link2.json"), tmp.path() / "real/scene.json");
    scene::WriteResult w = scene::writeFileAtomic(tmp.path() / "link2.json", "new");
    ASSERT_TRUE(w.ok) << w.error;
    EXPECT_TRUE(fs::is_symlink(tmp.path() / "link.json"));
    EXPECT_TRUE(fs::is_symlink(tmp.path() / "link2.json"));
    EXPECT_EQ(fs::read_symlink(tmp.path() / "link.json"), "real/scene.json");
    EXPECT_EQ(scene_test::readBytes(tmp.path() / "real/scene.json"), "new");
    EXPECT_EQ(entries(tmp.path()), (std::vector<std::string>{"link.json", "link2.json", "real"}));
    EXPECT_EQ(entries(tmp.path() / "real"), std::vector<std::string>{"scene.json"});
}

TEST(WriteDestination, AFailedWriteThroughALinkLeavesNoTemporaryFileInTheTargetsFolder)
{
    scene_test::TempDir tmp;
    fs::create_directory(tmp.path() / "real");
    scene_test::writeBytes(tmp.path() / "real/scene.json", "old");
    fs::create_symlink(tmp.path() / "real/scene.json", tmp.path() / "link.json"); // absolute
    for (int64_t after : {0, 2, 100}) {
        scene::WriteResult w = scene::writeFileAtomic(tmp.path() / "link.json", "new bytes", {.failAfterBytes = after});
        EXPECT_FALSE(w.ok);
        EXPECT_NE(w.error.find("simulated failure"), std::string::npos) << w.error;
        EXPECT_EQ(entries(tmp.path() / "real"), std::vector<std::string>{"scene.json"}) << after;
        EXPECT_EQ(scene_test::readBytes(tmp.path() / "real/scene.json"), "old");
    }
    EXPECT_TRUE(fs::is_symlink(tmp.path() / "link.json"));
}

TEST(WriteDestination, ADanglingLinkOrALoopIsRefused)
{
    scene_test::TempDir tmp;
    const fs::path dangling = tmp.path() / "dangling.json";
    fs::create_symlink("missing/scene.json", dangling);
    expectRefused(dangling, "cannot write " + dangling.string() + ": it is a symbolic link to " +
                                (tmp.path() / "missing/scene.json").string() + ", which does not exist");
    const fs::path a = tmp.path() / "a.json", b = tmp.path() / "b.json";
    fs::create_symlink("b.json", a);
    fs::create_symlink("a.json", b);
    expectRefused(a, "cannot write " + a.string() + ": too many levels of symbolic links");
    EXPECT_EQ(entries(tmp.path()), (std::vector<std::string>{"a.json", "b.json", "dangling.json"}));
}

// A device node of our own (the one /dev/null is), so a broken check cannot damage the real one.
TEST(WriteDestination, ADeviceIsRefusedAndStaysADevice)
{
    scene_test::TempDir tmp;
    const fs::path device = tmp.path() / "null";
    if (::mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
        GTEST_SKIP() << "mknod needs root here: " << std::strerror(errno);
    expectRefused(device, "cannot write " + device.string() + ": not a regular file (a character device)");
    const fs::path link = tmp.path() / "out.json";
    fs::create_symlink("null", link);
    expectRefused(link, "cannot write " + link.string() + " (a link to " + device.string() +
                            "): not a regular file (a character device)");
    EXPECT_TRUE(fs::is_character_file(device));
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(entries(tmp.path()), (std::vector<std::string>{"null", "out.json"}));
}

TEST(WriteDestination, AFifoASocketAndAFolderAreRefused)
{
    scene_test::TempDir tmp;
    const fs::path fifo = tmp.path() / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    expectRefused(fifo, "cannot write " + fifo.string() + ": not a regular file (a FIFO)");
    EXPECT_TRUE(fs::is_fifo(fifo));

    const fs::path socket = tmp.path() / "sock";
    int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    ASSERT_LT(socket.string().size(), sizeof(address.sun_path));
    std::strcpy(address.sun_path, socket.c_str());
    ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)), 0) << std::strerror(errno);
    expectRefused(socket, "cannot write " + socket.string() + ": not a regular file (a socket)");
    EXPECT_TRUE(fs::is_socket(socket));
    ::close(fd);

    const fs::path folder = tmp.path() / "out.json";
    fs::create_directory(folder);
    expectRefused(folder, "cannot write " + folder.string() + ": not a regular file (a folder)");
    EXPECT_TRUE(fs::is_directory(folder));
    EXPECT_EQ(entries(tmp.path()), (std::vector<std::string>{"fifo", "out.json", "sock"}));
}

// Also as root, who could write either: the mode bits say read-only, and rename would ignore them.
TEST(WriteDestination, AReadOnlyFileOrFolderIsRefused)
{
    scene_test::TempDir tmp;
    const fs::path file = tmp.path() / "scene.json";
    scene_test::writeBytes(file, "old");
    fs::permissions(file, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    expectRefused(file, "cannot write " + file.string() + ": the file is read-only");
    EXPECT_EQ(scene_test::readBytes(file), "old");

    const fs::path folder = tmp.path() / "locked";
    fs::create_directory(folder);
    fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    expectRefused(folder / "new.json", "cannot write " + (folder / "new.json").string() + ": folder " +
                                           folder.string() + " is not writable");
    EXPECT_TRUE(entries(folder).empty());
    fs::permissions(folder, fs::perms::owner_all);
}

TEST(WriteDestination, AMissingFolderOrNoNameIsToldUpFront)
{
    expectRefused("", "cannot write an empty path");
    scene_test::TempDir tmp;
    const fs::path path = tmp.path() / "no/such/x.json";
    EXPECT_EQ(scene::destinationProblem(path),
              "cannot write " + path.string() + ": folder " + (tmp.path() / "no/such").string() + " does not exist");
}

TEST(WriteDestination, ReplacingAsRootKeepsTheOwner)
{
    if (::geteuid() != 0)
        GTEST_SKIP() << "only root can give a file to another user";
    scene_test::TempDir tmp;
    const fs::path file = tmp.path() / "scene.json";
    scene_test::writeBytes(file, "old");
    ASSERT_EQ(::chown(file.c_str(), 4321, 4322), 0);
    ASSERT_TRUE(scene::writeFileAtomic(file, "new").ok);
    struct stat st {};
    ASSERT_EQ(::stat(file.c_str(), &st), 0);
    EXPECT_EQ(st.st_uid, 4321u);
    EXPECT_EQ(st.st_gid, 4322u);
}

TEST(WriteDestination, StaleTemporaryFilesOfTheSameOutputAreRemoved)
{
    scene_test::TempDir tmp;
    const fs::path file = tmp.path() / "scene.json";
    const fs::path stale = tmp.path() / ".scene.json.tmp-AbC123";
    const fs::path fresh = tmp.path() / ".scene.json.tmp-Fresh1";     // a writer that just created it
    const fs::path other = tmp.path() / ".other.json.tmp-AbC123";     // another output's
    const fs::path unlike = tmp.path() / ".scene.json.tmp-AbC123.bak"; // not a name a writer makes
    for (const fs::path& p : {stale, fresh, other, unlike})
        scene_test::writeBytes(p, std::string(4096, 'x'));
    for (const fs::path& p : {stale, other, unlike})
        setAge(p, 3600);
    ASSERT_TRUE(scene::writeFileAtomic(file, "new").ok);
    EXPECT_EQ(entries(tmp.path()), (std::vector<std::string>{".other.json.tmp-AbC123", ".scene.json.tmp-AbC123.bak",
                                                             ".scene.json.tmp-Fresh1", "scene.json"}));
    setAge(fresh, scene::kStaleTempSeconds);
    ASSERT_TRUE(scene::writeFileAtomic(file, "newer").ok);
    EXPECT_FALSE(fs::exists(fresh));
}

// A concurrent writer holds an flock on its temporary file: however old it looks, it is kept.
TEST(WriteDestination, ALockedTemporaryFileOfAConcurrentWriterIsKept)
{
    scene_test::TempDir tmp;
    const fs::path file = tmp.path() / "scene.json";
    const fs::path busy = tmp.path() / ".scene.json.tmp-Busy01";
    scene_test::writeBytes(busy, "half of a big file");
    setAge(busy, 3600);
    int fd = ::open(busy.c_str(), O_RDONLY | O_CLOEXEC);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::flock(fd, LOCK_EX), 0);
    ASSERT_TRUE(scene::writeFileAtomic(file, "new").ok);
    EXPECT_TRUE(fs::exists(busy));
    ::close(fd); // its writer was killed: the lock goes with it
    ASSERT_TRUE(scene::writeFileAtomic(file, "newer").ok);
    EXPECT_FALSE(fs::exists(busy));
    EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"scene.json"});
}

TEST(WriteDestination, TwoWritersOfOneFileEachWriteWholeFilesAndLeaveNoTemporaryFile)
{
    scene_test::TempDir tmp;
    const fs::path file = tmp.path() / "scene.json";
    const std::string a(100000, 'a'), b(50000, 'b');
    std::vector<std::string> errors[2];
    auto writer = [&](int k) {
        for (int i = 0; i < 20; ++i)
            if (scene::WriteResult w = scene::writeFileAtomic(file, k ? b : a); !w.ok)
                errors[k].push_back(w.error);
    };
    std::thread t0(writer, 0), t1(writer, 1);
    t0.join();
    t1.join();
    EXPECT_TRUE(errors[0].empty() && errors[1].empty()) << (errors[0].empty() ? errors[1][0] : errors[0][0]);
    const std::string last = scene_test::readBytes(file);
    EXPECT_TRUE(last == a || last == b) << last.size();
    EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{"scene.json"});
}

// ---- preset paths of a scene saved elsewhere ----

TEST(PresetPath, RewrittenRelativeToTheNewFolder)
{
    EXPECT_EQ(scene::rebasePresetPath("species/oak.json", "/p/scenes", "/p/scenes"), "species/oak.json");
    EXPECT_EQ(scene::rebasePresetPath("species/oak.json", "/p/scenes", "/p/out/deep"), "../../scenes/species/oak.json");
    EXPECT_EQ(scene::rebasePresetPath("../oak.json", "/p/scenes", "/p"), "oak.json");
    EXPECT_EQ(scene::rebasePresetPath("/abs/oak.json", "/p/scenes", "/q"), "/abs/oak.json");
    EXPECT_EQ(scene::rebasePresetPath("species/oak.json", "scenes", "scenes/./"), "species/oak.json");
    EXPECT_EQ(scene::rebasePresetPath("species/oak.json", "scenes", ""), "scenes/species/oak.json");
    EXPECT_EQ(scene::rebasePresetPath("species/oak.json", "", "out"), "../species/oak.json");
}

scene::Species withoutPreset(scene::Species s)
{
    s.preset.reset();
    return s;
}

TEST(PresetPath, ASceneSavedIntoAnotherFolderStillFindsItsPresets)
{
    scene_test::TempDir tmp;
    const fs::path source = scene_test::sourceDir() / "scenes/forest.json";
    scene::LoadResult a = scene::loadScene(source);
    ASSERT_TRUE(a.scene);
    ASSERT_TRUE(a.scene->species[0].preset);
    fs::create_directories(tmp.path() / "other/dir");
    const fs::path out = tmp.path() / "other/dir/f.json";

    // As before: written as they are, and the saved file does not load.
    ASSERT_TRUE(scene::saveScene(*a.scene, out).ok);
    EXPECT_FALSE(scene::loadScene(out).scene);

    ASSERT_TRUE(scene::saveScene(*a.scene, out, {.presetFolder = source.parent_path()}).ok);
    scene::LoadResult b = scene::loadScene(out);
    ASSERT_TRUE(b.scene) << scene::formatError(b.errors[0]);
    ASSERT_EQ(b.scene->species.size(), a.scene->species.size());
    for (size_t i = 0; i < a.scene->species.size(); ++i) {
        const scene::Species &was = a.scene->species[i], &now = b.scene->species[i];
        EXPECT_EQ(withoutPreset(was), withoutPreset(now));
        ASSERT_EQ(bool(was.preset), bool(now.preset));
        if (was.preset) {
            EXPECT_FALSE(fs::path(*now.preset).is_absolute()) << *now.preset;
            EXPECT_TRUE(fs::equivalent(source.parent_path() / *was.preset, out.parent_path() / *now.preset));
        }
    }
    // The rest of the Document is as it was; saved again from there, the paths stay the same.
    scene::Scene rest = *b.scene;
    rest.species = a.scene->species;
    EXPECT_EQ(rest, *a.scene);
    const std::string bytes = scene_test::readBytes(out);
    ASSERT_TRUE(scene::saveScene(*b.scene, out, {.presetFolder = out.parent_path()}).ok);
    EXPECT_EQ(scene_test::readBytes(out), bytes);
}

TEST(PresetPath, SavedBesideItsSourceTheFileIsWrittenAsRead)
{
    const fs::path source = scene_test::sourceDir() / "scenes/forest.json";
    scene::LoadResult a = scene::loadScene(source);
    ASSERT_TRUE(a.scene);
    scene_test::TempDir tmp;
    const fs::path copy = tmp.path() / "scenes";
    fs::copy(scene_test::sourceDir() / "scenes", copy, fs::copy_options::recursive);
    scene::LoadResult c = scene::loadScene(copy / "forest.json");
    ASSERT_TRUE(c.scene);
    // Through another spelling of the same folder, too.
    ASSERT_TRUE(scene::saveScene(*c.scene, copy / "species/../again.json", {.presetFolder = copy / "."}).ok);
    EXPECT_EQ(scene_test::readBytes(copy / "again.json"), scene::serializeScene(*a.scene));
    scene::LoadResult back = scene::loadScene(copy / "again.json");
    ASSERT_TRUE(back.scene);
    EXPECT_EQ(*back.scene, *a.scene);
}

} // namespace
