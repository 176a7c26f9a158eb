// sylva fit: silhouettes of known stacked-frustum trees (with a bare trunk), given with an alpha
// channel and on a plain sky-over-grass background, give back the volume count, widths and heights
// within 15%; bad input is refused with exit code 2.
#include "cli/commands.h"
#include "fit/silhouette.h"
#include "fit/volume_fit.h"

#include "growth/scene/scene_load.h"

#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

struct TrueVolume {
    double bottom, top; // heights of the bottom and top centres, metres
    double wb, wt;      // diameters, metres
};

struct TrueTree {
    std::vector<TrueVolume> volumes; // stacked, bottom to top, volumes[0].bottom == 0
    double crownStart;               // fraction of volume 0 below which only the trunk shows
    double trunk = 0.35;             // trunk diameter, metres
    double height() const { return volumes.back().top; }
};

constexpr int kWidth = 480, kHeight = 640;
constexpr double kPixelsPerMetre = 55;
constexpr int kBaseRow = 600; // the trunk base's lower pixel edge
constexpr int kHorizonRow = 560;

// The tree's half width at height y (metres), 0 outside it.
double halfWidth(const TrueTree& t, double y)
{
    if (y < 0 || y > t.height())
        return 0;
    double half = 0.5 * t.trunk;
    const TrueVolume& v0 = t.volumes[0];
    if (y < t.crownStart * (v0.top - v0.bottom))
        return half;
    for (const TrueVolume& v : t.volumes)
        if (y >= v.bottom && y <= v.top) {
            const double s = (y - v.bottom) / (v.top - v.bottom);
            half = std::max(half, 0.5 * (v.wb + (v.wt - v.wb) * s));
            break;
        }
    return half;
}

// Renders the side view: RGBA on a transparent background (alpha) or RGB on sky over grass.
std::vector<uint8_t> renderTree(const TrueTree& t, bool alpha)
{
    const int channels = alpha ? 4 : 3;
    std::vector<uint8_t> px(size_t(kWidth) * kHeight * size_t(channels));
    const double cx = 0.5 * kWidth;
    for (int r = 0; r < kHeight; ++r) {
        const double y = (kBaseRow - r - 0.5) / kPixelsPerMetre;
        const double half = halfWidth(t, y) * kPixelsPerMetre;
        const bool trunk = half <= 0.5 * t.trunk * kPixelsPerMetre + 1e-9;
        for (int c = 0; c < kWidth; ++c) {
            uint8_t* p = &px[(size_t(r) * kWidth + size_t(c)) * size_t(channels)];
            const bool inside = half > 0 && std::abs(c + 0.5 - cx) <= half;
            const uint8_t sky[3] = {150, 190, 235}, grass[3] = {110, 170, 80};
            const uint8_t bark[3] = {90, 60, 40}, crown[3] = {40, 90, 30};
            const uint8_t* colour = inside ? (trunk ? bark : crown) : (r < kHorizonRow ? sky : grass);
            for (int k = 0; k < 3; ++k)
                p[k] = colour[k];
            if (alpha)
                p[3] = inside ? 255 : 0;
        }
    }
    return px;
}

class FitTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = std::filesystem::temp_directory_path() /
               ("sylva-fit-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    std::string writePng(const std::string& name, const TrueTree& t, bool alpha)
    {
        const std::string path = (dir_ / name).string();
        const int channels = alpha ? 4 : 3;
        const std::vector<uint8_t> px = renderTree(t, alpha);
        EXPECT_NE(stbi_write_png(path.c_str(), kWidth, kHeight, channels, px.data(), kWidth * channels), 0);
        return path;
    }

    int fit(std::vector<std::string> args)
    {
        args.insert(args.begin(), "fit");
        std::vector<char*> argv;
        for (std::string& a : args)
            argv.push_back(a.data());
        return sylva::runFit(int(argv.size()), argv.data());
    }

    // Fits the tree's picture through `sylva fit -o` and checks the saved scene against the truth.
    void expectRecovered(const TrueTree& t, bool alpha)
    {
        const std::string png = writePng(alpha ? "tree.png" : "tree_rgb.png", t, alpha);
        const std::string out = (dir_ / "fit.json").string();
        ASSERT_EQ(fit({png, "-o", out, "--height", std::to_string(t.height())}), 0);
        scene::LoadResult loaded = scene::loadScene(out);
        ASSERT_TRUE(loaded.scene) << scene::formatError(loaded.errors[0]);
        ASSERT_EQ(loaded.scene->trees.size(), 1u);
        ASSERT_FALSE(loaded.scene->cameras.empty());
        const std::vector<scene::Volume>& got = loaded.scene->trees[0].volumes;
        ASSERT_EQ(got.size(), t.volumes.size()) << (alpha ? "alpha" : "background");
        double worstWidth = 0, worstHeight = 0;
        for (size_t k = 0; k < got.size(); ++k) {
            SCOPED_TRACE("volume " + std::to_string(k) + (alpha ? " (alpha)" : " (background)"));
            ASSERT_TRUE(std::holds_alternative<scene::Frustum>(got[k].shape));
            const scene::Frustum& f = std::get<scene::Frustum>(got[k].shape);
            const TrueVolume& v = t.volumes[k];
            EXPECT_EQ(got[k].parent, int(k) - 1);
            EXPECT_EQ(got[k].kind, scene::VolumeKind::Stacked);
            EXPECT_NEAR(f.wb, v.wb, 0.15 * v.wb);
            EXPECT_NEAR(f.wt, v.wt, 0.15 * v.wt);
            EXPECT_NEAR(f.ct[1] - f.cb[1], v.top - v.bottom, 0.15 * (v.top - v.bottom));
            EXPECT_NEAR(f.ct[1], v.top, 0.15 * v.top);
            EXPECT_NEAR(f.ct[0], 0.0, 0.1);
            worstWidth = std::max({worstWidth, std::abs(f.wb - v.wb) / v.wb, std::abs(f.wt - v.wt) / v.wt});
            worstHeight = std::max(worstHeight, std::abs(f.ct[1] - f.cb[1] - (v.top - v.bottom)) / (v.top - v.bottom));
        }
        std::printf("fit: %zu volume(s) from %s: worst width error %.2f%%, worst height error %.2f%%\n", got.size(),
                    alpha ? "alpha" : "sky/grass", 100 * worstWidth, 100 * worstHeight);
        EXPECT_NEAR(got[0].params.crownStart, t.crownStart, 0.15 * t.crownStart);
    }

    std::filesystem::path dir_;
};

