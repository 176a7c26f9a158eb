#include "growth/two_line.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace growth;

TEST(TwoLine, HorizontalLinesGiveTheirLengthsAsDiameters)
{
    DrawnLines lines{{{-2, 0, 0}, {2, 0, 0}}, {{-1, 5, 0}, {1, 5, 0}}, {0, 0, 1}};
    TwoLineResult r = volumeFromLines(lines);
    EXPECT_EQ(r.volume.cb, glm::vec3(0, 0, 0));
    EXPECT_EQ(r.volume.ct, glm::vec3(0, 5, 0));
    EXPECT_FLOAT_EQ(r.volume.wb, 4.0f);
    EXPECT_FLOAT_EQ(r.volume.wt, 2.0f);
    EXPECT_FLOAT_EQ(r.thetaBottom, 0.0f);
    EXPECT_FLOAT_EQ(r.thetaTop, 0.0f);
    EXPECT_EQ(r.side, glm::vec3(1, 0, 0)); // cross(up, toward the viewer) = the viewer's right
    EXPECT_FLOAT_EQ(glm::length(r.volume.slopeForce), 0.0f);
}

TEST(TwoLine, TiltedLineShrinksToItsProjectedWidthAndPushesSideways)
{
    // Bottom line rises 1 m over 4 m to the right: theta_b = atan(1/4), width = sqrt(17) cos(theta_b) = 4.
    // Drawn right-to-left on purpose: the result must not depend on the stroke direction.
    DrawnLines lines{{{2, 0.5f, 0}, {-2, -0.5f, 0}}, {{-1, 5, 0}, {1, 5, 0}}, {0, 0, 1}};
    TwoLineResult r = volumeFromLines(lines);
    EXPECT_NEAR(r.thetaBottom, std::atan(0.25f), 1e-6f);
    EXPECT_NEAR(r.volume.wb, 4.0f, 1e-5f);
    EXPECT_NEAR(r.volume.wt, 2.0f, 1e-6f);
    // e_s = k_theta * 0.5 * (sin theta_t + sin theta_b) * side, with k_theta = 0.3 and an upright axis.
    float expected = 0.3f * 0.5f * (1.0f / std::sqrt(17.0f));
    EXPECT_NEAR(r.volume.slopeForce.x, expected, 1e-6f);
    EXPECT_NEAR(r.volume.slopeForce.y, 0.0f, 1e-6f);
    EXPECT_NEAR(r.volume.slopeForce.z, 0.0f, 1e-6f);
}

TEST(TwoLine, LineTiltedDownToTheRightIsNegative)
{
    DrawnLines lines{{{-2, 1, 0}, {2, -1, 0}}, {{-1, 5, 0}, {1, 5, 0}}, {0, 0, 1}};
    TwoLineResult r = volumeFromLines(lines);
    EXPECT_LT(r.thetaBottom, 0.0f);
    EXPECT_LT(r.volume.slopeForce.x, 0.0f);
}

TEST(Stacking, MovesTheBottomCentreOntoTheRayAndReturnsTheMovement)
{
    Volume below = makeVolume({0, 0, 0}, {0, 5, 0}, 6, 5);
    Volume v = makeVolume({0.5f, 5.4f, 0}, {1, 10, 0}, 5, 2);
    StackAlignment a = stackOn(v, below);
    EXPECT_EQ(a.movedBottom, glm::vec3(0, 5, 0));
    EXPECT_NEAR(a.movement.x, 0.5f, 1e-6f);
    EXPECT_NEAR(a.movement.y, 0.4f, 1e-6f);
    EXPECT_EQ(v.cb, glm::vec3(0, 5, 0));
    EXPECT_EQ(v.ct, glm::vec3(1, 10, 0)); // the drawn top stays
    EXPECT_NEAR(v.height, std::sqrt(26.0f), 1e-5f);
    // e_g = k_g m / h + k_i (a - a_below), k_g = k_i = 0.5
    glm::vec3 axis = glm::normalize(glm::vec3(1, 5, 0));
    glm::vec3 expected = 0.5f * glm::vec3(0.5f, 0.4f, 0) / std::sqrt(26.0f) + 0.5f * (axis - glm::vec3(0, 1, 0));
    EXPECT_NEAR(v.offsetForce.x, expected.x, 1e-6f);
    EXPECT_NEAR(v.offsetForce.y, expected.y, 1e-6f);
    EXPECT_NEAR(v.offsetForce.z, 0.0f, 1e-6f);
}

TEST(Stacking, RayMeetsTheTopOfALeaningVolume)
{
    Volume below = makeVolume({0, 0, 0}, {2, 4, 0}, 4, 3);
    StackAlignment a = alignOnStack(below, {2, 4, 0});
    EXPECT_EQ(a.movedBottom, glm::vec3(2, 4, 0));
    EXPECT_EQ(a.movement, glm::vec3(0, 0, 0));
}
