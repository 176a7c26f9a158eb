// Render tests: scenes rendered on lavapipe under the validation layer, compared with golden PNGs.
// Zero validation errors are required, during the renders and at device teardown.
#include "image_compare.h"
#include "vulkan_environment.h"
#include "grown/live_forest.h"
#include "grown/render_scene.h"
#include "grown/volume_edits.h"

#include "engine/headless.h"
#include "engine/lod.h"
#include "engine/vk/device.h"
#include "growth/scene/edit_command.h"
#include "growth/scene/expand.h"
#include "growth/tree_builder.h"
#include "growth/tree_hash.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <atomic>
#include <chrono>
#include <set>
#include <cstdlib>
#include <thread>
#include <filesystem>
#include <memory>

using namespace sylva;
using sylva::testing::RgbaImage;
using sylva::testing::VulkanEnvironment;
using sylva::testing::gVulkan;

namespace {

constexpr uint32_t kWidth = 640, kHeight = 360;

std::string sourcePath(const std::string& relative) { return std::string(SYLVA_SOURCE_DIR) + "/" + relative; }

// The scene at scenePath grown, uploaded and drawn from its first camera at kWidth x kHeight. A scene
// that does not grow or has no camera fails the test and gives an empty image (never a crash).
RgbaImage renderScene(const std::string& scenePath, int threads = 0, bool shadows = true, int forcedLod = -1,
                      double time = 0)
{
    GrownScene grown;
    std::vector<std::string> errors;
    GrowSceneOptions options;
    options.threads = threads;
    options.progress = false;
    if (!growScene(sourcePath(scenePath), options, grown, errors)) {
        ADD_FAILURE() << scenePath << " does not grow: " << (errors.empty() ? "" : errors[0]);
        return {};
    }
    std::optional<engine::Camera> camera = sceneCamera(grown, "");
    if (!camera) {
        ADD_FAILURE() << scenePath << " has no camera";
        return {};
    }
    engine::RendererOptions rendererOptions;
    rendererOptions.framesInFlight = 1;
    engine::Renderer renderer(gVulkan->device, rendererOptions);
    uploadScene(grown, renderer);
    engine::Lighting lighting = sceneLighting(grown);
    lighting.shadows = shadows;
    renderer.setLighting(lighting);
    renderer.forceLod(forcedLod);
    renderer.setTime(time); // the wind's animation time, seconds
    engine::OffscreenTarget target(gVulkan->device, kWidth, kHeight);
    target.renderFrame(renderer, *camera, true);
    RgbaImage image;
    image.width = int(kWidth);
    image.height = int(kHeight);
    image.pixels = target.pixels();
    return image;
}

struct GoldenCase {
    const char* name;
    const char* scene;
    sylva::testing::Tolerance tolerance;
    double time = 0; // the animation time drawn (the wind's), seconds
};

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesItsGoldenImage)
{
    const GoldenCase& c = GetParam();
    uint32_t errorsBefore = engine::validationErrorCount();
    RgbaImage actual = renderScene(c.scene, 0, true, -1, c.time);
    EXPECT_EQ(engine::validationErrorCount(), errorsBefore) << "validation errors while rendering " << c.scene;

    std::string golden = sourcePath(std::string("tests/golden/") + c.name + ".png");
    if (const char* bless = std::getenv("SYLVA_BLESS"); bless && std::string(bless) == "1") {
        ASSERT_TRUE(sylva::testing::writePng(golden, actual));
        GTEST_SKIP() << "blessed " << golden;
    }
    RgbaImage expected;
    ASSERT_TRUE(sylva::testing::readPng(golden, expected)) << "no golden " << golden << " (SYLVA_BLESS=1 writes it)";
    sylva::testing::Comparison cmp = sylva::testing::compareImages(actual, expected, c.tolerance);
    if (!cmp.match) {
        std::filesystem::create_directories(SYLVA_RENDER_OUT);
        std::string base = std::string(SYLVA_RENDER_OUT) + "/" + c.name;
        sylva::testing::writePng(base + ".actual.png", actual);
        sylva::testing::writePng(base + ".diff.png", sylva::testing::diffImage(actual, expected));
        FAIL() << c.name << ": " << cmp.message << "; wrote " << base << ".actual.png and .diff.png";
    }
}

