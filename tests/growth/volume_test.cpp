#include "growth/volume.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace growth;

TEST(Volume, DerivesAxisHeightAndSlopeForce)
{
    Volume v = makeVolume({1, 0, 0}, {1, 0, 4}, 2, 1); // lying along +z
    EXPECT_FLOAT_EQ(v.height, 4.0f);
    EXPECT_FLOAT_EQ(v.axis.z, 1.0f);
    // e_s = k_s (a - up) = 0.5 * (0, -1, 1)
    EXPECT_FLOAT_EQ(v.slopeForce.x, 0.0f);
    EXPECT_FLOAT_EQ(v.slopeForce.y, -0.5f);
    EXPECT_FLOAT_EQ(v.slopeForce.z, 0.5f);
}

TEST(Volume, UprightVolumeHasNoSlopeForce)
{
    Volume v = makeVolume({0, 0, 0}, {0, 3, 0}, 2, 1);
    EXPECT_FLOAT_EQ(v.slopeForce.x, 0.0f);
    EXPECT_FLOAT_EQ(v.slopeForce.y, 0.0f);
    EXPECT_FLOAT_EQ(v.slopeForce.z, 0.0f);
}

TEST(Volume, RadiusInterpolatesTheDiameters)
{
    Volume v = makeVolume({0, 0, 0}, {0, 10, 0}, 8, 2);
    EXPECT_FLOAT_EQ(radiusAt(v, 0), 4.0f);
    EXPECT_FLOAT_EQ(radiusAt(v, 1), 1.0f);
    EXPECT_FLOAT_EQ(radiusAt(v, 0.5f), 2.5f);
}

TEST(Volume, ContainmentFollowsTheSlantedWall)
{
    Volume v = makeVolume({0, 0, 0}, {0, 10, 0}, 8, 2);
    EXPECT_TRUE(contains(v, {0, 5, 0}));
    EXPECT_TRUE(contains(v, {2.4f, 5, 0}));  // R(0.5) = 2.5
    EXPECT_FALSE(contains(v, {2.6f, 5, 0}));
    EXPECT_TRUE(contains(v, {2.6f, 5, 0}, 0.2f));
    EXPECT_FALSE(contains(v, {0, -0.1f, 0}));
    EXPECT_FALSE(contains(v, {0, 10.1f, 0}));
    EXPECT_TRUE(contains(v, {3.9f, 0.0f, 0}));
}

TEST(Volume, AxialCoordinatesAndSignedDistance)
{
    Volume v = makeVolume({0, 0, 0}, {0, 10, 0}, 8, 2);
    AxialCoords c = axialCoords(v, {0, 5, 3});
    EXPECT_FLOAT_EQ(c.s, 0.5f);
    EXPECT_FLOAT_EQ(c.radial, 3.0f);
    EXPECT_NEAR(signedDistance(v, {0, 5, 0}), -2.5f, 1e-6f);
    EXPECT_NEAR(signedDistance(v, {0, 12, 0}), 2.0f, 1e-6f);
    EXPECT_NEAR(signedDistance(v, {3.0f, 5, 0}), 0.5f, 1e-6f);
}

TEST(Volume, TranslateMovesEveryPoint)
{
    Volume v = makeVolume({0, 0, 0}, {0, 1, 0}, 1, 1);
    translate(v, {1, 2, 3});
    EXPECT_EQ(v.cb, glm::vec3(1, 2, 3));
    EXPECT_EQ(v.ct, glm::vec3(1, 3, 3));
    EXPECT_EQ(v.attach, glm::vec3(1, 2, 3));
}
