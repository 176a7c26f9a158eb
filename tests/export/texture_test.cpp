// The procedural leaf and bark textures and their PNG encoding.
#include "engine/textures/texture_gen.h"

#include <stb_image.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

namespace {

uint8_t alphaAt(const engine::Image& image, int col, int row)
{
    return image.rgba[(size_t(row) * size_t(image.width) + size_t(col)) * 4 + 3];
}

int channelAt(const engine::Image& image, int col, int row, int channel)
{
    return image.rgba[(size_t(row) * size_t(image.width) + size_t(col)) * 4 + size_t(channel)];
}

double luminance(const engine::Image& image, int col, int row)
{
    return (channelAt(image, col, row, 0) + channelAt(image, col, row, 1) + channelAt(image, col, row, 2)) / 3.0;
}

TEST(LeafTexture, SizeAndDeterminism)
{
    engine::Image a = engine::makeLeafTexture(128), b = engine::makeLeafTexture(128);
    EXPECT_EQ(a.width, 128);
    EXPECT_EQ(a.height, 128);
    EXPECT_EQ(a.rgba.size(), 128u * 128u * 4u);
    EXPECT_EQ(a.rgba, b.rgba);
}

TEST(LeafTexture, BladeIsCutOutWithTheStalkAtTheBottomCentre)
{
    const int n = 256;
    engine::Image leaf = engine::makeLeafTexture(n);
    // Corners and the sides next to the stalk are transparent.
    EXPECT_EQ(alphaAt(leaf, 0, 0), 0);
    EXPECT_EQ(alphaAt(leaf, n - 1, 0), 0);
    EXPECT_EQ(alphaAt(leaf, 0, n - 1), 0);
    EXPECT_EQ(alphaAt(leaf, n - 1, n - 1), 0);
    EXPECT_EQ(alphaAt(leaf, n / 4, n - 2), 0);
    // The stalk enters at the bottom centre; the blade fills the middle; the tip is near the top.
    EXPECT_EQ(alphaAt(leaf, n / 2, n - 1), 255);
    EXPECT_EQ(alphaAt(leaf, n / 2 - 1, n - 1), 255);
    EXPECT_EQ(alphaAt(leaf, n / 2, n / 2), 255);
    EXPECT_EQ(alphaAt(leaf, n / 2 - n / 4, n / 2), 255);
    EXPECT_EQ(alphaAt(leaf, n / 2, n / 16), 255);
    EXPECT_EQ(alphaAt(leaf, n / 2, 0), 0);
    // Only 0 and 255 except a thin edge, and the blade is symmetric about the centre line.
    size_t partial = 0, opaque = 0, asymmetric = 0;
    for (int row = 0; row < n; ++row)
        for (int col = 0; col < n; ++col) {
            uint8_t a = alphaAt(leaf, col, row);
            partial += a != 0 && a != 255;
            opaque += a == 255;
            asymmetric += std::abs(int(a) - int(alphaAt(leaf, n - 1 - col, row))) > 1;
        }
    EXPECT_LT(partial, size_t(n) * 8);
    EXPECT_GT(opaque, size_t(n) * n / 4);
    EXPECT_LT(opaque, size_t(n) * n * 3 / 4);
    EXPECT_EQ(asymmetric, 0u);
}

TEST(LeafTexture, ADrawnBladeGivesItsProfile)
{
    // A triangle: widest (0.3 of the card) at the middle station, 0 at the base and tip.
    const int n = 256;
    std::vector<float> blade(engine::kLeafBladeStations);
    for (size_t i = 0; i < blade.size(); ++i) {
        float s = (float(i) + 0.5f) / float(blade.size());
        blade[i] = 0.3f * (1.0f - std::abs(2.0f * s - 1.0f));
    }
    engine::Image leaf = engine::makeLeafTexture(n, blade);
    EXPECT_NE(leaf.rgba, engine::makeLeafTexture(n).rgba);
    // Row of the blade's middle: s = 0.5 at card height 0.12 + 0.85 / 2.
    const int middle = int((1.0f - (0.12f + 0.425f)) * float(n));
    auto halfWidth = [&](int row) {
        int opaque = 0;
        for (int col = 0; col < n; ++col)
            opaque += alphaAt(leaf, col, row) >= 128;
        return 0.5 * opaque / n;
    };
    // (linear between stations: the peak at s = 0.5 falls between the two stations nearest it, 0.28125)
    EXPECT_NEAR(halfWidth(middle), 0.28125, 0.01);
    // A quarter of the way up the blade the triangle is half as wide.
    const int quarter = int((1.0f - (0.12f + 0.85f * 0.25f)) * float(n));
    EXPECT_NEAR(halfWidth(quarter), 0.15, 0.01);
    // The stalk below the blade is unchanged; a profile of the wrong size is ignored.
    EXPECT_EQ(alphaAt(leaf, n / 2, n - 1), 255);
    EXPECT_EQ(engine::makeLeafTexture(64, std::vector<float>(3, 0.2f)).rgba, engine::makeLeafTexture(64).rgba);
}

TEST(LeafTexture, PaleNeutralGreenWithLighterVeins)
{
    const int n = 256;
    engine::Image leaf = engine::makeLeafTexture(n);
    double r = 0, g = 0, b = 0;
    size_t count = 0;
    for (int row = 0; row < n; ++row)
        for (int col = 0; col < n; ++col)
            if (alphaAt(leaf, col, row) == 255) {
                r += channelAt(leaf, col, row, 0);
                g += channelAt(leaf, col, row, 1);
                b += channelAt(leaf, col, row, 2);
                count++;
            }
    r /= double(count);
    g /= double(count);
    b /= double(count);
    EXPECT_GT(g, r);
    EXPECT_GT(g, b);
    EXPECT_GT(g, 170.0) << "light enough to be tinted";
    EXPECT_GT(b, 120.0) << "not saturated";
    // The midrib (centre column) is lighter than the blade beside it.
    double midrib = 0, beside = 0;
    for (int row = n / 4; row < 3 * n / 4; ++row) {
        midrib += luminance(leaf, n / 2, row);
        beside += luminance(leaf, n / 2 + n / 12, row);
    }
    EXPECT_GT(midrib, beside);
}

TEST(BarkTexture, OpaqueTileableAndFurrowedAlongV)
{
    const int n = 256;
    engine::Image bark = engine::makeBarkTexture(n);
    EXPECT_EQ(bark.rgba, engine::makeBarkTexture(n).rgba);
    for (int row = 0; row < n; ++row)
        for (int col = 0; col < n; ++col)
            ASSERT_EQ(alphaAt(bark, col, row), 255);
    // Across the wrap the step is like any neighbouring step inside.
    double wrapU = 0, insideU = 0, wrapV = 0, insideV = 0;
    for (int i = 0; i < n; ++i) {
        wrapU += std::abs(luminance(bark, n - 1, i) - luminance(bark, 0, i));
        insideU += std::abs(luminance(bark, n / 2, i) - luminance(bark, n / 2 + 1, i));
        wrapV += std::abs(luminance(bark, i, n - 1) - luminance(bark, i, 0));
        insideV += std::abs(luminance(bark, i, n / 2) - luminance(bark, i, n / 2 + 1));
    }
    EXPECT_LT(wrapU, 2.0 * insideU + 2.0 * n);
    EXPECT_LT(wrapV, 2.0 * insideV + 2.0 * n);
    // Vertical furrows: brightness changes more going around (u) than going along (v).
    double alongU = 0, alongV = 0;
    for (int row = 0; row < n; ++row)
        for (int col = 0; col + 1 < n; ++col)
            alongU += std::abs(luminance(bark, col + 1, row) - luminance(bark, col, row));
    for (int col = 0; col < n; ++col)
        for (int row = 0; row + 1 < n; ++row)
            alongV += std::abs(luminance(bark, col, row + 1) - luminance(bark, col, row));
    EXPECT_GT(alongU, 1.5 * alongV);
    // Greyish brown: red >= green >= blue, and not saturated.
    double r = 0, b = 0;
    for (int i = 0; i < n * n; ++i) {
        r += bark.rgba[size_t(i) * 4];
        b += bark.rgba[size_t(i) * 4 + 2];
    }
    EXPECT_GT(r, b);
    EXPECT_LT(r, 1.3 * b);
}

TEST(EncodePng, RoundTripsThroughStbImage)
{
    for (const engine::Image& image : {engine::makeLeafTexture(64), engine::makeBarkTexture(32)}) {
        std::vector<uint8_t> png = engine::encodePng(image);
        ASSERT_GT(png.size(), 8u);
        EXPECT_EQ(png[1], 'P');
        EXPECT_EQ(png[2], 'N');
        EXPECT_EQ(png[3], 'G');
        int w = 0, h = 0, channels = 0;
        unsigned char* pixels = stbi_load_from_memory(png.data(), int(png.size()), &w, &h, &channels, 4);
        ASSERT_NE(pixels, nullptr);
        EXPECT_EQ(w, image.width);
        EXPECT_EQ(h, image.height);
        EXPECT_EQ(std::vector<uint8_t>(pixels, pixels + size_t(w) * size_t(h) * 4), image.rgba);
        stbi_image_free(pixels);
    }
}

TEST(EncodePng, AMalformedImageGivesNoBytes)
{
    EXPECT_TRUE(engine::encodePng({}).empty());
    EXPECT_TRUE(engine::encodePng({4, 4, std::vector<uint8_t>(10)}).empty());
    EXPECT_TRUE(engine::encodePng({-1, 4, {}}).empty());
}

} // namespace
