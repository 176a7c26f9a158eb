// The loader never crashes and never returns half a scene, whatever the bytes.
#include "test_paths.h"

#include "growth/rng.h"
#include "growth/scene/scene_load.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {

std::string readText(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void expectConsistent(const scene::LoadResult& r)
{
    EXPECT_EQ(r.scene.has_value(), r.errors.empty());
}

// Paper scenes have no presets, so their text parses on its own.
const char* kScene = "scenes/paper/fig4_independent.json";

TEST(Robustness, EveryTruncationFailsCleanly)
{
    std::string text = readText(scene_test::sourceDir() / kScene);
    ASSERT_GT(text.size(), 100u);
    ASSERT_TRUE(scene::parseScene(text, "whole.json").scene);
    // The text ends with "}\n": every shorter prefix misses the closing brace.
    for (size_t n = 0; n + 2 <= text.size(); ++n) {
        scene::LoadResult r = scene::parseScene(std::string_view(text).substr(0, n), "cut.json");
        ASSERT_FALSE(r.scene) << "prefix of " << n << " bytes loaded";
        ASSERT_FALSE(r.errors.empty());
    }
}

TEST(Robustness, RandomByteChangesNeverCrash)
{
    std::string text = readText(scene_test::sourceDir() / kScene);
    growth::Pcg32 rng(99);
    int loaded = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::string mutated = text;
        int edits = rng.uniformInt(1, 4);
        for (int e = 0; e < edits; ++e)
            mutated[size_t(rng.uniformInt(0, int(mutated.size()) - 1))] = char(rng.next() & 0xff);
        scene::LoadResult r = scene::parseScene(mutated, "mutated.json");
        expectConsistent(r);
        loaded += r.scene.has_value();
    }
    EXPECT_LT(loaded, 3000); // most changes break something
}

TEST(Robustness, RandomBytesNeverCrash)
{
    growth::Pcg32 rng(7);
    for (int trial = 0; trial < 500; ++trial) {
        std::string bytes(size_t(rng.uniformInt(0, 300)), '\0');
        for (char& c : bytes)
            c = char(rng.next() & 0xff);
        scene::LoadResult r = scene::parseScene(bytes, "noise.bin");
        EXPECT_FALSE(r.scene);
        EXPECT_FALSE(r.errors.empty());
    }
}

TEST(Robustness, DeepObjectsAndArraysMixedStopAtTheLimit)
{
    std::string text;
    for (int i = 0; i < 100000; ++i)
        text += i % 2 ? "[" : "{\"a\":";
    scene::LoadResult r = scene::parseScene(text, "deep.json");
    EXPECT_FALSE(r.scene);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_NE(r.errors[0].reason.find("nested deeper"), std::string::npos);
}

TEST(Robustness, ManyDuplicateKeysAreAllReported)
{
    std::string text = R"({"format": "sylva-scene", "version": 1, "seed": 1, "seed": 2, "seed": {"x": [1, {"y": 2}]}})";
    scene::LoadResult r = scene::parseScene(text, "dup.json");
    EXPECT_FALSE(r.scene);
    ASSERT_EQ(r.errors.size(), 2u);
    EXPECT_EQ(r.errors[0].pointer, "/seed");
    EXPECT_EQ(r.errors[1].pointer, "/seed");
}

} // namespace
