// The bounded reader (growth/scene/bounded_read.h) and what the loaders make of its limits: only
// regular files, a cap per kind, a bounded parse, and messages that name the problem exactly.
#include "growth/scene/bounded_read.h"
#include "growth/scene/command_json.h"
#include "growth/scene/scene_load.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

class BoundedRead : public testing::Test {
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("sylva_bounded_read_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path write(const std::string& name, const std::string& text)
    {
        fs::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }

    // A file of `size` zero bytes that takes no disk space.
    fs::path sparse(const std::string& name, uint64_t size)
    {
        fs::path p = write(name, "");
        fs::resize_file(p, size);
        return p;
    }

    fs::path dir_;
};

const char* kScene = R"({"format": "sylva-scene", "version": 1, "trees": [)"
                     R"({"id": 1, "position": [0, 0], "volumes": [{"cb": [0, 0, 0], "ct": [0, 5, 0], "wb": 2, "wt": 1}]}]})";

TEST_F(BoundedRead, ReadsARegularFileWhole)
{
    scene::InputRead r = scene::readInput(write("a.json", "hello"), scene::InputKind::Scene);
    ASSERT_TRUE(r.bytes) << r.error;
    EXPECT_EQ(*r.bytes, "hello");
}

TEST_F(BoundedRead, RefusesDevicesWithoutReading)
{
    EXPECT_EQ(scene::readInput("/dev/zero", scene::InputKind::Scene).error, "not a regular file (a character device)");
    EXPECT_EQ(scene::readInput("/dev/urandom", scene::InputKind::Preset).error, "not a regular file (a character device)");
}

TEST_F(BoundedRead, RefusesADirectory)
{
    EXPECT_EQ(scene::readInput(dir_, scene::InputKind::Script).error, "not a regular file (a folder)");
}

TEST_F(BoundedRead, RefusesAFifoWithoutWaitingForAWriter)
{
    const fs::path fifo = dir_ / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(scene::readInput(fifo, scene::InputKind::Scene).error, "not a regular file (a FIFO)");
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST_F(BoundedRead, RefusesASocket)
{
    const fs::path path = dir_ / "sock";
    int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    ASSERT_LT(path.string().size(), sizeof addr.sun_path);
    std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", path.c_str());
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
    EXPECT_EQ(scene::readInput(path, scene::InputKind::Image).error, "not a regular file (a socket)");
    ::close(fd);
}

TEST_F(BoundedRead, MissingFileSaysCannotOpen)
{
    EXPECT_EQ(scene::readInput(dir_ / "none.json", scene::InputKind::Scene).error,
              "cannot open: No such file or directory");
}

TEST_F(BoundedRead, EachKindHasItsCapCheckedBeforeReading)
{
    const uint64_t preset = scene::inputLimit(scene::InputKind::Preset).maxBytes;
    EXPECT_EQ(preset, 4u << 20);
    scene::InputRead atCap = scene::readInput(sparse("at_cap.json", preset), scene::InputKind::Preset);
    ASSERT_TRUE(atCap.bytes) << atCap.error;
    EXPECT_EQ(atCap.bytes->size(), preset);
    EXPECT_EQ(scene::readInput(sparse("over.json", preset + 1), scene::InputKind::Preset).error,
              "too large: 4194305 bytes (a species preset is at most 4 MiB)");
    // A scene's cap, far beyond memory's reach were it read: the size alone refuses it.
    EXPECT_EQ(scene::readInput(sparse("huge.json", uint64_t(1) << 40), scene::InputKind::Scene).error,
              "too large: 1099511627776 bytes (a scene is at most 128 MiB)");
    for (const scene::InputLimit& l : scene::inputLimits())
        EXPECT_EQ(scene::readInput(sparse("over_kind.json", l.maxBytes + 1), l.kind).error,
                  "too large: " + std::to_string(l.maxBytes + 1) + " bytes (" + l.name + " is at most " +
                      scene::capText(l.maxBytes) + ")");
}

TEST_F(BoundedRead, APresetNamingADeviceIsRefusedAtItsPointer)
{
    std::string text = R"({"format": "sylva-scene", "version": 1, "species": [{"preset": "/dev/urandom"}]})";
    scene::LoadResult r = scene::parseScene(text, (dir_ / "s.json").string());
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].pointer, "/species/0/preset");
    EXPECT_EQ(r.errors[0].reason, "preset /dev/urandom: not a regular file (a character device)");
}

TEST_F(BoundedRead, AScriptThatIsADeviceIsRefused)
{
    scene::LoadResult doc = scene::parseScene(kScene, "s.json");
    ASSERT_TRUE(doc.scene);
    scene::ScriptLoadResult r = scene::loadScript("/dev/zero", *doc.scene);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(scene::formatError(r.errors[0]), "/dev/zero: not a regular file (a character device)");
}

TEST(StrictParse, MinusZeroIsZeroForEveryField)
{
    std::string text = R"({"format": "sylva-scene", "version": 1, "seed": -0, "trees": [)"
                       R"({"id": -0, "seed": -0, "position": [-0, 0], "volumes": [{"cb": [0, 0, 0], "ct": [0, 5, 0], "wb": 2, "wt": 1}]}]})";
    scene::LoadResult r = scene::parseScene(text, "z.json");
    ASSERT_TRUE(r.scene) << (r.errors.empty() ? "" : scene::formatError(r.errors[0]));
    EXPECT_EQ(r.scene->seed, 0u);
    EXPECT_EQ(r.scene->trees[0].id, 0u);
    EXPECT_EQ(r.scene->trees[0].seed, std::optional<uint64_t>(0));
    // A negative number stays one, and its message says so.
    scene::LoadResult neg = scene::parseScene(R"({"format": "sylva-scene", "version": 1, "seed": -1})", "n.json");
    ASSERT_FALSE(neg.errors.empty());
    EXPECT_EQ(scene::formatError(neg.errors[0]), "n.json: /seed: must be a non-negative integer, got -1");
}

