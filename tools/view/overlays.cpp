#include "view/overlays.h"

#include "view/interaction_tool.h"
#include "view/picking.h"
#include "grown/volume_edits.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sylva {

namespace {

// A volume's wire frustum in world space: rings at the bottom and top, four side lines.
void appendFrustum(const growth::Volume& v, const scene::ExpandedTree& tree, uint32_t color,
                   std::vector<engine::LineVertex>& out)
{
    glm::vec3 a = v.axis;
    glm::vec3 ref = std::fabs(a.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    glm::vec3 e1 = glm::normalize(glm::cross(a, ref)), e2 = glm::cross(a, e1);
    auto world = [&](glm::vec3 p) { return treeToWorld(tree, p); };
    constexpr int kSegments = 32;
    for (int ring = 0; ring < 2; ++ring) {
        glm::vec3 centre = ring == 0 ? v.cb : v.ct;
        float r = 0.5f * (ring == 0 ? v.wb : v.wt);
        for (int i = 0; i < kSegments; ++i) {
            float t0 = 6.2831853f * float(i) / kSegments, t1 = 6.2831853f * float(i + 1) / kSegments;
            out.push_back({world(centre + r * (std::cos(t0) * e1 + std::sin(t0) * e2)), color});
            out.push_back({world(centre + r * (std::cos(t1) * e1 + std::sin(t1) * e2)), color});
        }
    }
    for (int i = 0; i < 4; ++i) {
        float t = 1.5707963f * float(i);
        glm::vec3 d = std::cos(t) * e1 + std::sin(t) * e2;
        out.push_back({world(v.cb + 0.5f * v.wb * d), color});
        out.push_back({world(v.ct + 0.5f * v.wt * d), color});
    }
}

// The two lines of every volume the document holds in the drawn form.
void appendDrawnLines(const scene::Scene& document, const scene::ExpandedTree& t, std::vector<engine::LineVertex>& out)
{
    std::optional<scene::Tree> doc = documentTree(document, t.id);
    if (!doc)
        return;
    const uint32_t yellow = lineColor(1, 0.95f, 0.2f);
    auto at = [&](const scene::Vec3& p) { return treeToWorld(t, toGlm(p)); };
    for (const scene::Volume& v : doc->volumes)
        if (const scene::Lines* l = std::get_if<scene::Lines>(&v.shape))
            for (const auto* line : {&l->bottom, &l->top}) {
                out.push_back({at((*line)[0]), yellow});
                out.push_back({at((*line)[1]), yellow});
            }
}

// Fig. 8's bud points: where the trunk put out its first buds (yellow) and where first-level branches
// put out their second buds (green), as small crosses.
void appendBudPoints(const GrownScene& grown, size_t tree, std::vector<engine::LineVertex>& out)
{
    const scene::ExpandedTree& t = grown.trees[tree];
    const growth::Skeleton& sk = grown.results[grown.resultOfTree[tree]].skeleton;
    const uint32_t first = lineColor(1, 0.9f, 0.1f), second = lineColor(0.2f, 1, 0.3f);
    for (const growth::Branch& b : sk.branches) {
        if (b.parent < 0 || b.trunk)
            continue;
        const growth::Branch& parent = sk.branches[size_t(b.parent)];
        if (parent.level > 1)
            continue;
        appendCross(treeToWorld(t, sk.begin(b)->position), parent.trunk ? 0.12f * t.scale : 0.06f * t.scale,
                    parent.trunk ? first : second, out);
    }
}

} // namespace

uint32_t lineColor(float r, float g, float b, float a)
{
    auto c = [](float x) { return uint32_t(std::clamp(x, 0.0f, 1.0f) * 255.0f + 0.5f); };
    return c(r) | (c(g) << 8) | (c(b) << 16) | (c(a) << 24);
}

void appendCross(glm::vec3 at, float size, uint32_t color, std::vector<engine::LineVertex>& out)
{
    for (glm::vec3 axis : {glm::vec3(size, 0, 0), glm::vec3(0, size, 0), glm::vec3(0, 0, size)}) {
        out.push_back({at - axis, color});
        out.push_back({at + axis, color});
    }
}

void appendTreeOverlay(const GrownScene& grown, size_t tree, int editedVolume, std::vector<engine::LineVertex>& out)
{
    const scene::ExpandedTree& t = grown.trees[tree];
    for (size_t v = 0; v < t.spec.volumes.size(); ++v)
        appendFrustum(t.spec.volumes[v], t,
                      int(v) == editedVolume ? lineColor(1, 0.5f, 0.8f) : lineColor(0.9f, 0.35f, 0.6f, 0.7f), out);
    appendDrawnLines(grown.scene, t, out);
    appendBudPoints(grown, tree, out);
}

} // namespace sylva
