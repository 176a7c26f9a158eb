// One fixture per error class: each must fail to load, name the exact JSON pointer and say why.
#include "test_paths.h"

#include "growth/scene/scene_load.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

struct BadCase {
    const char* file;
    const char* pointer; // the error's exact pointer
    const char* reason;  // a fragment of its reason
};

// gtest prints a failing parameter with this.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

std::string allErrors(const scene::LoadResult& r)
{
    std::string s;
    for (const scene::LoadError& e : r.errors)
        s += scene::formatError(e) + "\n";
    return s;
}

class BadFixture : public testing::TestWithParam<BadCase> {};

TEST_P(BadFixture, FailsWithItsPointerAndReason)
{
    const BadCase& c = GetParam();
    std::filesystem::path path = scene_test::badFixture(c.file);
    scene::LoadResult r = scene::loadScene(path);
    EXPECT_FALSE(r.scene.has_value());
    ASSERT_FALSE(r.errors.empty());
    bool found = false;
    for (const scene::LoadError& e : r.errors)
        found = found || (e.pointer == c.pointer && e.reason.find(c.reason) != std::string::npos);
    EXPECT_TRUE(found) << "expected " << c.pointer << ": ..." << c.reason << "...\ngot:\n" << allErrors(r);
    // The formatted line carries the file and the pointer.
    std::string line = scene::formatError(r.errors[0]);
    EXPECT_EQ(line.rfind(path.string(), 0), 0u) << line;
}

INSTANTIATE_TEST_SUITE_P(
    ErrorClasses, BadFixture,
    testing::Values(
        BadCase{"unknown_key.json", "/trees/0/volumes/0/colour", "unknown key"},
        BadCase{"duplicate_key.json", "/trees/0/id", "duplicate key \"id\""},
        BadCase{"wrong_type.json", "/trees/0/volumes/0/wb", "expected a number, got string"},
        BadCase{"out_of_range.json", "/species/0/volumes/0/tilt/1", "must be in [0, 60], got 75"},
        BadCase{"nan_literal.json", "/trees/0/volumes/0/wb", "invalid JSON at byte"},
        BadCase{"overflow_number.json", "/trees/0/position/0", "1e999"},
        BadCase{"truncated.json", "/trees/0/volumes/0/ct/2", "unexpected end of input"},
        BadCase{"binary_garbage.json", "", "invalid JSON at byte"},
        BadCase{"unsupported_version.json", "/version", "unsupported version 3 (this Sylva reads 1 to 2)"},
        BadCase{"dangling_parent.json", "/trees/0/volumes/1/parent", "dangling parent 5"},
        BadCase{"cyclic_parent.json", "/trees/0/volumes/1/parent", "cyclic parent chain 1 -> 2 -> 1"},
        BadCase{"parent_after.json", "/trees/0/volumes/1/parent", "must come earlier"},
        BadCase{"two_stacked_children.json", "/trees/0/volumes/2/parent", "already has a stacked child"},
        BadCase{"independent_root.json", "/trees/0/volumes/0/kind", "must be stacked"},
        BadCase{"both_forms.json", "/trees/0/volumes/0", "not both"},
        BadCase{"over_budget.json", "/trees/0/volumes/0/firstBuds", "exceeds the branch budget 100"},
        BadCase{"scatter_cannot_fit.json", "/scatter/0/count", "cannot fit"},
        BadCase{"unknown_species.json", "/trees/1/species", "unknown species \"elm\""},
        BadCase{"duplicate_tree_id.json", "/trees/1/id", "duplicate tree id 4 (also /trees/0)"},
        BadCase{"scatter_id_clash.json", "/trees/0/id", "also given to a tree of /scatter/0"},
        BadCase{"not_an_integer.json", "/seed", "must be an integer"},
        BadCase{"wrong_length.json", "/trees/0/position", "expected an array of 2 numbers, got 3"},
        BadCase{"missing_preset.json", "/species/0/preset", "cannot open: No such file or directory"}),
    [](const testing::TestParamInfo<BadCase>& p) {
        std::string name = p.param.file;
        return name.substr(0, name.find('.'));
    });

TEST(LoadErrors, MissingFileSaysCannotOpen)
{
    scene::LoadResult r = scene::loadScene(scene_test::badFixture("no_such_file.json"));
    EXPECT_FALSE(r.scene);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].reason, "cannot open: No such file or directory");
    EXPECT_EQ(r.errors[0].pointer, "");
}

TEST(LoadErrors, DirectoryIsNotARegularFile)
{
    scene::LoadResult r = scene::loadScene(scene_test::badFixture(""));
    EXPECT_FALSE(r.scene);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].reason, "not a regular file (a folder)");
}

TEST(LoadErrors, EmptyFileIsAnError)
{
    scene::LoadResult r = scene::parseScene("", "empty.json");
    EXPECT_FALSE(r.scene);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_NE(r.errors[0].reason.find("empty"), std::string::npos);
}

TEST(LoadErrors, SyntaxErrorNamesTheByteOffset)
{
    scene::LoadResult r = scene::parseScene(R"({"format": "sylva-scene", "version": 1,, })", "x.json");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_NE(r.errors[0].reason.find("invalid JSON at byte 40"), std::string::npos) << r.errors[0].reason;
}