// Lavapipe renders bit-identically run to run (docs/build.md), so the tolerances only absorb a
// handful of pixels a Mesa update might move.
INSTANTIATE_TEST_SUITE_P(Scenes, Golden,
                         ::testing::Values(GoldenCase{"fig3_two_line", "scenes/paper/fig3_two_line.json", {2, 0.0005}},
                                           GoldenCase{"fig4_independent", "scenes/paper/fig4_independent.json", {2, 0.0005}},
                                           GoldenCase{"fig7_tropisms", "scenes/paper/fig7_tropisms.json", {2, 0.0005}},
                                           GoldenCase{"render_forest", "tests/scenes/render_forest.json", {2, 0.001}},
                                           // render_forest's trees on ground edited by brush strokes (a ridge,
                                           // a hollow, a terrace, a smoothed patch): they stand on it.
                                           GoldenCase{"terrain_edited", "tests/scenes/terrain_edited.json", {2, 0.001}},
                                           // A sketched tree (scenes/scripts/sketch/fig3_1.json) before and after
                                           // its spread, and with predictions (light blue) and leaves.
                                           GoldenCase{"sketch_flat", "tests/scenes/sketch_flat.json", {2, 0.0005}},
                                           GoldenCase{"sketch_spread", "tests/scenes/sketch_spread.json", {2, 0.0005}},
                                           GoldenCase{"sketch_predicted", "tests/scenes/sketch_predicted.json", {2, 0.0005}},
                                           // Both methods: a growth volume's crown on the sketched limbs.
                                           GoldenCase{"sketch_both", "tests/scenes/sketch_both.json", {2, 0.0005}},
                                           // sketch_predicted with a drawn leaf shape (sketchLeafShape, the
                                           // lobed leaf of scenes/scripts/sketch/leaf_shape.json).
                                           GoldenCase{"sketch_leaf_shape", "tests/scenes/sketch_leaf_shape.json", {2, 0.0005}},
                                           // Ground cover: patchy grass with a path mown through it, painted
                                           // shrubs, under and between a few trees.
                                           GoldenCase{"render_understory", "tests/scenes/render_understory.json", {2, 0.001}},
                                           // Each species' look close up, and the forest in each season
                                           // (scenes/README.md, "Looks and seasons").
                                           GoldenCase{"look_broadleaf", "tests/scenes/look_broadleaf.json", {2, 0.0005}},
                                           GoldenCase{"look_birch", "tests/scenes/look_birch.json", {2, 0.0005}},
                                           GoldenCase{"look_conifer", "tests/scenes/look_conifer.json", {2, 0.0005}},
                                           GoldenCase{"look_poplar", "tests/scenes/look_poplar.json", {2, 0.0005}},
                                           GoldenCase{"season_spring", "tests/scenes/season_spring.json", {2, 0.001}},
                                           GoldenCase{"season_autumn", "tests/scenes/season_autumn.json", {2, 0.001}},
                                           GoldenCase{"season_winter", "tests/scenes/season_winter.json", {2, 0.001}},
                                           GoldenCase{"windy", "tests/scenes/render_windy.json", {2, 0.001}, 1.5},
                                           GoldenCase{"sky_morning", "tests/scenes/sky_morning.json", {2, 0.001}},
                                           GoldenCase{"sky_evening", "tests/scenes/sky_evening.json", {2, 0.001}}),
                         [](const ::testing::TestParamInfo<GoldenCase>& p) { return std::string(p.param.name); });

TEST(Render, TheSameSceneTwiceIsBitIdentical)
{
    RgbaImage a = renderScene("tests/scenes/render_forest.json");
    RgbaImage b = renderScene("tests/scenes/render_forest.json");
    ASSERT_FALSE(a.pixels.empty());
    EXPECT_TRUE(a.pixels == b.pixels);
}

TEST(Render, OneAndTwoGrowthThreadsRenderTheSameImage)
{
    RgbaImage one = renderScene("tests/scenes/render_forest.json", 1);
    RgbaImage two = renderScene("tests/scenes/render_forest.json", 2);
    ASSERT_FALSE(one.pixels.empty());
    EXPECT_TRUE(one.pixels == two.pixels);
}

