// Cameras looking straight down and straight up (engine/look_at.h): before, their view matrix was NaN
// and `sylva render` drew an empty sky and exited 0. Rendered on lavapipe under the validation layer
// from the named cameras of tests/scenes/vertical_cameras.json, each must show the scene, and look
// like the same camera tipped half a degree off the vertical (which never had the problem).
#include "image_compare.h"
#include "vulkan_environment.h"
#include "grown/render_scene.h"

#include "engine/headless.h"
#include "engine/renderer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

using namespace sylva;
using sylva::testing::RgbaImage;
using sylva::testing::gVulkan;

namespace {

constexpr uint32_t kWidth = 320, kHeight = 240;
const char* const kScene = "tests/scenes/vertical_cameras.json";

class VerticalCamera : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        std::vector<std::string> errors;
        GrowSceneOptions options;
        options.progress = false;
        grown_ = new GrownScene;
        ASSERT_TRUE(growScene(std::string(SYLVA_SOURCE_DIR) + "/" + kScene, options, *grown_, errors))
            << (errors.empty() ? "" : errors[0]);
    }
    static void TearDownTestSuite()
    {
        delete grown_;
        grown_ = nullptr;
    }

    // The scene from its camera `name`; written to the output folder for a look when a check fails.
    RgbaImage render(const std::string& name)
    {
        std::optional<engine::Camera> camera = sceneCamera(*grown_, name);
        EXPECT_TRUE(camera) << "no camera " << name;
        if (!camera)
            return {};
        const uint32_t errorsBefore = engine::validationErrorCount();
        engine::RendererOptions rendererOptions;
        rendererOptions.framesInFlight = 1;
        RgbaImage image;
        {
            engine::Renderer renderer(gVulkan->device, rendererOptions);
            uploadScene(*grown_, renderer);
            renderer.setLighting(sceneLighting(*grown_));
            engine::OffscreenTarget target(gVulkan->device, kWidth, kHeight);
            target.renderFrame(renderer, *camera, true);
            image = {int(kWidth), int(kHeight), target.pixels()};
        }
        EXPECT_EQ(engine::validationErrorCount(), errorsBefore) << "validation errors rendering camera " << name;
        std::filesystem::create_directories(SYLVA_RENDER_OUT);
        sylva::testing::writePng(std::string(SYLVA_RENDER_OUT) + "/vertical_" + name + ".png", image);
        return image;
    }

    static GrownScene* grown_;
};

GrownScene* VerticalCamera::grown_ = nullptr;

// The share of pixels that are sky: blue well above red (bark, leaves and ground are not).
double skyShare(const RgbaImage& img)
{
    size_t n = 0;
    for (size_t i = 0; i + 3 < img.pixels.size(); i += 4)
        n += img.pixels[i + 2] > img.pixels[i] + 15 ? 1 : 0;
    return img.pixels.empty() ? 1.0 : double(n) / double(img.pixels.size() / 4);
}

// A vertical camera's picture against the same camera tipped half a degree (which never had the
// problem): it shows no more sky than `maxSky` and looks like the tipped one (half a degree moves the
// picture by a few pixels, so most pixels stay within a small difference).
void expectLikeTipped(const RgbaImage& vertical, const RgbaImage& tipped, double maxSky)
{
    ASSERT_FALSE(vertical.pixels.empty());
    EXPECT_LT(skyShare(tipped), maxSky) << "the tipped camera must see the scene for the test to mean anything";
    EXPECT_LT(skyShare(vertical), maxSky);
    sylva::testing::Comparison cmp = sylva::testing::compareImages(vertical, tipped, {48, 0.15});
    EXPECT_TRUE(cmp.match) << cmp.message;
}

TEST_F(VerticalCamera, StraightDownShowsTheGroundAndTheTree)
{
    // 30 m up with a 50 degree view: nothing but the 60 m ground and the crown in the picture.
    expectLikeTipped(render("down"), render("down_tipped"), 0.02);
}

TEST_F(VerticalCamera, StraightUpShowsTheCrownAgainstTheSky)
{
    // Beside the trunk under the crown: limbs and leaves cover a sixth of the picture (the empty sky
    // drawn before covered all of it).
    expectLikeTipped(render("up"), render("up_tipped"), 0.95);
}

} // namespace
