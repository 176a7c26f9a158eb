// Weber and Penn's ShapeRatio for the eight crown shapes against values worked out by hand.
#include "growth/sketch/shape_ratio.h"

#include <gtest/gtest.h>

#include <array>

namespace {

using sketch::CrownShape;

constexpr std::array<double, 6> kR = {0, 0.25, 0.5, 0.7, 0.75, 1};

struct Row {
    CrownShape shape;
    const char* name;
    std::array<double, 6> expected; // at kR
};

// sin(pi/4) = 0.70710678, sin(0.7 pi) = 0.80901699, sin(pi/8) = 0.38268343, sin(0.35 pi) = 0.89100652,
// sin(0.375 pi) = 0.92387953.
const Row kRows[] = {
    {CrownShape::Conical, "conical", {0.2, 0.4, 0.6, 0.76, 0.8, 1.0}},
    {CrownShape::Spherical, "spherical", {0.2, 0.76568542, 1.0, 0.84721360, 0.76568542, 0.2}},
    {CrownShape::Hemispherical, "hemispherical", {0.2, 0.50614675, 0.76568542, 0.91280522, 0.93910363, 1.0}},
    {CrownShape::Cylindrical, "cylindrical", {1, 1, 1, 1, 1, 1}},
    {CrownShape::TaperedCylindrical, "taperedCylindrical", {0.5, 0.625, 0.75, 0.85, 0.875, 1.0}},
    {CrownShape::Flame, "flame", {0, 0.35714286, 0.71428571, 1.0, 0.83333333, 0}},
    {CrownShape::InverseConical, "inverseConical", {1, 0.8, 0.6, 0.44, 0.4, 0.2}},
    {CrownShape::TendFlame, "tendFlame", {0.5, 0.67857143, 0.85714286, 1.0, 0.91666667, 0.5}},
};

TEST(ShapeRatio, EveryShapeMatchesHandComputedValues)
{
    for (const Row& row : kRows)
        for (size_t i = 0; i < kR.size(); ++i)
            EXPECT_NEAR(sketch::shapeRatio(row.shape, kR[i]), row.expected[i], 1e-7) << row.name << " at r = " << kR[i];
}

TEST(ShapeRatio, NamesAndOrderFollowTheThesis)
{
    CrownShape s = CrownShape::Conical;
    for (const Row& row : kRows) {
        EXPECT_EQ(s, row.shape);
        EXPECT_STREQ(sketch::shapeName(s), row.name);
        EXPECT_EQ(sketch::shapeFromName(row.name), row.shape);
        s = sketch::nextShape(s);
    }
    EXPECT_EQ(s, CrownShape::Conical); // after tend flame, back to the first
    EXPECT_FALSE(sketch::shapeFromName("envelope"));
}

TEST(ShapeRatio, ClampsItsArgument)
{
    EXPECT_DOUBLE_EQ(sketch::shapeRatio(CrownShape::Conical, -1), 0.2);
    EXPECT_DOUBLE_EQ(sketch::shapeRatio(CrownShape::Conical, 2), 1.0);
}

} // namespace