TEST(StrictParse, SyntaxErrorsBetweenMembersNameNoStrayPointer)
{
    // After "version": 1 the parser is between members: the error is the object's (here the file's),
    // not that of the key before it, nor "/" (the pointer of an empty key).
    scene::LoadResult r = scene::parseScene(R"({"format": "sylva-scene", "version": 1,, })", "x.json");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].pointer, "");
    EXPECT_EQ(scene::formatError(r.errors[0]).rfind("x.json: invalid JSON at byte 40, line 1, column 40: ", 0), 0u)
        << scene::formatError(r.errors[0]);
    scene::LoadResult open = scene::parseScene("{", "o.json");
    ASSERT_EQ(open.errors.size(), 1u);
    EXPECT_EQ(open.errors[0].pointer, "");
    // Inside a value it names the value.
    scene::LoadResult inner = scene::parseScene(R"({"trees": [{"id": x}]})", "i.json");
    ASSERT_EQ(inner.errors.size(), 1u);
    EXPECT_EQ(inner.errors[0].pointer, "/trees/0/id");
}

TEST(StrictParse, ControlCharactersAreEscapedInMessages)
{
    std::string text = "{\"format\": \"sylva-scene\", \"version\": 1, \"a\\n\\u001b[31mred\\u009b\": 1}";
    scene::LoadResult r = scene::parseScene(text, "c.json");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].pointer, "/a\n\x1b[31mred\xc2\x9b"); // the pointer itself is exact
    EXPECT_EQ(scene::formatError(r.errors[0]),
              "c.json: /a\\n\\u001b[31mred\\u009b: unknown key \"a\\n\\u001b[31mred\\u009b\"");
    EXPECT_EQ(scene::escapeControls("tab\there\r\x7f ok é"), "tab\\there\\r\\u007f ok é");
}

TEST(StrictParse, ProblemsStopAtTheLimitWithALastLineSayingSo)
{
    std::string text = R"({"format": "sylva-scene", "version": 1)";
    for (int i = 0; i < 5000; ++i)
        text += ", \"k" + std::to_string(i) + "\": 0";
    text += "}";
    scene::LoadResult r = scene::parseScene(text, "many.json");
    EXPECT_FALSE(r.scene);
    ASSERT_EQ(r.errors.size(), scene::kMaxErrors + 1);
    EXPECT_EQ(r.errors[0].reason, "unknown key \"k0\"");
    EXPECT_EQ(scene::formatError(r.errors.back()), "many.json: more problems follow; only the first 1000 are listed");
    // Duplicate keys stop the parse itself at the limit.
    std::string dup = R"({"format": "sylva-scene", "version": 1)";
    for (int i = 0; i < 5000; ++i)
        dup += ", \"seed\": 1";
    dup += "}";
    scene::LoadResult d = scene::parseScene(dup, "dup.json");
    ASSERT_EQ(d.errors.size(), scene::kMaxErrors + 1);
    EXPECT_EQ(d.errors.back().reason, "more problems follow; only the first 1000 are listed");
}

// In a child process (a death test): parses `text` with only 256 MiB of address space to spare and
// exits 0 when the result is exactly the out-of-memory error.
[[noreturn]] void parseWithLittleMemory(const std::string& text)
{
    long pages = 0;
    std::ifstream("/proc/self/statm") >> pages;
    const rlim_t limit = rlim_t(pages) * rlim_t(::sysconf(_SC_PAGESIZE)) + (rlim_t(256) << 20);
    const rlimit rl{limit, limit};
    ::setrlimit(RLIMIT_AS, &rl);
    scene::LoadResult r = scene::parseScene(text, "big.json");
    const bool ok =
        r.errors.size() == 1 && r.errors[0].reason == "out of memory while parsing " + std::to_string(text.size()) + " bytes";
    std::fprintf(stderr, "%s\n", r.errors.empty() ? "no error" : scene::formatError(r.errors[0]).c_str());
    std::_Exit(ok ? 0 : 3);
}

// Running out of memory while parsing is an error, never an abort: nlohmann's destructor allocates,
// so the half-built document is released without allocating (json_strict.h, releaseDom).
TEST(StrictParse, RunningOutOfMemoryIsAnErrorNotAnAbort)
{
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's shadow memory does not fit an address-space limit";
#endif
    std::string text = "[";
    for (int i = 0; i < 10000000; ++i)
        text += "{},";
    text += "{}]"; // 30 MB: about a gigabyte of objects
    EXPECT_EXIT(parseWithLittleMemory(text), testing::ExitedWithCode(0), "big.json: out of memory while parsing 30000004 bytes");
}

TEST(VolumePointer, AVolumeTheGrowerRefusesIsReportedAtTheVolume)
{
    // The top is 1e-300 m above the base: distinct to the loader, no height at all in single precision.
    std::string text = R"({"format": "sylva-scene", "version": 1, "trees": [{"id": 1, "position": [0, 0], "volumes": [)"
                       R"({"cb": [0, 0, 0], "ct": [0, 5, 0], "wb": 2, "wt": 1},)"
                       R"({"kind": "independent", "parent": 0, "attach": [0, 2, 0], "cb": [0, 2, 0], "ct": [0, 2.0000000000000004, 0], "wb": 2, "wt": 1}]}]})";
    scene::LoadResult r = scene::parseScene(text, "v.json");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(scene::formatError(r.errors[0]),
              "v.json: /trees/0/volumes/1: the grower cannot take this volume: a volume has a negative width or no height");
}

} // namespace
