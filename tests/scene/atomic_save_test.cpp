// Saving is atomic: a failed write leaves the old file byte for byte and no temporary file.
#include "scene_test_util.h"

#include "growth/scene/scene_load.h"
#include "growth/scene/scene_save.h"

#include <gtest/gtest.h>

namespace {

scene::Scene sampleScene(uint64_t seed) { return scene_test::oneTreeScene(seed); }

size_t filesIn(const std::filesystem::path& dir)
{
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir))
        ++n;
    return n;
}

TEST(AtomicSave, WritesAFileThatLoadsBack)
{
    scene_test::TempDir tmp;
    const auto path = tmp.path() / "a.json";
    scene::WriteResult w = scene::saveScene(sampleScene(5), path);
    ASSERT_TRUE(w.ok) << w.error;
    scene::LoadResult r = scene::loadScene(path);
    ASSERT_TRUE(r.scene);
    EXPECT_TRUE(*r.scene == sampleScene(5));
    EXPECT_EQ(filesIn(tmp.path()), 1u);
    EXPECT_EQ(std::filesystem::status(path).permissions() & std::filesystem::perms::owner_read,
              std::filesystem::perms::owner_read);
}

TEST(AtomicSave, FailedWriteLeavesTheOldFileUntouched)
{
    scene_test::TempDir tmp;
    const auto path = tmp.path() / "scene.json";
    ASSERT_TRUE(scene::saveScene(sampleScene(5), path).ok);
    const std::string before = scene_test::readBytes(path);
    for (int64_t failAfter : {int64_t(0), int64_t(1), int64_t(17), int64_t(before.size() - 1), int64_t(1 << 20)}) {
        SCOPED_TRACE(failAfter);
        scene::WriteResult w = scene::saveScene(sampleScene(6), path, {.failAfterBytes = failAfter});
        EXPECT_FALSE(w.ok);
        EXPECT_NE(w.error.find("simulated"), std::string::npos) << w.error;
        EXPECT_EQ(scene_test::readBytes(path), before);
        EXPECT_EQ(filesIn(tmp.path()), 1u) << "a temporary file was left behind";
    }
    ASSERT_TRUE(scene::saveScene(sampleScene(6), path).ok);
    EXPECT_NE(scene_test::readBytes(path), before);
    EXPECT_EQ(filesIn(tmp.path()), 1u);
}

TEST(AtomicSave, FailedFirstWriteCreatesNothing)
{
    scene_test::TempDir tmp;
    const auto path = tmp.path() / "new.json";
    EXPECT_FALSE(scene::saveScene(sampleScene(5), path, {.failAfterBytes = 3}).ok);
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_EQ(filesIn(tmp.path()), 0u);
}

TEST(AtomicSave, MissingFolderIsAnErrorNotACrash)
{
    scene_test::TempDir tmp;
    scene::WriteResult w = scene::saveScene(sampleScene(5), tmp.path() / "no/such/dir/x.json");
    EXPECT_FALSE(w.ok);
    EXPECT_NE(w.error.find("No such file or directory"), std::string::npos) << w.error;
}

TEST(AtomicSave, ReplacingKeepsTheFileMode)
{
    scene_test::TempDir tmp;
    const auto path = tmp.path() / "m.json";
    ASSERT_TRUE(scene::saveScene(sampleScene(5), path).ok);
    std::filesystem::permissions(path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    ASSERT_TRUE(scene::saveScene(sampleScene(6), path).ok);
    EXPECT_EQ(std::filesystem::status(path).permissions(),
              std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
}

} // namespace
