#include "tree_look.h"

#include <glm/common.hpp>

#include <algorithm>
#include <bit>
#include <cmath>

namespace engine {
namespace {

// Autumn colours: oak-like broadleaf russet-orange, birch and poplar golden yellow (poplar a little
// greener), conifers (evergreen) keep theirs; ground cover turns straw-coloured in autumn.
constexpr LookTraits kLooks[kTreeLookCount] = {
    {"broadleaf", {0.50f, 0.17f, 0.035f}, false},
    {"birch", {0.72f, 0.50f, 0.05f}, false},
    {"conifer", {0.10f, 0.20f, 0.06f}, true}, // (unused: evergreen)
    {"poplar", {0.60f, 0.52f, 0.08f}, false},
    {"ground cover", {0.42f, 0.36f, 0.14f}, true},
};

float ramp(float x, float from, float to) { return std::clamp((x - from) / (to - from), 0.0f, 1.0f); }

} // namespace

const LookTraits& lookTraits(TreeLook look) { return kLooks[std::min(uint32_t(look), kTreeLookCount - 1)]; }

SeasonState seasonState(float season)
{
    SeasonState s;
    s.value = std::isfinite(season) ? std::clamp(season, 0.0f, 3.0f) : 1.0f;
    s.fresh = 1.0f - ramp(s.value, 0.0f, 1.0f);
    s.autumn = ramp(s.value, 1.4f, 2.5f);
    s.dropped = ramp(s.value, 1.8f, 2.9f);
    s.winter = ramp(s.value, 2.5f, 3.0f);
    return s;
}

bool leafless(TreeLook look, const SeasonState& season) { return !lookTraits(look).evergreen && season.dropped >= 1.0f; }

namespace {

// material.glsl's hashUint and hash01.
uint32_t hashUint(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

float hash01(uint32_t x) { return float(hashUint(x) >> 8) * (1.0f / 16777216.0f); }

float fract(float x) { return x - std::floor(x); }

} // namespace

float leafHash(const LeafWords& w)
{
    return hash01(w[0] ^ hashUint(w[1] ^ hashUint(w[2] + 0x5ea5u)));
}

bool leafShed(TreeLook look, float hash, const SeasonState& season)
{
    return !lookTraits(look).evergreen && hash < season.dropped;
}

glm::vec3 leafSeasonColor(glm::vec3 grown, TreeLook look, float h, const SeasonState& season)
{
    const float h2 = fract(h * 7.31f + 0.17f), h3 = fract(h * 13.77f + 0.41f);
    glm::vec3 color = grown * (0.82f + 0.36f * h2) * glm::vec3(0.92f + 0.16f * h3, 1.0f, 0.95f + 0.1f * h2);
    const LookTraits& traits = lookTraits(look);
    if (traits.evergreen) {
        const float shoot = season.fresh * (h3 <= 0.35f ? 1.0f : 0.0f);
        color = glm::mix(color, color * glm::vec3(1.35f, 1.4f, 1.0f) + glm::vec3(0.02f, 0.04f, 0.0f), shoot);
        return color * (1.0f - 0.25f * season.winter);
    }
    color = glm::mix(color, color * glm::vec3(1.2f, 1.3f, 0.75f) + glm::vec3(0.05f, 0.07f, 0.0f), season.fresh);
    const float turn = std::clamp((season.autumn * 1.3f - 0.7f * h2) * 3.0f, 0.0f, 1.0f);
    const glm::vec3 autumn = traits.autumn * (0.7f + 0.6f * h3) * glm::vec3(1.0f, 0.85f + 0.3f * h, 1.0f);
    color = glm::mix(color, autumn, turn);
    const float brown = std::clamp(season.dropped * 1.4f - h3, 0.0f, 1.0f) * 0.7f;
    return glm::mix(color, glm::vec3(0.22f, 0.12f, 0.05f), brown);
}

} // namespace engine