TEST(Render, ShadowsDarkenTheGroundUnderTrees)
{
    RgbaImage lit = renderScene("scenes/paper/fig3_two_line.json", 0, false);
    RgbaImage shadowed = renderScene("scenes/paper/fig3_two_line.json", 0, true);
    // The ground around the trunk's foot: the bottom quarter of the image, middle third.
    auto luminance = [](const RgbaImage& img) {
        double sum = 0;
        for (int y = img.height * 3 / 4; y < img.height; ++y)
            for (int x = img.width / 3; x < img.width * 2 / 3; ++x) {
                const uint8_t* p = &img.pixels[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
                sum += p[0] + p[1] + p[2];
            }
        return sum;
    };
    EXPECT_LT(luminance(shadowed), luminance(lit) * 0.97);
}

TEST(Render, LevelsOfDetailLeaveNoHoles)
{
    // The forest with every tree at full detail, and with levels chosen by distance (reduced meshes
    // and impostors): where trees stand, the chosen levels must not let the sky show through more.
    RgbaImage full = renderScene("tests/scenes/render_forest.json", 0, true, 0);
    RgbaImage lod = renderScene("tests/scenes/render_forest.json", 0, true, -1);
    RgbaImage impostors = renderScene("tests/scenes/render_forest.json", 0, true, 2);
    auto skyPixels = [](const RgbaImage& img) {
        size_t n = 0;
        for (int y = 0; y < img.height * 2 / 3; ++y)
            for (int x = 0; x < img.width; ++x) {
                const uint8_t* p = &img.pixels[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
                n += p[2] > p[0] + 15 ? 1 : 0; // sky is blue; bark, leaves and ground are not
            }
        return double(n) / double(img.width * img.height * 2 / 3);
    };
    EXPECT_LT(skyPixels(lod), skyPixels(full) + 0.01);
    EXPECT_LT(skyPixels(impostors), skyPixels(full) + 0.02);
    EXPECT_GT(skyPixels(full), 0.2) << "the view must show sky for the test to mean anything";
}

// The Fig. 3 tree (or another scene) grown, uploaded and rendered once at 320x180: what the live tests
// start from. When the scene does not grow or has no camera, ready is false (and the test has failed):
// ASSERT on it.
struct Fig3View {
    GrownScene grown;
    std::unique_ptr<engine::Renderer> renderer;
    std::unique_ptr<engine::OffscreenTarget> target;
    engine::Camera camera;
    bool ready = false;

    explicit Fig3View(const char* scene = "scenes/paper/fig3_two_line.json")
    {
        std::vector<std::string> errors;
        GrowSceneOptions options;
        options.progress = false;
        if (!growScene(sourcePath(scene), options, grown, errors)) {
            ADD_FAILURE() << "the Fig. 3 scene does not grow: " << (errors.empty() ? "" : errors[0]);
            return;
        }
        std::optional<engine::Camera> sceneView = sceneCamera(grown, "");
        if (!sceneView) {
            ADD_FAILURE() << "the Fig. 3 scene has no camera";
            return;
        }
        camera = *sceneView;
        engine::RendererOptions rendererOptions;
        rendererOptions.framesInFlight = 1;
        renderer = std::make_unique<engine::Renderer>(gVulkan->device, rendererOptions);
        uploadScene(grown, *renderer);
        target = std::make_unique<engine::OffscreenTarget>(gVulkan->device, 320, 180);
        target->renderFrame(*renderer, camera, true);
        ready = true;
    }
};

TEST(Render, AReferencePhotoShowsBehindTheTree)
{
    Fig3View view;
    ASSERT_TRUE(view.ready);
    engine::Renderer& renderer = *view.renderer;
    engine::OffscreenTarget& target = *view.target;
    const engine::Camera& camera = view.camera;
    const std::vector<uint8_t> without = target.pixels();

    // A plain red photo on a plane behind the tree, half transparent.
    std::vector<uint8_t> red(16 * 16 * 4);
    for (size_t i = 0; i < red.size(); i += 4) {
        red[i] = 255;
        red[i + 3] = 255;
    }
    renderer.setBackdrop(red.data(), 16, 16);
    const glm::vec3 corners[4] = {{-6, 0, -3}, {6, 0, -3}, {6, 12, -3}, {-6, 12, -3}};
    renderer.placeBackdrop(corners, 0.5f);
    target.renderFrame(renderer, camera, true);
    const std::vector<uint8_t>& with = target.pixels();
    size_t redder = 0;
    for (size_t i = 0; i < with.size(); i += 4)
        redder += with[i] > without[i] + 30 ? 1 : 0;
    EXPECT_GT(redder, with.size() / 4 / 10) << "the photo covers a good part of the view";
    renderer.setBackdrop(nullptr, 0, 0);
    target.renderFrame(renderer, camera, true);
    EXPECT_EQ(target.pixels(), without) << "removing the photo restores the image";
}

TEST(Render, ARegrowingTreeKeepsItsOldMeshUntilOneSwap)
{
    // An artificially slow regrowth job: frames keep coming with the old tree, then the new mesh is
    // swapped in once, between frames.
    Fig3View view;
    ASSERT_TRUE(view.ready);
    GrownScene& grown = view.grown;
    engine::Renderer& renderer = *view.renderer;
    engine::OffscreenTarget& target = *view.target;
    const engine::Camera& camera = view.camera;
    const std::vector<uint8_t> original = target.pixels();

    LiveForest live(grown, &renderer);
    live.setJobDelayForTesting(0.4);
    std::optional<scene::Tree> tree = documentTree(live.document(), 0);
    ASSERT_TRUE(tree);
    scene::Frustum f = frustumOf(tree->volumes[0]);
    ASSERT_EQ(live.apply(reshapeVolume(0, 0, tree->volumes[0], f.wb, f.wt * 1.5, f.ct)), "");

    auto start = std::chrono::steady_clock::now();
    int framesWhileRegrowing = 0, swaps = 0;
    bool oldMeshShown = true;
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(10)) {
        double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        swaps += live.update(now, 1e9); // no shadow refresh here: the test compares the tree alone
        target.renderFrame(renderer, camera, true);
        if (swaps == 0) {
            ++framesWhileRegrowing;
            oldMeshShown = oldMeshShown && target.pixels() == original;
        } else if (live.pending() == 0) {
            break;
        }
    }
    EXPECT_GE(framesWhileRegrowing, 3) << "the frame loop must not wait for the job";
    EXPECT_TRUE(oldMeshShown) << "frames during regrowth show the old tree";
    EXPECT_EQ(swaps, 1);
    EXPECT_EQ(live.swaps(), 1u);
    EXPECT_NE(target.pixels(), original) << "after the swap the wider tree is drawn";
}

TEST(Render, PredictedBranchesGrowInOverAFractionOfASecond)
{
    // A prediction on a sketched tree in the window: animation frames with the new branches part grown
    // are swapped in a tenth of a second apart, then the tree itself; the frame loop never waits.
    Fig3View view("tests/scenes/sketch_spread.json");
    ASSERT_TRUE(view.ready);
    LiveForest live(view.grown, view.renderer.get());
    scene::SketchEdit predict;
    predict.tree = 1;
    predict.op = scene::SketchOp::Predict;
    predict.branch = 0;
    ASSERT_EQ(live.apply(predict), "");
    auto start = std::chrono::steady_clock::now();
    std::vector<float> extents; // of the predicted branches, per swap
    std::vector<double> times;
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(10)) {
        double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (live.update(now, 1e9) > 0) {
            const growth::TreeResult& r = view.grown.results[view.grown.resultOfTree[0]];
            glm::vec3 lo(INFINITY), hi(-INFINITY);
            for (size_t v = r.bark.vertices.size() - r.predictedVertices; v < r.bark.vertices.size(); ++v) {
                lo = glm::min(lo, r.bark.position(v));
                hi = glm::max(hi, r.bark.position(v));
            }
            extents.push_back(glm::length(hi - lo));
            times.push_back(now);
        }
        view.target->renderFrame(*view.renderer, view.camera, true);
        if (!extents.empty() && live.pending() == 0 && now - times.back() > 0.5)
            break;
    }
    ASSERT_GE(extents.size(), 3u) << "frames of the branches growing, then the tree";
    for (size_t k = 1; k < extents.size(); ++k)
        EXPECT_GT(extents[k], extents[k - 1]) << "frame " << k;
    EXPECT_GE(times.back() - times.front(), 0.15) << "spread over a fraction of a second";
    // The last one is the tree itself, as a build from nothing gives it.
    scene::ExpandResult e = scene::expandTree(live.document(), 1);
    growth::TreeResult fresh;
    growth::TreeBuilder().build(e.trees[0].spec, fresh);
    EXPECT_EQ(growth::hashTree(view.grown.results[view.grown.resultOfTree[0]]), growth::hashTree(fresh));
}

