// The two volume forms of the format load to the same internal growth::Volume (Kim 2013, Sec. 3.2).
#include "growth/scene/expand.h"
#include "growth/scene/growth_param_table.h"
#include "growth/scene/scene_load.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <type_traits>

namespace {

std::vector<growth::Volume> volumesOf(const std::string& volumesJson)
{
    std::string text = R"({"format": "sylva-scene", "version": 1, "trees": [{"id": 0, "position": [0, 0], "volumes": )" +
                       volumesJson + "}]}";
    scene::LoadResult r = scene::parseScene(text, "mem.json");
    std::string errors;
    for (const scene::LoadError& e : r.errors)
        errors += scene::formatError(e) + "\n";
    EXPECT_TRUE(r.scene) << errors;
    if (!r.scene)
        return {};
    return scene::toGrowthVolumes(r.scene->trees[0].volumes);
}

void expectNear(glm::vec3 a, glm::vec3 b, const char* what)
{
    EXPECT_NEAR(a.x, b.x, 1e-5f) << what;
    EXPECT_NEAR(a.y, b.y, 1e-5f) << what;
    EXPECT_NEAR(a.z, b.z, 1e-5f) << what;
}

TEST(VolumeForms, HorizontalLinesEqualTheGeneratedFrustum)
{
    auto drawn = volumesOf(R"([{"lines": {"bottom": [[-2, 0, 0], [2, 0, 0]], "top": [[-1, 5, 0], [1, 5, 0]],
                                          "planeNormal": [0, 0, 1]}}])");
    auto generated = volumesOf(R"([{"cb": [0, 0, 0], "ct": [0, 5, 0], "wb": 4, "wt": 2}])");
    ASSERT_EQ(drawn.size(), 1u);
    ASSERT_EQ(generated.size(), 1u);
    const growth::Volume& d = drawn[0];
    const growth::Volume& g = generated[0];
    expectNear(d.cb, {0, 0, 0}, "cb");
    expectNear(d.ct, {0, 5, 0}, "ct");
    EXPECT_NEAR(d.wb, 4.0f, 1e-5f);
    EXPECT_NEAR(d.wt, 2.0f, 1e-5f);
    expectNear(d.cb, g.cb, "cb");
    expectNear(d.ct, g.ct, "ct");
    EXPECT_NEAR(d.wb, g.wb, 1e-6f);
    EXPECT_NEAR(d.wt, g.wt, 1e-6f);
    expectNear(d.axis, g.axis, "axis");
    EXPECT_NEAR(d.height, g.height, 1e-6f);
    EXPECT_NEAR(d.lineTilt, 0.0f, 1e-6f);
    expectNear(d.slopeForce, g.slopeForce, "slope force"); // level lines add no tilt term
    expectNear(d.planeNormal, {0, 0, 1}, "plane normal");
}

// Top line tilted by 45 degrees (right end higher): its length is 2 * sqrt(2), so its width is
// 2 * sqrt(2) * cos(45 deg) = 2; the mean tilt is 0.5 * (sin 45 deg + sin 0).
TEST(VolumeForms, TiltedLineWidthIsItsLengthTimesCosTheta)
{
    auto drawn = volumesOf(R"([{"lines": {"bottom": [[-2, 0, 0], [2, 0, 0]], "top": [[-1, 4, 0], [1, 6, 0]],
                                          "planeNormal": [0, 0, 1]}}])");
    ASSERT_EQ(drawn.size(), 1u);
    const growth::Volume& d = drawn[0];
    expectNear(d.ct, {0, 5, 0}, "ct at the top line's midpoint");
    EXPECT_NEAR(d.wb, 4.0f, 1e-5f);
    EXPECT_NEAR(d.wt, 2.0f * std::sqrt(2.0f) * std::cos(0.78539816f), 1e-5f);
    EXPECT_NEAR(d.wt, 2.0f, 1e-5f);
    EXPECT_NEAR(d.lineTilt, 0.5f * std::sin(0.78539816f), 1e-5f);
}

