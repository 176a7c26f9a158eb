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

constexpr engine::TreeLook kBarkLooks[] = {engine::TreeLook::Broadleaf, engine::TreeLook::Birch,
                                           engine::TreeLook::Conifer, engine::TreeLook::Poplar};

double meanLuminance(const engine::Image& image)
{
    double sum = 0;
    for (int row = 0; row < image.height; ++row)
        for (int col = 0; col < image.width; ++col)
            sum += luminance(image, col, row);
    return sum / double(image.width * image.height);
}

// Per look: deterministic, opaque, tileable (the step across each wrap like a step inside), and its
// height and normal map tileable too.
TEST(BarkTexture, EveryLookIsDeterministicOpaqueAndTileable)
{
    const int n = 128;
    for (engine::TreeLook look : kBarkLooks) {
        SCOPED_TRACE(engine::lookTraits(look).name);
        engine::Image bark = engine::makeBarkTexture(n, look);
        EXPECT_EQ(bark.rgba, engine::makeBarkTexture(n, look).rgba);
        EXPECT_EQ(engine::makeBarkHeight(n, look), engine::makeBarkHeight(n, look));
        EXPECT_EQ(engine::makeBarkNormalMap(n, look).rgba, engine::makeBarkNormalMap(n, look).rgba);
        double wrapU = 0, insideU = 0, wrapV = 0, insideV = 0;
        for (int i = 0; i < n; ++i) {
            ASSERT_EQ(alphaAt(bark, i, i), 255);
            wrapU += std::abs(luminance(bark, n - 1, i) - luminance(bark, 0, i));
            insideU += std::abs(luminance(bark, n / 2, i) - luminance(bark, n / 2 + 1, i));
            wrapV += std::abs(luminance(bark, i, n - 1) - luminance(bark, i, 0));
            insideV += std::abs(luminance(bark, i, n / 2) - luminance(bark, i, n / 2 + 1));
        }
        EXPECT_LT(wrapU, 2.0 * insideU + 2.0 * n);
        EXPECT_LT(wrapV, 2.0 * insideV + 2.0 * n);
        std::vector<float> h = engine::makeBarkHeight(n, look);
        double wrapH = 0, insideH = 0;
        for (int i = 0; i < n; ++i) {
            wrapH += std::abs(h[size_t(i) * n + size_t(n - 1)] - h[size_t(i) * n]);
            insideH += std::abs(h[size_t(i) * n + size_t(n / 2)] - h[size_t(i) * n + size_t(n / 2 + 1)]);
            for (int j = 0; j < n; ++j)
                ASSERT_TRUE(h[size_t(i) * n + size_t(j)] >= 0.0f && h[size_t(i) * n + size_t(j)] <= 1.0f);
        }
        EXPECT_LT(wrapH, 2.0 * insideH + 0.02 * n);
    }
}

// Normal maps decode to unit vectors facing out of the surface (z > 0), with relief (not all flat).
TEST(BarkTexture, NormalMapsAreUnitLengthAndShowTheRelief)
{
    const int n = 64;
    for (engine::TreeLook look : kBarkLooks) {
        SCOPED_TRACE(engine::lookTraits(look).name);
        engine::Image normals = engine::makeBarkNormalMap(n, look);
        size_t tilted = 0;
        for (int row = 0; row < n; ++row)
            for (int col = 0; col < n; ++col) {
                double v[3];
                for (int c = 0; c < 3; ++c)
                    v[c] = channelAt(normals, col, row, c) / 255.0 * 2.0 - 1.0;
                const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
                ASSERT_NEAR(length, 1.0, 0.015) << "at " << col << ", " << row;
                ASSERT_GT(v[2], 0.0);
                tilted += v[2] < 0.995;
                ASSERT_EQ(alphaAt(normals, col, row), 255);
            }
        EXPECT_GT(tilted, size_t(n * n / 50));
    }
}

// The looks differ as the species do: birch chalk white, the conifer's red-brown darker and redder
// than broadleaf's grey, poplar pale.
TEST(BarkTexture, LooksDifferAsTheirSpecies)
{
    const int n = 128;
    engine::Image broadleaf = engine::makeBarkTexture(n, engine::TreeLook::Broadleaf);
    engine::Image birch = engine::makeBarkTexture(n, engine::TreeLook::Birch);
    engine::Image conifer = engine::makeBarkTexture(n, engine::TreeLook::Conifer);
    engine::Image poplar = engine::makeBarkTexture(n, engine::TreeLook::Poplar);
    EXPECT_EQ(engine::makeBarkTexture(n).rgba, broadleaf.rgba); // the default look
    EXPECT_GT(meanLuminance(birch), 180.0);
    EXPECT_GT(meanLuminance(birch), meanLuminance(broadleaf));
    EXPECT_GT(meanLuminance(poplar), meanLuminance(broadleaf));
    auto redOverBlue = [&](const engine::Image& image) {
        double r = 0, b = 0;
        for (size_t i = 0; i < size_t(n) * n; ++i) {
            r += image.rgba[i * 4];
            b += image.rgba[i * 4 + 2];
        }
        return r / b;
    };
    EXPECT_GT(redOverBlue(conifer), 1.4);
    EXPECT_LT(redOverBlue(broadleaf), 1.15);
    // Birch's marks: a share of its texels are near-black.
    size_t dark = 0;
    for (int row = 0; row < n; ++row)
        for (int col = 0; col < n; ++col)
            dark += luminance(birch, col, row) < 60;
    EXPECT_GT(dark, size_t(n * n / 50));
    EXPECT_LT(dark, size_t(n * n / 3));
}

// Every look's leaf is a distinct outline; the conifer's spray leaves gaps between its needles.
TEST(LeafTexture, EachLookHasItsOwnOutline)
{
    const int n = 128;
    std::vector<std::vector<uint8_t>> alphas;
    for (engine::TreeLook look : kBarkLooks) {
        engine::Image leaf = engine::makeLeafTexture(n, {}, look);
        std::vector<uint8_t> alpha;
        for (size_t i = 0; i < size_t(n) * n; ++i)
            alpha.push_back(leaf.rgba[i * 4 + 3]);
        for (const std::vector<uint8_t>& other : alphas)
            EXPECT_NE(alpha, other) << engine::lookTraits(look).name;
        alphas.push_back(alpha);
    }
    // Across the spray's middle row the cover switches on and off many times (needles, gaps).
    engine::Image spray = engine::makeLeafTexture(n, {}, engine::TreeLook::Conifer);
    int switches = 0;
    for (int row = n / 3; row < 2 * n / 3; ++row)
        for (int col = n / 2 + 3; col + 1 < n; ++col)
            switches += (alphaAt(spray, col, row) > 127) != (alphaAt(spray, col + 1, row) > 127);
    EXPECT_GT(switches, n / 4);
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