TEST(Render, AnUpdatedMeshDrawsLikeTheSameMeshUploadedWhole)
{
    // updateTreeMesh's arena bookkeeping (vertices, the three bark levels, leaves, and the leaf quads'
    // indices it must not overwrite): the Fig. 3 tree swapped for another draws exactly as a renderer
    // given that tree from the start.
    Fig3View swapped;
    ASSERT_TRUE(swapped.ready);
    const std::vector<uint8_t> original = swapped.target->pixels();
    growth::TreeSpec spec = swapped.grown.trees[0].spec;
    spec.seed += 1;
    growth::TreeBuilder builder;
    growth::TreeResult regrown;
    builder.build(spec, regrown);
    engine::TreeMeshDesc desc = meshDesc(regrown);
    ASSERT_TRUE(swapped.renderer->updateTreeMesh(0, desc, engine::simplifiedBark(desc)));
    EXPECT_TRUE(swapped.renderer->refreshShadowsAndImpostors());
    swapped.target->renderFrame(*swapped.renderer, swapped.camera, true);

    Fig3View whole;
    ASSERT_TRUE(whole.ready);
    ASSERT_EQ(whole.grown.resultOfTree[0], 0u);
    whole.grown.results[0] = regrown;
    uploadScene(whole.grown, *whole.renderer);
    whole.target->renderFrame(*whole.renderer, whole.camera, true);

    EXPECT_NE(swapped.target->pixels(), original) << "the other tree is drawn";
    EXPECT_EQ(swapped.target->pixels(), whole.target->pixels());
}