// A bottom line tilted by 30 degrees: length 4 / cos(30 deg), width back to 4.
TEST(VolumeForms, TiltedBottomLineAt30Degrees)
{
    const float t = std::tan(0.52359878f); // 30 degrees
    std::string json = R"([{"lines": {"bottom": [[-2, )" + std::to_string(-2 * t) + R"(, 0], [2, )" +
                       std::to_string(2 * t) + R"(, 0]], "top": [[-1, 5, 0], [1, 5, 0]], "planeNormal": [0, 0, 1]}}])";
    auto drawn = volumesOf(json);
    ASSERT_EQ(drawn.size(), 1u);
    EXPECT_NEAR(drawn[0].wb, 4.0f, 1e-4f);
    EXPECT_NEAR(drawn[0].lineTilt, 0.5f * 0.5f, 1e-4f);
}

TEST(VolumeForms, StackedVolumeSitsOnItsParentsTop)
{
    auto vs = volumesOf(R"([{"cb": [0, 0, 0], "ct": [0, 5, 0], "wb": 4, "wt": 3},
                            {"parent": 0, "cb": [1, 5.5, 0], "ct": [1, 9, 0], "wb": 3, "wt": 1}])");
    ASSERT_EQ(vs.size(), 2u);
    expectNear(vs[1].cb, {0, 5, 0}, "moved onto the parent's top centre");
    expectNear(vs[1].ct, {1, 9, 0}, "drawn top kept");
    EXPECT_EQ(vs[1].parent, 0);
    EXPECT_GT(glm::length(vs[1].offsetForce), 0.0f);
}

TEST(VolumeForms, IndependentVolumeKeepsKindParentAndAttach)
{
    auto vs = volumesOf(R"([{"cb": [0, 0, 0], "ct": [0, 5, 0], "wb": 4, "wt": 3},
                            {"kind": "independent", "parent": 0, "attach": [0, 2, 0],
                             "cb": [0.2, 2, 0], "ct": [3, 4, 0], "wb": 1, "wt": 2}])");
    ASSERT_EQ(vs.size(), 2u);
    EXPECT_EQ(vs[1].kind, growth::VolumeKind::Independent);
    EXPECT_EQ(vs[1].parent, 0);
    expectNear(vs[1].attach, {0, 2, 0}, "attach");
    expectNear(vs[1].cb, {0.2f, 2, 0}, "not moved");
}

TEST(VolumeForms, DegreesBecomeRadiansAndDefaultsMatchGrowth)
{
    // Row by row through the table: degrees agree to float precision, everything else exactly.
    growth::VolumeParams fromScene = scene::toVolumeParams(scene::GrowthParams{});
    growth::VolumeParams growthDefaults;
    for (const scene::GrowthParam& row : scene::growthParams()) {
        const double tolerance = row.unit == "degrees" ? 1e-6 : 0.0;
        std::visit(
            [&](auto* mine, auto* theirs) {
                using T = decltype(mine);
                if constexpr (!std::is_same_v<T, decltype(theirs)>)
                    ADD_FAILURE() << row.pointer();
                else if constexpr (std::is_same_v<T, float*>)
                    EXPECT_NEAR(*mine, *theirs, tolerance) << row.pointer();
                else if constexpr (std::is_same_v<T, growth::IntRange*>)
                    EXPECT_TRUE(mine->min == theirs->min && mine->max == theirs->max) << row.pointer();
                else
                    EXPECT_EQ(*mine, *theirs) << row.pointer();
            },
            row.grower(fromScene), row.grower(growthDefaults));
    }

    scene::GrowthParams g;
    g.branchAngle.bottom = 90;
    EXPECT_NEAR(scene::toVolumeParams(g).branchAngleBottom, 1.5707963f, 1e-6f);
}

} // namespace
