#include "growth/bark_mesher.h"
#include "growth/tree_builder.h"

#include "test_trees.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace growth;
using growth::testing::oneVolumeTree;
using growth::testing::twoVolumeTree;

namespace {


void expectValidMesh(const TreeResult& r)
{
    const BarkMesh& m = r.bark;
    ASSERT_GT(m.vertices.size(), 0u);
    // The tubes' vertex ranges follow each other and cover every vertex.
    uint32_t next = 0;
    for (const BarkTube& t : m.tubes) {
        ASSERT_EQ(t.firstVertex, next);
        ASSERT_GE(t.sides, 3u);
        ASSERT_GE(t.rings, 2u);
        next += t.vertexCount();
    }
    ASSERT_EQ(next, m.vertices.size());
    const std::vector<uint32_t> indices = barkIndices(m);
    ASSERT_EQ(indices.size(), m.indexCount());
    for (uint32_t i : indices)
        ASSERT_LT(i, m.vertices.size());
    ASSERT_TRUE(std::isfinite(m.box.origin.x) && std::isfinite(m.box.extent.x));
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        const glm::vec3 p = m.position(i);
        const glm::vec2 uv = m.uv(i);
        ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
        ASSERT_TRUE(std::isfinite(uv.x) && std::isfinite(uv.y));
        ASSERT_NEAR(glm::length(m.normal(i)), 1.0f, 1e-5f);
    }
    for (size_t t = 0; t < indices.size(); t += 3) {
        glm::dvec3 a = m.position(indices[t]), b = m.position(indices[t + 1]), c = m.position(indices[t + 2]);
        ASSERT_GT(glm::length(glm::cross(b - a, c - a)), 0.0) << "degenerate triangle " << t / 3;
    }
}

// The one-volume tree without branches and without root flare: a bare trunk, whose mesh counts follow
// from its ring count. Its twig radius makes it about 0.25 m thick at the base (growth/pipe_model.h).
TreeResult trunkOnlyTree()
{
    TreeSpec spec = oneVolumeTree(3);
    spec.volumes[0].params.firstBuds = {0, 0};
    spec.volumes[0].params.form.flare = 0;
    spec.volumes[0].params.form.twigRadius = 0.05f;
    TreeResult r;
    TreeBuilder().build(spec, r);
    return r;
}

} // namespace

TEST(BarkMesher, MeshesAreValidForEveryTestTree)
{
    TreeBuilder builder;
    TreeResult r;
    for (uint64_t seed : {1u, 2u}) {
        builder.build(oneVolumeTree(seed), r);
        expectValidMesh(r);
        builder.build(twoVolumeTree(seed), r);
        expectValidMesh(r);
    }
}

TEST(BarkMesher, TrunkOnlyTreeHasExactCounts)
{
    const TreeResult r = trunkOnlyTree();
    ASSERT_EQ(r.skeleton.branches.size(), 1u);
    const Branch& trunk = r.skeleton.branches[0];
    const uint32_t S = trunk.nodeCount - 1u;
    EXPECT_EQ(S, 12u);
    // Pipe model with one tip: sides = ceil(2 pi r / 0.03) at the base radius.
    const uint32_t unclamped = uint32_t(std::ceil(2.0 * 3.14159265358979 * r.skeleton.nodes[trunk.firstNode].radius / 0.03));
    ASSERT_GT(unclamped, 16u);
    const uint32_t R = 16; // clamped to maxSides
    EXPECT_EQ(r.bark.vertices.size(), (S + 1) * (R + 1) + 1);
    EXPECT_EQ(r.bark.triangleCount(), S * R * 2 + R);
    EXPECT_TRUE(r.leaves.empty());
    expectValidMesh(r);
}

TEST(BarkMesher, RingsAreClosedAndCircular)
{
    const TreeResult r = trunkOnlyTree();
    const Skeleton& sk = r.skeleton;
    const uint32_t R = 16;
    ASSERT_EQ(sk.branches.size(), 1u);
    ASSERT_GE(r.bark.vertices.size(), size_t(sk.branches[0].nodeCount) * (R + 1));
    for (uint32_t ring = 0; ring < sk.branches[0].nodeCount; ++ring) {
        const size_t v = ring * (R + 1);
        // Within the positions' quantization step (a third of a millimetre on this trunk).
        const float step = glm::length(r.bark.box.extent) / 65535.0f;
        EXPECT_NEAR(glm::length(r.bark.position(v) - r.bark.position(v + R)), 0.0f, 1e-5f) << "seam of ring " << ring;
        EXPECT_FLOAT_EQ(r.bark.uv(v).x, 0.0f);
        EXPECT_FLOAT_EQ(r.bark.uv(v + R).x, 1.0f);
        glm::vec3 centre = sk.nodes[ring].position;
        for (uint32_t k = 0; k < R; ++k)
            EXPECT_NEAR(glm::length(r.bark.position(v + k) - centre), sk.nodes[ring].radius, step);
    }
}

TEST(BarkMesher, SharpTurnsGetExtraRings)
{
    // A hand-made two-internode branch with a 90 degree bend.
    Skeleton sk;
    Branch b;
    b.nodeCount = 3;
    b.maxNodes = 3;
    b.trunk = true;
    sk.branches.push_back(b);
    sk.nodes = {{{0, 0, 0}, {1, 0, 0}, 0, 0.01f}, {{0, 1, 0}, {1, 0, 0}, 1, 0.01f}, {{1, 1, 0}, {0, 0, 1}, 2, 0.01f}};
    BarkMesher mesher;
    BarkMesh mesh;
    mesher.mesh(sk, {}, mesh);
    const uint32_t R = 3; // ceil(2 pi 0.01 / 0.03)
    // Each internode turns 45 degrees between its end tangents: 1 + floor(0.785 / 0.35) = 3 rings.
    EXPECT_EQ(mesh.vertices.size(), (1 + 3 + 3) * (R + 1) + 1);
}

TEST(BarkMesher, ReusesItsBuffersAcrossTrees)
{
    TreeBuilder builder;
    TreeResult r;
    builder.build(twoVolumeTree(1), r);
    const BarkVertex* before = r.bark.vertices.data();
    size_t capacity = r.bark.vertices.capacity();
    builder.build(oneVolumeTree(1), r);
    if (r.bark.vertices.size() <= capacity) {
        EXPECT_EQ(r.bark.vertices.data(), before);
    }
}