const TrueTree kOne = {.volumes = {{0, 8, 5, 2}}, .crownStart = 0.3};
const TrueTree kTwo = {.volumes = {{0, 5, 6, 5}, {5, 10, 4.5, 1}}, .crownStart = 0.25};
const TrueTree kThree = {.volumes = {{0, 4, 5, 6}, {4, 7, 5, 3.5}, {7, 10, 3, 0.6}}, .crownStart = 0.3};

TEST_F(FitTest, OneVolumeFromAlpha) { expectRecovered(kOne, true); }
TEST_F(FitTest, OneVolumeOnSkyAndGrass) { expectRecovered(kOne, false); }
TEST_F(FitTest, TwoStackedVolumesFromAlpha) { expectRecovered(kTwo, true); }
TEST_F(FitTest, TwoStackedVolumesOnSkyAndGrass) { expectRecovered(kTwo, false); }
TEST_F(FitTest, ThreeStackedVolumesFromAlpha) { expectRecovered(kThree, true); }
TEST_F(FitTest, ThreeStackedVolumesOnSkyAndGrass) { expectRecovered(kThree, false); }

TEST_F(FitTest, TheMaskComesFromAlphaOrTheBackground)
{
    for (bool alpha : {true, false}) {
        sylva::ImageLoadResult img = sylva::loadImage(writePng("m.png", kTwo, alpha));
        ASSERT_TRUE(img.image) << img.error;
        const sylva::Mask mask = sylva::silhouetteMask(*img.image);
        EXPECT_EQ(mask.source, alpha ? sylva::MaskSource::Alpha : sylva::MaskSource::Background);
        // The closing may round the silhouette's corners but not grow or shrink it much.
        size_t truth = 0;
        const std::vector<uint8_t> px = renderTree(kTwo, true);
        for (size_t i = 0; i < size_t(kWidth) * kHeight; ++i)
            truth += px[4 * i + 3] == 255;
        EXPECT_NEAR(double(mask.area()), double(truth), 0.02 * double(truth));
    }
}

TEST_F(FitTest, GivenCountIsHonoured)
{
    sylva::ImageLoadResult img = sylva::loadImage(writePng("c.png", kThree, false));
    ASSERT_TRUE(img.image);
    const sylva::Mask mask = sylva::silhouetteMask(*img.image);
    for (int n : {1, 2, 3, 4}) {
        sylva::FitResult r = sylva::fitVolumes(mask, {.volumes = n, .heightMetres = 10});
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_EQ(int(r.volumes.size()), n);
        EXPECT_NEAR(r.volumes.back().ct[1], 10.0, 1e-9);
        // More volumes never fit worse.
        EXPECT_LE(r.errorByCount.back(), r.errorByCount.front() + 1e-12);
    }
}

TEST_F(FitTest, TheSameImageGivesTheSameScene)
{
    const std::string png = writePng("d.png", kTwo, false);
    ASSERT_EQ(fit({png, "-o", (dir_ / "a.json").string()}), 0);
    ASSERT_EQ(fit({png, "-o", (dir_ / "b.json").string()}), 0);
    std::ifstream a(dir_ / "a.json"), b(dir_ / "b.json");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
}

TEST_F(FitTest, BadInputExitsWithTwo)
{
    const std::string png = writePng("ok.png", kOne, true);
    EXPECT_EQ(fit({}), 2);
    EXPECT_EQ(fit({(dir_ / "missing.png").string()}), 2);
    EXPECT_EQ(fit({dir_.string()}), 2);
    {
        std::ofstream text(dir_ / "not_an_image.png");
        text << "this is not a PNG";
    }
    EXPECT_EQ(fit({(dir_ / "not_an_image.png").string()}), 2);
    for (const char* h : {"0", "-3", "abc", "1e9", "nan", "201"})
        EXPECT_EQ(fit({png, "--height", h}), 2) << h;
    for (const char* n : {"0", "-1", "9", "two"})
        EXPECT_EQ(fit({png, "--volumes", n}), 2) << n;
    EXPECT_EQ(fit({png, "--bogus"}), 2);
    EXPECT_EQ(fit({png, png}), 2);

    // No tree: a plain picture of sky over grass, and a fully transparent one.
    const TrueTree none = {.volumes = {{0, 0.001, 0, 0}}, .crownStart = 0, .trunk = 0};
    EXPECT_EQ(fit({writePng("empty_rgb.png", none, false)}), 2);
    EXPECT_EQ(fit({writePng("empty_alpha.png", none, true)}), 2);
    EXPECT_FALSE(std::filesystem::exists(dir_ / "never.json"));
    EXPECT_EQ(fit({writePng("empty2.png", none, false), "-o", (dir_ / "never.json").string()}), 2);
    EXPECT_FALSE(std::filesystem::exists(dir_ / "never.json"));
    EXPECT_EQ(fit({png, "--height", "7.5", "--volumes", "2", "-o", (dir_ / "fine.json").string()}), 0);
}

} // namespace
