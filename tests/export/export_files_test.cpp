// glTF export on disk: files written atomically and read back, failures that leave nothing behind,
// and the set of files the Khronos validator test checks (ExportFiles.*).
#include "export_test_util.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

namespace export_test {
namespace {

namespace fs = std::filesystem;

class TempDir {
public:
    TempDir()
    {
        std::string tmpl = (fs::temp_directory_path() / "sylva-export-XXXXXX").string();
        EXPECT_NE(::mkdtemp(tmpl.data()), nullptr);
        path_ = tmpl;
    }
    ~TempDir()
    {
        std::error_code ec;
        fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

std::vector<uint8_t> readFile(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> entries(const fs::path& dir)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

sylva::ExportResult exportSmallForest(const sylva::ExportOptions& options = {})
{
    auto grown = growScene(smallForest());
    return sylva::buildGltf(sylva::makeExportInput(*grown, nullptr),
                            options);
}

TEST(WriteExportFile, WritesTheBytesAndTinyGltfLoadsTheFile)
{
    TempDir dir;
    sylva::ExportResult result = exportSmallForest();
    ASSERT_TRUE(result.ok);
    fs::path path = dir.path() / "forest.glb";
    scene::WriteResult written = sylva::writeExportFile(path, result.bytes);
    ASSERT_TRUE(written.ok) << written.error;
    EXPECT_EQ(readFile(path), result.bytes);
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"forest.glb"});

    tinygltf::Model model;
    ASSERT_TRUE(loadModel(readFile(path), sylva::GltfFormat::Binary, model));
    EXPECT_EQ(model.meshes.size(), result.stats.meshes);
    EXPECT_EQ(model.nodes.size(), result.stats.nodes);
}

TEST(WriteExportFile, GltfTextIsOneSelfContainedFile)
{
    TempDir dir;
    sylva::ExportOptions options;
    options.format = sylva::GltfFormat::Text;
    sylva::ExportResult result = exportSmallForest(options);
    ASSERT_TRUE(result.ok);
    fs::path path = dir.path() / "forest.gltf";
    ASSERT_TRUE(sylva::writeExportFile(path, result.bytes).ok);
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"forest.gltf"});
    // Read from memory with no folder to look in: it must need no other file.
    tinygltf::Model model;
    ASSERT_TRUE(loadModel(readFile(path), sylva::GltfFormat::Text, model));
    EXPECT_EQ(model.meshes.size(), result.stats.meshes);
}

TEST(WriteExportFile, AFailedWriteLeavesNoFile)
{
    TempDir dir;
    sylva::ExportResult result = exportSmallForest();
    ASSERT_TRUE(result.ok);
    fs::path path = dir.path() / "forest.glb";
    for (int64_t after : {int64_t(0), int64_t(100), int64_t(result.bytes.size() / 2)}) {
        scene::WriteResult written = sylva::writeExportFile(path, result.bytes, {.failAfterBytes = after});
        EXPECT_FALSE(written.ok);
        EXPECT_NE(written.error.find("cannot write"), std::string::npos) << written.error;
        EXPECT_TRUE(entries(dir.path()).empty()) << "after " << after << " bytes";
    }
}

TEST(WriteExportFile, AFailedWriteKeepsTheOldFile)
{
    TempDir dir;
    sylva::ExportResult result = exportSmallForest();
    fs::path path = dir.path() / "forest.glb";
    std::vector<uint8_t> old = {'o', 'l', 'd'};
    ASSERT_TRUE(sylva::writeExportFile(path, old).ok);
    EXPECT_FALSE(sylva::writeExportFile(path, result.bytes, {.failAfterBytes = 4096}).ok);
    EXPECT_EQ(readFile(path), old);
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"forest.glb"});
}

TEST(WriteExportFile, AMissingFolderIsAnError)
{
    TempDir dir;
    scene::WriteResult written = sylva::writeExportFile(dir.path() / "no/such/folder/x.glb", std::vector<uint8_t>{1, 2});
    EXPECT_FALSE(written.ok);
    EXPECT_NE(written.error.find("No such file or directory"), std::string::npos) << written.error;
    EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(WriteExportFile, AFolderAtTheDestinationIsLeftAlone)
{
    TempDir dir;
    fs::create_directory(dir.path() / "out.glb");
    scene::WriteResult written = sylva::writeExportFile(dir.path() / "out.glb", std::vector<uint8_t>{1, 2});
    EXPECT_FALSE(written.ok);
    EXPECT_NE(written.error.find("not a regular file"), std::string::npos) << written.error;
    EXPECT_TRUE(fs::is_directory(dir.path() / "out.glb"));
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"out.glb"});
}

