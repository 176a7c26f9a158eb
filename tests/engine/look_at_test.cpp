// engine/look_at.h: every view direction gives a finite, orthonormal view; views that are not vertical
// are exactly glm::lookAt's (so no image moves).
#include "look_at.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace {

bool finite(const glm::mat4& m)
{
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r]))
                return false;
    return true;
}

const glm::vec3 kUp(0, 1, 0);

TEST(LookAt, StraightDownAndStraightUpGiveAFiniteView)
{
    for (glm::vec3 forward : {glm::vec3(0, -1, 0), glm::vec3(0, 1, 0), glm::vec3(0, -3, 0), glm::vec3(1e-9f, -1, 0)}) {
        const glm::mat4 view = engine::lookAlong(glm::vec3(1, 20, 2), forward, kUp);
        ASSERT_TRUE(finite(view)) << forward.y;
        // The eye maps to the origin and a point ahead to the view's -z axis.
        const glm::vec4 ahead = view * glm::vec4(glm::vec3(1, 20, 2) + 5.0f * glm::normalize(forward), 1);
        EXPECT_NEAR(ahead.x, 0, 1e-4);
        EXPECT_NEAR(ahead.y, 0, 1e-4);
        EXPECT_NEAR(ahead.z, -5, 1e-4);
    }
}

TEST(LookAt, GlmLookAtAloneHasNoViewStraightDown)
{
    // Why the helper exists: the NaN matrix that drew an empty sky.
    EXPECT_FALSE(finite(glm::lookAt(glm::vec3(0, 20, 0), glm::vec3(0, 0, 0), kUp)));
}

TEST(LookAt, AVerticalViewTurnsOnSmoothlyFromAPitchedOne)
{
    // Looking down, the image's top shows +z: where a camera looking along +z, tipped down, faced.
    EXPECT_EQ(engine::viewUp(glm::vec3(0, -1, 0), kUp), glm::vec3(0, 0, 1));
    EXPECT_EQ(engine::viewUp(glm::vec3(0, 1, 0), kUp), glm::vec3(0, 0, -1));
    const engine::ViewAxes down = engine::viewAxes(glm::vec3(0, -1, 0), kUp);
    const engine::ViewAxes tipped = engine::viewAxes(glm::normalize(glm::vec3(0, -1, 0.01f)), kUp);
    EXPECT_GT(glm::dot(down.right, tipped.right), 0.999f);
    EXPECT_GT(glm::dot(down.up, tipped.up), 0.999f);
    const engine::ViewAxes up = engine::viewAxes(glm::vec3(0, 1, 0), kUp);
    const engine::ViewAxes tippedUp = engine::viewAxes(glm::normalize(glm::vec3(0, 1, 0.01f)), kUp);
    EXPECT_GT(glm::dot(up.right, tippedUp.right), 0.999f);
    EXPECT_GT(glm::dot(up.up, tippedUp.up), 0.999f);
}

TEST(LookAt, AxesAreOrthonormalInEveryDirection)
{
    for (int i = 0; i <= 36; ++i) {
        const float pitch = -1.5707964f + float(i) * 3.1415927f / 36;
        const glm::vec3 forward = glm::normalize(glm::vec3(0.3f * std::cos(pitch), std::sin(pitch), 0.95f * std::cos(pitch)));
        const engine::ViewAxes a = engine::viewAxes(forward, kUp);
        EXPECT_NEAR(glm::length(a.right), 1, 1e-5) << pitch;
        EXPECT_NEAR(glm::length(a.up), 1, 1e-5) << pitch;
        EXPECT_NEAR(glm::dot(a.right, forward), 0, 1e-5) << pitch;
        EXPECT_NEAR(glm::dot(a.up, a.right), 0, 1e-5) << pitch;
    }
}

TEST(LookAt, OtherViewsAreExactlyGlmLookAt)
{
    const glm::vec3 eye(3, 4, -20);
    for (glm::vec3 forward : {glm::vec3(0, 0, 1), glm::normalize(glm::vec3(0.2f, -0.9f, 0.1f)),
                              glm::normalize(glm::vec3(-1, 0.99f, 0)), glm::normalize(glm::vec3(0.001f, -1, 0))}) {
        EXPECT_EQ(engine::viewUp(forward, kUp), kUp);
        EXPECT_TRUE(engine::lookAlong(eye, forward, kUp) == glm::lookAt(eye, eye + forward, kUp));
    }
}

} // namespace
