// The crown-fill measurement on synthetic geometry whose coverage is known: the rasterizer's pixel
// counts, then fill, slices and spill of hand-made silhouettes against hand-made volumes.
#include "growth/coverage_raster.h"
#include "growth/crown_fill.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace growth;

namespace {

TEST(CoverageRaster, CountsPixelCentresInsideATriangle)
{
    // Centres (i + 0.5, j + 0.5) * 0.1 with x + y <= 2.05: i + j <= 19, so 20 * 21 / 2 pixels.
    CoverageRaster r({0, 0}, {3, 3}, 0.1f);
    r.fillTriangle({0, 0}, {2.05f, 0}, {0, 2.05f});
    EXPECT_EQ(r.coveredCount(), 210u);
    CoverageRaster reversed({0, 0}, {3, 3}, 0.1f);
    reversed.fillTriangle({0, 0}, {0, 2.05f}, {2.05f, 0});
    EXPECT_EQ(reversed.coveredCount(), 210u) << "either winding";
}

TEST(CoverageRaster, ASquareOfTwoTrianglesCoversItsAreaOnce)
{
    CoverageRaster r({-1, -1}, {2, 2}, 0.1f);
    r.fillTriangle({0.02f, 0.02f}, {1.02f, 0.02f}, {1.02f, 1.02f});
    r.fillTriangle({0.02f, 0.02f}, {1.02f, 1.02f}, {0.02f, 1.02f});
    EXPECT_EQ(r.coveredCount(), 100u);
    EXPECT_EQ(r.width(), 30);
    EXPECT_EQ(r.height(), 30);
}

TEST(CoverageRaster, DegenerateAndOutsideTrianglesCoverNothing)
{
    CoverageRaster r({0, 0}, {1, 1}, 0.1f);
    r.fillTriangle({0, 0}, {1, 1}, {0.5f, 0.5f});
    r.fillTriangle({5, 5}, {6, 5}, {5, 6});
    EXPECT_EQ(r.coveredCount(), 0u);
}

// A closed vertical cylinder of radius r from y0 to y1 as bark triangles.
struct Mesh {
    std::vector<glm::vec3> vertices;
    std::vector<uint32_t> indices;
};

Mesh cylinder(float radius, float y0, float y1, glm::vec3 offset = {0, 0, 0})
{
    Mesh m;
    const int sides = 96;
    for (int i = 0; i <= sides; ++i) {
        float a = 6.2831853f * float(i) / float(sides);
        glm::vec3 d(std::cos(a) * radius, 0, std::sin(a) * radius);
        m.vertices.push_back(offset + d + glm::vec3(0, y0, 0));
        m.vertices.push_back(offset + d + glm::vec3(0, y1, 0));
    }
    for (uint32_t i = 0; i < uint32_t(sides); ++i) {
        uint32_t a = 2 * i, b = a + 1, c = a + 2, d = a + 3;
        m.indices.insert(m.indices.end(), {a, c, d, a, d, b});
    }
    return m;
}

Volume upright(float height, float width, float crownStart)
{
    Volume v = makeVolume({0, 0, 0}, {0, height, 0}, width, width);
    v.params.crownStart = crownStart;
    return v;
}

CrownFill measure(const Mesh& m, const std::vector<Volume>& volumes, std::vector<Leaf> leaves = {}, float pixel = 0.1f)
{
    FillGeometry g{m.vertices, m.indices, std::move(leaves), {}, volumes};
    FillOptions o;
    o.pixel = pixel;
    return measureCrownFill(g, o);
}

TEST(CrownFill, ASilhouetteThatCoversTheVolumeFillsItWithoutSpill)
{
    // A cylinder 2 m wide, 4 m tall, covered by a slightly larger one: every view sees a 2 x 4 m
    // rectangle fully covered; the spill is the 5 cm rim on both sides, 0.1 / 2.1 of the silhouette
    // (on 1 cm pixels, so the rim is five pixels wide).
    std::vector<Volume> volumes = {upright(4, 2, 0)};
    CrownFill f = measure(cylinder(1.05f, 0, 4), volumes, {}, 0.01f);
    ASSERT_EQ(f.views.size(), 4u);
    EXPECT_DOUBLE_EQ(f.mean[0].fill, 1.0);
    EXPECT_DOUBLE_EQ(f.mean[0].minSlice, 1.0);
    EXPECT_EQ(f.mean[0].slices, 8);
    EXPECT_NEAR(f.spill, 0.1 / 2.1, 0.005);
}

TEST(CrownFill, HalfAVolumeCoveredGivesHalfFillAndAnEmptySlice)
{
    std::vector<Volume> volumes = {upright(4, 2, 0)};
    CrownFill f = measure(cylinder(0.999f, 0, 2), volumes);
    EXPECT_NEAR(f.mean[0].fill, 0.5, 0.03);
    EXPECT_DOUBLE_EQ(f.mean[0].minSlice, 0.0);
    EXPECT_GE(f.mean[0].minSliceIndex, 4) << "an upper slice is the empty one";
    EXPECT_NEAR(f.spill, 0.0, 1e-9);
}

TEST(CrownFill, TheBareTrunkBelowCrownStartIsNotMeasured)
{
    // The root volume's lower half is where the trunk is bare: covering only the upper half fills it.
    std::vector<Volume> volumes = {upright(4, 2, 0.5f)};
    CrownFill f = measure(cylinder(1.05f, 2, 4), volumes);
    EXPECT_DOUBLE_EQ(f.mean[0].fill, 1.0);
    EXPECT_EQ(f.mean[0].slices, 4);
    Volume part = measuredPart(volumes[0]);
    EXPECT_FLOAT_EQ(part.cb.y, 2.0f);
    EXPECT_FLOAT_EQ(part.height, 2.0f);
    // A stacked volume above the root is measured whole.
    Volume upper = makeVolume({0, 4, 0}, {0, 6, 0}, 2, 2);
    upper.parent = 0;
    upper.params.crownStart = 0.5f;
    EXPECT_FLOAT_EQ(measuredPart(upper).height, 2.0f);
}

TEST(CrownFill, GeometryOutsideEveryVolumeIsAllSpill)
{
    std::vector<Volume> volumes = {upright(4, 2, 0)};
    CrownFill f = measure(cylinder(0.5f, 0, 4, {5, 0, 0}), volumes);
    // From azimuth 90 the offset cylinder is in front of the volume, not beside it.
    EXPECT_DOUBLE_EQ(f.views[0].spill, 1.0);
    EXPECT_DOUBLE_EQ(f.views[0].volumes[0].fill, 0.0);
    EXPECT_NEAR(f.views[2].spill, 0.0, 1e-9);
    EXPECT_NEAR(f.views[2].volumes[0].fill, 0.5, 0.03);
}

TEST(CrownFill, ALeafIsMeasuredAsItsBladeTurnedTowardTheEye)
{
    // One leaf of size 1, stalk up: the blade's area is 2 * 0.85 * integral of
    // 2.18 s (1 - s)(1 - 0.73 s) = 0.3922 m2, and the stalk strip 0.03 * 0.12 = 0.0036 m2. The renderer
    // turns the card about its stalk toward the eye, so every azimuth sees the same area.
    std::vector<Volume> volumes = {upright(4, 2, 0)};
    Leaf leaf{{0, 1, 0}, 1.0f, {0, 0, 0, 1}, 0xffffffffu};
    CrownFill f = measure(Mesh{}, volumes, {leaf}, 0.01f);
    for (const ViewFill& v : f.views)
        EXPECT_NEAR(double(v.silhouettePixels) * 1e-4, 0.3958, 0.008) << "azimuth " << v.azimuth;
}

} // namespace