TEST(Render, FullArenasGrowBetweenFramesAndDrawLikeAWholeUpload)
{
    // Regrowing a tree over and over fills the arenas' headroom; they then grow (compacted, copied on
    // the GPU, the old ones freed frames later) instead of asking for a rebuild, and the result draws
    // exactly as the same mesh uploaded whole. Validation must stay quiet throughout.
    Fig3View swapped;
    ASSERT_TRUE(swapped.ready);
    growth::TreeBuilder builder;
    growth::TreeResult regrown;
    growth::TreeSpec spec = swapped.grown.trees[0].spec;
    const uint64_t seed = spec.seed;
    size_t bytes = 0;
    int updates = 0;
    for (; updates < 400 && bytes < (48u << 20); ++updates) {
        spec.seed = seed + 1 + uint64_t(updates % 2);
        builder.build(spec, regrown);
        engine::TreeMeshDesc desc = meshDesc(regrown);
        ASSERT_TRUE(swapped.renderer->updateTreeMesh(0, desc, engine::quickSimplifiedBark(desc)))
            << "update " << updates;
        bytes += desc.vertices.size_bytes();
        if (updates % 3 == 0)
            swapped.target->renderFrame(*swapped.renderer, swapped.camera, false);
    }
    ASSERT_GE(bytes, size_t(48u << 20)) << "the updates must overflow the 32 MiB of headroom";
    // The last one again with the near level a whole upload computes.
    engine::TreeMeshDesc last = meshDesc(regrown);
    ASSERT_TRUE(swapped.renderer->updateTreeMesh(0, last, engine::simplifiedBark(last)));
    EXPECT_TRUE(swapped.renderer->refreshShadowsAndImpostors());
    swapped.target->renderFrame(*swapped.renderer, swapped.camera, true);

    Fig3View whole;
    ASSERT_TRUE(whole.ready);
    whole.grown.results[0] = regrown;
    uploadScene(whole.grown, *whole.renderer);
    whole.target->renderFrame(*whole.renderer, whole.camera, true);
    EXPECT_EQ(swapped.target->pixels(), whole.target->pixels()) << updates << " updates";
}

// Runs frames until no regrowth is pending and shadows and impostors have been refreshed.
void settle(LiveForest& live, Fig3View& view)
{
    auto start = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
        double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        live.update(now, 0.0);
        view.target->renderFrame(*view.renderer, view.camera, true);
        if (live.pending() == 0 && !view.renderer->shadowsStale())
            break;
    }
    live.update(1e9, 0.0);
    view.target->renderFrame(*view.renderer, view.camera, true);
}

scene::Species widened(const scene::Scene& doc, const char* name, double k)
{
    scene::Species s = *scene::findSpecies(doc, name);
    s.volumes[0].bottomWidth = {s.volumes[0].bottomWidth.min * k, s.volumes[0].bottomWidth.max * k};
    s.volumes[0].topWidth = {s.volumes[0].topWidth.min * k, s.volumes[0].topWidth.max * k};
    return s;
}

TEST(Render, ASpeciesEditSupersededMidwayLeavesOnlyTheNewestTreesOnScreen)
{
    // A species edit regrows its trees as slow jobs; a second edit arrives while the first is half
    // done. Once regrowth settles the frame is exactly the one of the second edit alone, and every tree
    // of the species is the second edit's tree (its hash as a fresh build of the edited document gives).
    Fig3View superseded("tests/scenes/render_forest.json");
    Fig3View direct("tests/scenes/render_forest.json");
    ASSERT_TRUE(superseded.ready && direct.ready);
    LiveForest live(superseded.grown, superseded.renderer.get());
    live.setJobDelayForTesting(0.02);
    ASSERT_EQ(live.apply(scene::SetSpecies{widened(live.document(), "broadleaf", 1.5)}), "");
    int swapsBefore = 0;
    auto start = std::chrono::steady_clock::now();
    while (swapsBefore < 2 && std::chrono::steady_clock::now() - start < std::chrono::seconds(20)) {
        swapsBefore += live.update(0, 1e9);
        superseded.target->renderFrame(*superseded.renderer, superseded.camera, true);
    }
    ASSERT_GE(swapsBefore, 2) << "some trees of the first edit are on screen";
    ASSERT_GT(live.pending(), 0u) << "the first edit is still regrowing";
    ASSERT_EQ(live.apply(scene::SetSpecies{widened(direct.grown.scene, "broadleaf", 0.6)}), ""); // from the original
    live.setJobDelayForTesting(0);
    settle(live, superseded);

    LiveForest once(direct.grown, direct.renderer.get());
    ASSERT_EQ(once.apply(scene::SetSpecies{widened(once.document(), "broadleaf", 0.6)}), "");
    settle(once, direct);
    EXPECT_EQ(live.document(), once.document());
    EXPECT_EQ(superseded.target->pixels(), direct.target->pixels());

    scene::ExpandResult expanded = scene::expandScene(live.document());
    growth::TreeBuilder builder;
    growth::TreeResult fresh;
    int broadleaf = 0;
    for (const scene::ExpandedTree& t : expanded.trees) {
        std::optional<size_t> i = live.indexOf(t.id);
        ASSERT_TRUE(i);
        builder.build(t.spec, fresh);
        const growth::TreeResult& shown = superseded.grown.results[superseded.grown.resultOfTree[*i]];
        EXPECT_EQ(growth::hashTree(shown), growth::hashTree(fresh)) << "tree " << t.id;
        broadleaf += t.species == "broadleaf" ? 1 : 0;
    }
    EXPECT_GE(broadleaf, 3);
}