TEST(LoadErrors, DeepNestingStopsAtTheDepthLimit)
{
    std::string text = R"({"format": "sylva-scene", "version": 1, "trees": )";
    text += std::string(200000, '[');
    text += std::string(200000, ']');
    text += "}";
    scene::LoadResult r = scene::parseScene(text, "deep.json");
    EXPECT_FALSE(r.scene);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_NE(r.errors[0].reason.find("nested deeper than 128 levels"), std::string::npos) << r.errors[0].reason;
    EXPECT_EQ(r.errors[0].pointer.rfind("/trees/0/0/0/", 0), 0u);
}

TEST(LoadErrors, EveryErrorIsReportedNotJustTheFirst)
{
    scene::LoadResult r = scene::loadScene(scene_test::badFixture("several_errors.json"));
    EXPECT_FALSE(r.scene);
    std::vector<std::string> pointers;
    for (const scene::LoadError& e : r.errors)
        pointers.push_back(e.pointer);
    EXPECT_EQ(pointers, (std::vector<std::string>{"/branchBudget", "/cameras/0/target", "/trees/0/volumes/0/wt",
                                                  "/trees/0/volumes/0/ct"}))
        << allErrors(r);
}

TEST(LoadErrors, PresetErrorsNameThePresetFileAndItsPointer)
{
    scene::LoadResult r = scene::loadScene(scene_test::badFixture("bad_preset.json"));
    EXPECT_FALSE(r.scene);
    ASSERT_FALSE(r.errors.empty());
    const scene::LoadError& e = r.errors[0];
    EXPECT_EQ(e.file, (scene_test::badFixture("presets/broken_species.json")).lexically_normal().string());
    EXPECT_EQ(e.pointer, "/species/volumes/0/height");
    EXPECT_NE(e.reason.find("must be in (0, 200]"), std::string::npos) << allErrors(r);
}

TEST(LoadErrors, TheFormatKeyIsRequired)
{
    scene::LoadResult r = scene::parseScene(R"({"version": 1})", "x.json");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].pointer, "/format");
    EXPECT_EQ(r.errors[0].reason, "required");
}

TEST(LoadErrors, PointerTokensAreEscaped)
{
    scene::LoadResult r = scene::parseScene(R"({"format": "sylva-scene", "version": 1, "a/b~c": 1})", "x.json");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].pointer, "/a~1b~0c");
}

TEST(LoadErrors, AHugeUnsignedIntegerIsNotASeed)
{
    scene::LoadResult r = scene::parseScene(R"({"format": "sylva-scene", "version": 1, "seed": 18446744073709551616})",
                                            "x.json");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].pointer, "/seed");
    scene::LoadResult ok = scene::parseScene(R"({"format": "sylva-scene", "version": 1, "seed": 18446744073709551615})",
                                             "x.json");
    ASSERT_TRUE(ok.scene);
    EXPECT_EQ(ok.scene->seed, 18446744073709551615ull);
}

TEST(LoadErrors, ASpeciesFileIsNotAScene)
{
    scene::LoadResult r = scene::loadScene(scene_test::sourceDir() / "scenes/species/conifer.json");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].pointer, "/format");
}

// The grower spaces trunk children 4096 apart per stack volume (that spacing fixes every tree's
// seeds), so a volume or template puts out at most 4095 first buds; 4095 still loads.
TEST(LoadErrors, BudCountsStopAt4095)
{
    const std::string head = R"({"format": "sylva-scene", "version": 1, "branchBudget": 1000000, "trees": [{"id": 1,
        "position": [0, 0], "volumes": [{"cb": [0, 0, 0], "ct": [0, 5, 0], "wb": 2, "wt": 1, "firstBuds": )";
    scene::LoadResult over = scene::parseScene(head + "[10, 4096]}]}]}", "buds.json");
    ASSERT_EQ(over.errors.size(), 1u) << allErrors(over);
    EXPECT_EQ(scene::formatError(over.errors[0]),
              "buds.json: /trees/0/volumes/0/firstBuds/1: must be an integer in [0, 4095], got 4096");
    EXPECT_TRUE(scene::parseScene(head + "4095}]}]}", "buds.json").scene);

    scene::LoadResult species = scene::parseScene(
        R"({"format": "sylva-scene", "version": 1, "branchBudget": 1000000, "species": [{"name": "s",
            "volumes": [{"height": 5, "bottomWidth": 2, "topWidth": 1, "firstBuds": 5000}]}]})", "buds.json");
    ASSERT_EQ(species.errors.size(), 1u) << allErrors(species);
    EXPECT_EQ(species.errors[0].pointer, "/species/0/volumes/0/firstBuds");
    // secondBuds stays below the stride too.
    scene::LoadResult second = scene::parseScene(head + "8, \"secondBuds\": 4096}]}]}", "buds.json");
    ASSERT_EQ(second.errors.size(), 1u) << allErrors(second);
    EXPECT_EQ(second.errors[0].pointer, "/trees/0/volumes/0/secondBuds");
}

} // namespace
