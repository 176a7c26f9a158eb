// Wind and the sky model on lavapipe under the validation layer: a windy frame is a fixed function of
// the scene and the animation time; the wind moves trees and nothing else; strength 0 draws exactly as
// no wind; two times of day give different suns and skies.
#include "image_compare.h"
#include "vulkan_environment.h"
#include "grown/render_scene.h"

#include "engine/headless.h"
#include "engine/sky_model.h"
#include "engine/vk/device.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace sylva;
using sylva::testing::gVulkan;

namespace {

constexpr uint32_t kWidth = 320, kHeight = 180; // small: each case renders a few frames

// render_forest grown once for every case (growth is not what these test).
GrownScene& forest()
{
    static std::unique_ptr<GrownScene> grown = [] {
        auto g = std::make_unique<GrownScene>();
        std::vector<std::string> errors;
        GrowSceneOptions options;
        options.progress = false;
        EXPECT_TRUE(growScene(std::string(SYLVA_SOURCE_DIR) + "/tests/scenes/render_forest.json", options, *g, errors));
        return g;
    }();
    return *grown;
}

struct Shot {
    std::optional<scene::Wind> wind;
    std::optional<scene::Sky> sky;
    double time = 0;
    bool trees = true;
};

std::vector<uint8_t> render(const Shot& shot)
{
    GrownScene& grown = forest();
    grown.scene.wind = shot.wind;
    grown.scene.sky = shot.sky;
    engine::RendererOptions options;
    options.framesInFlight = 1;
    engine::Renderer renderer(gVulkan->device, options);
    uploadScene(grown, renderer);
    if (!shot.trees)
        renderer.setInstances({});
    renderer.setLighting(sceneLighting(grown));
    renderer.setTime(shot.time);
    engine::OffscreenTarget target(gVulkan->device, kWidth, kHeight);
    target.renderFrame(renderer, sceneCamera(grown, "").value_or(engine::Camera{}), true);
    grown.scene.wind.reset();
    grown.scene.sky.reset();
    return target.pixels();
}

constexpr scene::Wind kGale{2.5, 60, 0.6, 8, 30};

bool differs(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, size_t pixel)
{
    for (int c = 0; c < 3; ++c)
        if (a[pixel * 4 + c] != b[pixel * 4 + c])
            return true;
    return false;
}

TEST(Wind, AWindyFrameIsTheSameInTwoRenders)
{
    const uint32_t errors = engine::validationErrorCount();
    std::vector<uint8_t> a = render({kGale, {}, 2.75});
    std::vector<uint8_t> b = render({kGale, {}, 2.75});
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(a == b);
    EXPECT_EQ(engine::validationErrorCount(), errors);
}

TEST(Wind, StrengthZeroIsBitIdenticalToNoWind)
{
    std::vector<uint8_t> none = render({{}, {}, 3.7});
    scene::Wind calm = kGale;
    calm.strength = 0;
    EXPECT_TRUE(render({calm, {}, 3.7}) == none);
    EXPECT_TRUE(render({calm, {}, 0}) == none);
}

// Frames at different times differ, and only where trees are: within a few pixels (their sway) of
// where the still forest differs from the same view without trees.
TEST(Wind, FramesAtDifferentTimesDifferOnlyWhereTreesAre)
{
    std::vector<uint8_t> still = render({});
    std::vector<uint8_t> bare = render({{}, {}, 0, false});
    std::vector<uint8_t> t1 = render({kGale, {}, 1.0});
    std::vector<uint8_t> t2 = render({kGale, {}, 1.6});
    const int reach = 6; // pixels a crown may sway past its still outline at this size
    std::vector<uint8_t> tree(size_t(kWidth) * kHeight, 0), near(tree.size(), 0);
    for (size_t p = 0; p < tree.size(); ++p)
        tree[p] = differs(still, bare, p);
    for (int y = 0; y < int(kHeight); ++y)
        for (int x = 0; x < int(kWidth); ++x) {
            if (!tree[size_t(y) * kWidth + size_t(x)])
                continue;
            for (int dy = -reach; dy <= reach; ++dy)
                for (int dx = -reach; dx <= reach; ++dx) {
                    int u = std::clamp(x + dx, 0, int(kWidth) - 1), v = std::clamp(y + dy, 0, int(kHeight) - 1);
                    near[size_t(v) * kWidth + size_t(u)] = 1;
                }
        }
    size_t moved = 0, outside = 0, treePixels = 0;
    for (size_t p = 0; p < tree.size(); ++p) {
        treePixels += tree[p];
        if (differs(t1, t2, p)) {
            ++moved;
            outside += !near[p];
        }
    }
    EXPECT_GT(treePixels, tree.size() / 20) << "the view should show trees";
    EXPECT_GT(moved, treePixels / 20) << "the wind should move the trees";
    EXPECT_EQ(outside, 0u) << "pixels changed away from any tree";
}

TEST(Sky, SunFollowsTheTimeOfDay)
{
    // At an equinox the noon sun stands 90 degrees minus the latitude high, due south (+z); it rises
    // in the east (+x) and sets in the west.
    glm::vec3 noon = engine::sunDirectionAt(12, 45, 80);
    EXPECT_NEAR(std::asin(noon.y) * 180 / M_PI, 45, 1.5);
    EXPECT_GT(noon.z, 0.6f);
    EXPECT_NEAR(noon.x, 0, 1e-4);
    EXPECT_GT(engine::sunDirectionAt(8, 45, 172).x, 0.3f);
    EXPECT_LT(engine::sunDirectionAt(16, 45, 172).x, -0.3f);
    EXPECT_LT(engine::sunDirectionAt(0, 45, 172).y, 0.0f);
    // The evening sun is redder than the noon sun.
    glm::vec3 evening = engine::sunRadiance(engine::sunDirectionAt(19.5, 45, 172), 3);
    glm::vec3 midday = engine::sunRadiance(noon, 3);
    EXPECT_GT(evening.x / evening.z, 1.5f * midday.x / midday.z);
}

TEST(Sky, TwoTimesOfDayGiveDifferentSkies)
{
    std::vector<uint8_t> morning = render({{}, scene::Sky{8, 45, 172, 3}});
    std::vector<uint8_t> evening = render({{}, scene::Sky{19.5, 45, 172, 3}});
    std::vector<uint8_t> gradient = render({});
    // The top rows are sky in render_forest's camera: their mean colour.
    auto skyMean = [](const std::vector<uint8_t>& img) {
        glm::dvec3 sum(0);
        for (size_t p = 0; p < size_t(kWidth) * 10; ++p)
            sum += glm::dvec3(img[p * 4], img[p * 4 + 1], img[p * 4 + 2]);
        return sum / double(kWidth * 10);
    };
    glm::dvec3 m = skyMean(morning), e = skyMean(evening), g = skyMean(gradient);
    EXPECT_GT(glm::length(m - e), 10.0) << "morning and evening skies should differ";
    EXPECT_GT(glm::length(m - g), 3.0) << "the model should not be the gradient sky";
    EXPECT_GT(m.z, e.z) << "the morning sky should be the bluer";
    EXPECT_FALSE(morning == evening);
}

} // namespace