TEST(WriteExportFile, DevFullIsRefusedNotReplaced)
{
    struct stat before {};
    if (::stat("/dev/full", &before) != 0)
        GTEST_SKIP() << "no /dev/full";
    scene::WriteResult written = sylva::writeExportFile("/dev/full", std::vector<uint8_t>{1, 2, 3});
    EXPECT_FALSE(written.ok);
    struct stat after {};
    ASSERT_EQ(::stat("/dev/full", &after), 0);
    EXPECT_TRUE(S_ISCHR(after.st_mode));
    EXPECT_EQ(after.st_rdev, before.st_rdev);
}

// Also for root, who could write there: the folder's mode says read-only.
TEST(WriteExportFile, AReadOnlyFolderIsAnError)
{
    TempDir dir;
    fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
    scene::WriteResult written = sylva::writeExportFile(dir.path() / "x.glb", std::vector<uint8_t>{1});
    EXPECT_FALSE(written.ok);
    EXPECT_EQ(written.error, "cannot write " + (dir.path() / "x.glb").string() + ": folder " + dir.path().string() +
                                 " is not writable");
    EXPECT_TRUE(entries(dir.path()).empty());
}

// The files the Khronos validator CTest checks: $SYLVA_EXPORT_OUT when set (the fixture), else a
// temporary folder (then this test only proves they can be written and loaded).
TEST(ExportFiles, WriteEveryVariantForTheValidator)
{
    std::unique_ptr<TempDir> temp;
    fs::path out;
    if (const char* env = std::getenv("SYLVA_EXPORT_OUT"); env && *env) {
        out = env;
        fs::remove_all(out);
    } else {
        temp = std::make_unique<TempDir>();
        out = temp->path();
    }
    fs::create_directories(out / "broken");

    struct Case {
        fs::path scene;
        std::string file;
        sylva::GltfFormat format;
        bool leaves = true, instancing = true, terrain = false;
    };
    std::vector<Case> cases;
    for (const auto& entry : fs::directory_iterator(sourceDir() / "scenes/paper"))
        if (entry.path().extension() == ".json") {
            cases.push_back({entry.path(), entry.path().stem().string() + ".glb", sylva::GltfFormat::Binary});
            cases.push_back({entry.path(), entry.path().stem().string() + "_terrain.gltf", sylva::GltfFormat::Text,
                             true, true, true});
        }
    cases.push_back({smallForest(), "small_forest.glb", sylva::GltfFormat::Binary});
    cases.push_back({smallForest(), "small_forest_plain.glb", sylva::GltfFormat::Binary, true, false});
    cases.push_back({smallForest(), "small_forest_bark.glb", sylva::GltfFormat::Binary, false, true});
    cases.push_back({smallForest(), "small_forest_terrain.gltf", sylva::GltfFormat::Text, true, true, true});
    // A sketched tree with predictions (left out of the file) and leaves.
    cases.push_back({sourceDir() / "tests/scenes/sketch_predicted.json", "sketch_predicted.glb", sylva::GltfFormat::Binary});
    // The same with a drawn leaf shape: its own leaf texture.
    cases.push_back({sourceDir() / "tests/scenes/sketch_leaf_shape.json", "sketch_leaf_shape.glb", sylva::GltfFormat::Binary});

    for (const Case& c : cases) {
        auto grown = growScene(c.scene);
        sylva::ExportOptions options;
        options.format = c.format;
        options.leaves = c.leaves;
        options.instancing = c.instancing;
        Exported exported = exportGrown(*grown, options, c.terrain);
        ASSERT_TRUE(exported.result.ok) << c.file;
        checkExport(*grown, options, exported, c.terrain);
        scene::WriteResult written = sylva::writeExportFile(out / c.file, exported.result.bytes);
        ASSERT_TRUE(written.ok) << written.error;

        if (c.file == "small_forest.glb") {
            // A deliberately broken copy: the validator must reject it (checked by its own CTest).
            tinygltf::Model broken = exported.model;
            broken.accessors[0].maxValues[0] += 1.0;
            tinygltf::TinyGLTF writer;
            std::ostringstream stream;
            ASSERT_TRUE(writer.WriteGltfSceneToStream(&broken, stream, false, true));
            std::string bytes = stream.str();
            ASSERT_TRUE(sylva::writeExportFile(out / "broken/bad_bounds.glb",
                                               std::vector<uint8_t>(bytes.begin(), bytes.end()))
                            .ok);
        }
    }
    EXPECT_EQ(entries(out).size(), cases.size() + 1); // the files and "broken"
}

} // namespace
} // namespace export_test