TEST(Render, AVariantSpeciesEditGrowsEachTemplateOnce)
{
    // Broadleaf made a two-variant species, then edited: each of its templates is grown once and every
    // tree of it draws that one result (no tree gets a mesh of its own), as a fresh build gives it.
    Fig3View view("tests/scenes/render_forest.json");
    ASSERT_TRUE(view.ready);
    LiveForest live(view.grown, view.renderer.get());
    scene::Species variants = *scene::findSpecies(live.document(), "broadleaf");
    variants.variants = 2;
    ASSERT_EQ(live.apply(scene::SetSpecies{variants}), "");
    settle(live, view);
    const size_t results = view.grown.results.size();
    std::atomic<int> grown{0};
    live.setReadyListener([&](uint32_t, LiveForest::Clock::time_point) { ++grown; });
    ASSERT_EQ(live.apply(scene::SetSpecies{widened(live.document(), "broadleaf", 1.3)}), "");
    settle(live, view);
    EXPECT_LE(grown.load(), 2) << "one tree grown per template";
    EXPECT_EQ(view.grown.results.size(), results) << "the templates were replaced in place";
    std::set<size_t> broadleafResults;
    growth::TreeBuilder builder;
    growth::TreeResult fresh;
    for (const scene::ExpandedTree& t : scene::expandScene(live.document()).trees) {
        const size_t i = *live.indexOf(t.id);
        builder.build(t.spec, fresh);
        EXPECT_EQ(growth::hashTree(view.grown.results[view.grown.resultOfTree[i]]), growth::hashTree(fresh)) << t.id;
        EXPECT_TRUE(growth::sameSpec(view.grown.trees[i].spec, t.spec)) << t.id;
        if (t.species == "broadleaf")
            broadleafResults.insert(view.grown.resultOfTree[i]);
    }
    EXPECT_LE(broadleafResults.size(), 2u);
}

TEST(Render, ALookOnlySpeciesEditRedrawsItsTreesWithoutRegrowingThem)
{
    // A species' look changes how its trees are drawn, not their shapes: no tree regrows, and once the
    // impostors are captured again the frame is the one of the edited scene uploaded whole.
    Fig3View view("tests/scenes/render_forest.json");
    Fig3View direct("tests/scenes/render_forest.json");
    ASSERT_TRUE(view.ready && direct.ready);
    LiveForest live(view.grown, view.renderer.get());
    std::atomic<int> grown{0};
    live.setReadyListener([&](uint32_t, LiveForest::Clock::time_point) { ++grown; });
    const std::vector<uint8_t> before = view.target->pixels();
    scene::Species birch = *scene::findSpecies(live.document(), "broadleaf");
    ASSERT_NE(birch.look, scene::SpeciesLook::Birch);
    birch.look = scene::SpeciesLook::Birch;
    ASSERT_EQ(live.apply(scene::SetSpecies{birch}), "");
    settle(live, view);
    EXPECT_EQ(grown.load(), 0) << "no tree regrew";
    EXPECT_NE(view.target->pixels(), before) << "the broadleaf trees are drawn as birches now";

    for (scene::Species& sp : direct.grown.scene.species)
        if (sp.name == "broadleaf")
            sp.look = scene::SpeciesLook::Birch;
    uploadScene(direct.grown, *direct.renderer);
    direct.target->renderFrame(*direct.renderer, direct.camera, true);
    EXPECT_EQ(view.target->pixels(), direct.target->pixels());

    ASSERT_EQ(live.undo(), "");
    settle(live, view);
    EXPECT_EQ(view.target->pixels(), before) << "undone: the old look again";
}

} // namespace

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    gVulkan = new VulkanEnvironment;
    ::testing::AddGlobalTestEnvironment(gVulkan);
    return RUN_ALL_TESTS();
}

