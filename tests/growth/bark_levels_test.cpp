// The bark levels implied by the tube grids (growth/bark_levels.h): within their error of the full
// mesh, facing out as it does, and fewer triangles.
#include "growth/bark_levels.h"
#include "growth/tree_builder.h"

#include "test_trees.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

using namespace growth;

namespace {

TreeResult grownTree()
{
    TreeResult r;
    TreeBuilder().build(growth::testing::twoVolumeTree(11), r);
    return r;
}

float largestExtent(const BarkMesh& m) { return std::max(m.box.extent.x, std::max(m.box.extent.y, m.box.extent.z)); }

// The distance from p to triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
float distanceToTriangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0)
        return glm::length(p - a);
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3)
        return glm::length(p - b);
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
        return glm::length(p - (a + ab * (d1 / (d1 - d3))));
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6)
        return glm::length(p - c);
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
        return glm::length(p - (a + ac * (d2 / (d2 - d6))));
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
        return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
    const float denom = 1.0f / (va + vb + vc);
    return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

struct LevelCheck {
    float worst = 0;        // the farthest a full-mesh vertex of a kept tube is from its tube's level
    size_t keptTubes = 0;
    float thickestDropped = 0; // the largest distance of a dropped tube's vertex from its ring's centre
};

// Each tube's level triangles are those whose vertices fall in its vertex range (tube order).
LevelCheck check(const BarkMesh& m, const std::vector<uint32_t>& level)
{
    LevelCheck out;
    size_t t = 0;
    for (const BarkTube& tube : m.tubes) {
        const uint32_t end = tube.firstVertex + tube.vertexCount();
        const size_t first = t;
        while (t < level.size() && level[t] < end)
            t += 3;
        if (t == first) { // dropped: thin everywhere
            const uint32_t stride = tube.sides + 1u;
            for (uint32_t r = 0; r < tube.rings; ++r) {
                glm::vec3 centre(0);
                for (uint32_t k = 0; k < tube.sides; ++k)
                    centre += m.position(tube.firstVertex + r * stride + k);
                centre /= float(tube.sides);
                for (uint32_t k = 0; k < tube.sides; ++k)
                    out.thickestDropped =
                        std::max(out.thickestDropped, glm::length(m.position(tube.firstVertex + r * stride + k) - centre));
            }
            continue;
        }
        out.keptTubes++;
        for (uint32_t v = tube.firstVertex; v < end; ++v) {
            float nearest = FLT_MAX;
            for (size_t i = first; i < t; i += 3)
                nearest = std::min(nearest, distanceToTriangle(m.position(v), m.position(level[i]), m.position(level[i + 1]),
                                                               m.position(level[i + 2])));
            out.worst = std::max(out.worst, nearest);
        }
    }
    EXPECT_EQ(t, level.size()) << "every level triangle lies in a tube's range, in tube order";
    return out;
}

} // namespace

TEST(BarkLevels, AGrownTreesLevelsStayWithinTheirError)
{
    const TreeResult tree = grownTree();
    const BarkMesh& m = tree.bark;
    const float size = largestExtent(m);
    const size_t full = m.indexCount();
    for (float relative : {0.001f, 0.005f}) {
        std::vector<uint32_t> level;
        barkLevelIndices(m, relative, level);
        ASSERT_EQ(level.size() % 3, 0u);
        ASSERT_GT(level.size(), 0u);
        const LevelCheck c = check(m, level);
        const float error = relative * size, step = glm::length(m.box.extent) / 65535.0f;
        // Quantized positions: a ring's vertices are within a step of where the mesher put them.
        EXPECT_LE(c.worst, error + 2 * step) << "relative error " << relative;
        EXPECT_LE(c.thickestDropped, error + 2 * step);
        EXPECT_GT(c.keptTubes, 0u);
        std::printf("error %.4f of %.1f m: %zu of %zu triangles, %zu of %zu tubes kept, vertices at most %.2f mm "
                    "from the level (bound %.2f mm)\n",
                    relative, size, level.size() / 3, full / 3, c.keptTubes, m.tubes.size(), c.worst * 1000.0f,
                    error * 1000.0f);
    }
}

TEST(BarkLevels, CoarserLevelsHaveFewerTriangles)
{
    const TreeResult tree = grownTree();
    std::vector<uint32_t> near, reduced;
    barkLevelIndices(tree.bark, 0.001f, near);
    barkLevelIndices(tree.bark, 0.005f, reduced);
    EXPECT_LT(near.size(), tree.bark.indexCount() * 6 / 10);
    EXPECT_LT(reduced.size(), near.size() / 2);
    std::vector<uint32_t> exact;
    barkLevelIndices(tree.bark, -1.0f, exact);
    EXPECT_EQ(exact, barkIndices(tree.bark)) << "a negative error keeps the full mesh, in its order";
}

TEST(BarkLevels, TrianglesFaceOutAsTheFullMeshsDo)
{
    const TreeResult tree = grownTree();
    const BarkMesh& m = tree.bark;
    std::vector<uint32_t> level;
    barkLevelIndices(m, 0.005f, level);
    size_t inward = 0, counted = 0;
    for (size_t i = 0; i < level.size(); i += 3) {
        const glm::vec3 a = m.position(level[i]), b = m.position(level[i + 1]), c = m.position(level[i + 2]);
        const glm::vec3 n = glm::cross(b - a, c - a);
        if (glm::length(n) < 1e-8f)
            continue;
        const glm::vec3 vertexNormals = m.normal(level[i]) + m.normal(level[i + 1]) + m.normal(level[i + 2]);
        counted++;
        inward += glm::dot(n, vertexNormals) < 0 ? 1 : 0;
    }
    EXPECT_GT(counted, 100u);
    EXPECT_EQ(inward, 0u);
}

TEST(BarkLevels, AStraightTrunkKeepsOnlyTheRingsItNeeds)
{
    // The one-volume tree without branches and without flare: a bare trunk, smooth, so at 5 cm most of
    // its rings and sides go.
    TreeSpec spec = growth::testing::oneVolumeTree(3);
    spec.volumes[0].params.firstBuds = {0, 0};
    spec.volumes[0].params.form.flare = 0;
    spec.volumes[0].params.form.twigRadius = 0.05f;
    TreeResult r;
    TreeBuilder().build(spec, r);
    ASSERT_EQ(r.bark.tubes.size(), 1u);
    const BarkTube& t = r.bark.tubes[0];
    std::vector<uint32_t> level;
    barkLevelIndices(r.bark, 0.005f, level);
    const size_t full = r.bark.indexCount();
    EXPECT_LT(level.size(), full / 2) << t.rings << " rings of " << t.sides << " sides";
    const LevelCheck c = check(r.bark, level);
    EXPECT_LE(c.worst, 0.005f * largestExtent(r.bark) + 2 * glm::length(r.bark.box.extent) / 65535.0f);
}
