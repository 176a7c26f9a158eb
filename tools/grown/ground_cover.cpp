#include "grown/ground_cover.h"

#include "growth/rng.h"

#include <algorithm>
#include <cmath>

namespace sylva {

namespace {

constexpr uint64_t kTuftShapeSalt = 0x7f75a9e;
// The share of a leaf card its blade covers (leaf_blade.glsl's outline is about this much of the card).
constexpr double kBladeShare = 0.5;

} // namespace

std::vector<scene::CanopyDisc> canopyDiscs(const GrownScene& grown)
{
    std::vector<scene::CanopyDisc> discs;
    std::vector<double> leafArea(grown.results.size(), 0.0);
    for (size_t r = 0; r < grown.results.size(); ++r)
        for (const growth::LeafInstance& l : grown.results[r].leaves) {
            const double size = growth::leafSize(l);
            leafArea[r] += kBladeShare * size * size;
        }
    for (size_t i = 0; i < grown.trees.size(); ++i) {
        const scene::ExpandedTree& t = grown.trees[i];
        const growth::TreeResult& r = grown.results[grown.resultOfTree[i]];
        glm::vec2 lo(r.boundsMin.x, r.boundsMin.z), hi(r.boundsMax.x, r.boundsMax.z);
        glm::vec2 c = 0.5f * (lo + hi) * t.scale;
        float cs = std::cos(t.rotation), sn = std::sin(t.rotation);
        // The bounds' centre turned as the instance is (about +Y), from the trunk.
        scene::CanopyDisc d;
        d.x = double(t.position.x) + double(c.x * cs + c.y * sn);
        d.z = double(t.position.z) + double(-c.x * sn + c.y * cs);
        d.radius = 0.5 * double(std::max(hi.x - lo.x, hi.y - lo.y) * t.scale);
        if (d.radius <= 0)
            continue;
        double area = 3.14159265358979 * d.radius * d.radius;
        d.density = std::min(1.0, leafArea[grown.resultOfTree[i]] * double(t.scale * t.scale) / area);
        discs.push_back(d);
    }
    return discs;
}

GroundCover makeGroundCover(const GrownScene& grown)
{
    if (grown.scene.understory.empty())
        return {};
    return makeGroundCover(grown.scene, canopyDiscs(grown));
}

GroundCover makeGroundCover(const scene::Scene& s, std::span<const scene::CanopyDisc> canopy)
{
    GroundCover g;
    if (s.understory.empty())
        return g;
    for (size_t l = 0; l < s.understory.size(); ++l)
        for (uint16_t v = 0; v < scene::kTuftVariants; ++v)
            g.meshes.push_back(makeTuftMesh(s.understory[l], growth::hash64(scene::understorySeed(s, l), kTuftShapeSalt, v)));
    std::vector<scene::Tuft> tufts = scene::placeUnderstory(s, canopy);
    g.instances.reserve(tufts.size());
    for (const scene::Tuft& t : tufts) {
        engine::TreeInstanceDesc d;
        d.mesh = uint32_t(t.layer) * scene::kTuftVariants + t.variant;
        d.position = glm::vec3(t.x, t.y, t.z);
        d.scale = t.height / g.meshes[d.mesh].height;
        d.rotation = {0, std::sin(0.5f * t.rotation), 0, std::cos(0.5f * t.rotation)};
        g.instances.push_back(d);
    }
    return g;
}

} // namespace sylva