namespace {

uint32_t treesDrawn(const engine::LodStats& s) { return s.instances[0] + s.instances[1] + s.instances[2]; }

} // namespace

TEST(Render, GroundCoverIsDrawnButNeverOneOfTheTrees)
{
    Fig3View view("tests/scenes/render_understory.json");
    ASSERT_TRUE(view.ready);
    const engine::LodStats with = view.renderer->lodStats();
    std::vector<uint8_t> withPixels = view.target->pixels();
    EXPECT_GT(with.groundCover, 100u);
    EXPECT_EQ(treesDrawn(with) + with.culled, view.grown.trees.size());

    // Setting the trees' instances again (the window does, for a selection) keeps the ground cover.
    std::vector<engine::TreeInstanceDesc> instances = sceneInstances(view.grown);
    instances[0].highlighted = true;
    view.renderer->setInstances(instances);
    view.target->renderFrame(*view.renderer, view.camera, true);
    EXPECT_EQ(view.renderer->lodStats().groundCover, with.groundCover);

    // Without the understory the same trees are drawn at the same levels, and no ground cover.
    view.grown.scene.understory.clear();
    uploadScene(view.grown, *view.renderer);
    view.target->renderFrame(*view.renderer, view.camera, true);
    const engine::LodStats without = view.renderer->lodStats();
    EXPECT_EQ(without.groundCover, 0u);
    for (int level = 0; level < 3; ++level)
        EXPECT_EQ(without.instances[level], with.instances[level]) << "level " << level;
    EXPECT_EQ(without.culled, with.culled);
    EXPECT_NE(view.target->pixels(), withPixels);
}

TEST(Render, GroundCoverUpdatedLiveDrawsLikeTheSameCoverUploadedWhole)
{
    Fig3View view("tests/scenes/render_understory.json");
    ASSERT_TRUE(view.ready);
    const std::vector<uint8_t> before = view.target->pixels();
    const uint32_t drawnBefore = view.renderer->lodStats().groundCover;
    // A stroke clearing grass in front of the camera; the cover placed again and handed over live, its
    // shadows refreshed as the window does once edits settle.
    scene::UnderstoryStroke clear;
    clear.layer = "grass";
    clear.stroke.remove = true;
    clear.stroke.path = {{-6, -11}, {6, -9}};
    clear.stroke.radius = 3;
    ASSERT_TRUE(scene::applyCommand(view.grown.scene, clear).ok);
    ASSERT_TRUE(updateGroundCover(makeGroundCover(view.grown), *view.renderer));
    view.renderer->refreshShadowsAndImpostors();
    view.target->renderFrame(*view.renderer, view.camera, true);
    const std::vector<uint8_t> live = view.target->pixels();
    const uint32_t drawnLive = view.renderer->lodStats().groundCover;
    EXPECT_LT(drawnLive, drawnBefore);
    EXPECT_NE(live, before);
    // The same Document uploaded whole (every mesh placed again).
    uploadScene(view.grown, *view.renderer);
    view.target->renderFrame(*view.renderer, view.camera, true);
    EXPECT_EQ(view.renderer->lodStats().groundCover, drawnLive);
    EXPECT_TRUE(view.target->pixels() == live);
    // A layer added brings new tuft shapes: refused, and nothing changes until a rebuild.
    scene::UnderstoryLayer moss;
    moss.name = "moss";
    moss.density = 2;
    ASSERT_TRUE(scene::applyCommand(view.grown.scene, scene::SetUnderstoryLayer{moss}).ok);
    EXPECT_FALSE(updateGroundCover(makeGroundCover(view.grown), *view.renderer));
    view.target->renderFrame(*view.renderer, view.camera, true);
    EXPECT_TRUE(view.target->pixels() == live);
}

TEST(Render, GroundCoverIsTheSameForOneAndTwoThreads)
{
    // Every parallel step (growth, placement, the renderer's simplification) on one thread, then two.
    auto render = [](int threads) {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, size_t(threads));
        return renderScene("tests/scenes/render_understory.json", threads);
    };
    RgbaImage one = render(1);
    RgbaImage two = render(2);
    ASSERT_FALSE(one.pixels.empty());
    EXPECT_TRUE(one.pixels == two.pixels);
}

// Looks and seasons (scenes/README.md, "Looks and seasons"): what can be checked without goldens.
namespace {

uint64_t leavesDrawn(const engine::LodStats& s) { return s.leaves[0] + s.leaves[1]; }

} // namespace

// Winter: a birch (deciduous) draws no leaf at all, a conifer keeps its needles; either way the trees
// and their bark are drawn as in summer.
TEST(Render, WinterLeavesDeciduousTreesBareAndKeepsConifersNeedles)
{
    uint32_t errorsBefore = engine::validationErrorCount();
    for (const char* scenePath : {"tests/scenes/look_birch.json", "tests/scenes/look_conifer.json"}) {
        SCOPED_TRACE(scenePath);
        Fig3View view(scenePath);
        ASSERT_TRUE(view.ready);
        view.renderer->forceLod(0); // the tree's own leaves (at 320 x 180 it would be an impostor)
        view.target->renderFrame(*view.renderer, view.camera, true);
        const engine::LodStats summer = view.renderer->lodStats();
        const std::vector<uint8_t> summerPixels = view.target->pixels();
        ASSERT_GT(leavesDrawn(summer), 0u);
        view.renderer->setSeason(3.0f);
        view.target->renderFrame(*view.renderer, view.camera, true);
        const engine::LodStats winter = view.renderer->lodStats();
        const bool conifer = std::string(scenePath).find("conifer") != std::string::npos;
        if (conifer)
            EXPECT_EQ(leavesDrawn(winter), leavesDrawn(summer));
        else
            EXPECT_EQ(leavesDrawn(winter), 0u);
        EXPECT_EQ(winter.instances[0] + winter.instances[1], summer.instances[0] + summer.instances[1]);
        EXPECT_NE(view.target->pixels(), summerPixels); // bare, or darker needles and dormant ground
        // Back to summer: the same image as before, bit for bit.
        view.renderer->setSeason(1.0f);
        view.target->renderFrame(*view.renderer, view.camera, true);
        EXPECT_TRUE(view.target->pixels() == summerPixels);
    }
    EXPECT_EQ(engine::validationErrorCount(), errorsBefore);
}

// Autumn thins a deciduous crown: fewer leaf pixels than summer and more than winter; the scene's own
// season field gives the same image as setting it on the renderer; the same frame twice is identical.
TEST(Render, AutumnThinsTheCrownAndRendersReproducibly)
{
    uint32_t errorsBefore = engine::validationErrorCount();
    Fig3View view("tests/scenes/look_broadleaf.json");
    ASSERT_TRUE(view.ready);
    auto render = [&](float season) {
        view.renderer->setSeason(season);
        view.target->renderFrame(*view.renderer, view.camera, true);
        return view.target->pixels();
    };
    // In the image's top rows (sky behind the crown; the ground, whose colour follows the season, is
    // lower) the pixels that differ from the bare tree's image are where leaves are drawn.
    const std::vector<uint8_t> bare = render(3.0f);
    auto leafPixels = [&](const std::vector<uint8_t>& image) {
        size_t n = 0;
        for (size_t i = 0; i + 3 < image.size() * 2 / 5; i += 4)
            n += image[i] != bare[i] || image[i + 1] != bare[i + 1] || image[i + 2] != bare[i + 2];
        return n;
    };
    const size_t summer = leafPixels(render(1.0f));
    const std::vector<uint8_t> autumn = render(2.3f);
    EXPECT_GT(summer, 300u);
    EXPECT_LT(leafPixels(autumn), summer * 9 / 10);
    EXPECT_GT(leafPixels(autumn), summer / 20);
    EXPECT_TRUE(render(2.3f) == autumn);
    // The document's field: the same frame as the renderer's setting.
    view.grown.scene.season = 2.3;
    uploadScene(view.grown, *view.renderer);
    view.target->renderFrame(*view.renderer, view.camera, true);
    EXPECT_TRUE(view.target->pixels() == autumn);
    EXPECT_EQ(engine::validationErrorCount(), errorsBefore);
}

// Each species' look draws its own bark and leaf: the four close-ups all differ, and a look changes no
// tree (the same meshes are drawn, only shaded differently).
TEST(Render, EverySpeciesLookDrawsItsOwnMaterials)
{
    Fig3View view("tests/scenes/look_birch.json");
    ASSERT_TRUE(view.ready);
    const std::vector<uint8_t> birch = view.target->pixels();
    // The same grown tree drawn with the broadleaf look: same geometry, other bark and leaf.
    view.grown.scene.species[0].look = scene::SpeciesLook::Broadleaf;
    uploadScene(view.grown, *view.renderer);
    view.target->renderFrame(*view.renderer, view.camera, true);
    EXPECT_NE(view.target->pixels(), birch);
    view.grown.scene.species[0].look = scene::SpeciesLook::Birch;
    uploadScene(view.grown, *view.renderer);
    view.target->renderFrame(*view.renderer, view.camera, true);
    EXPECT_TRUE(view.target->pixels() == birch);
}
