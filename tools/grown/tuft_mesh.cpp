#include "grown/tuft_mesh.h"

#include "growth/leaves.h"
#include "growth/rng.h"
#include "growth/vertex_codec.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sylva {
namespace {

constexpr float kPi = 3.14159265f;
constexpr int kGrassBlades = 20;
constexpr int kShrubStems = 5;
constexpr int kShrubLeaves = 160;
constexpr int kStemSides = 6;
// The drawn blade spans the card from 0.12 to 0.97 of its height (engine/render_types.h).
constexpr float kBladeStart = 0.12f, kBladeSpan = 0.85f;

uint32_t packColor(glm::vec3 c)
{
    auto byte = [](float x) { return uint32_t(std::clamp(x, 0.0f, 1.0f) * 255.0f + 0.5f); };
    return byte(c.x) | (byte(c.y) << 8) | (byte(c.z) << 16) | (255u << 24);
}

glm::vec4 quatXyzw(const glm::quat& q) { return {q.x, q.y, q.z, q.w}; }

// A card whose +Y is `stalk` and +Z (its blade's normal) as near `facing` as it can be.
glm::vec4 cardOrientation(glm::vec3 stalk, glm::vec3 facing)
{
    glm::vec3 y = glm::normalize(stalk);
    glm::vec3 x = glm::cross(y, facing);
    x = glm::length(x) > 1e-4f ? glm::normalize(x) : glm::normalize(glm::cross(y, glm::vec3(1, 0, 0)));
    glm::vec3 z = glm::cross(x, y);
    return quatXyzw(glm::quat_cast(glm::mat3(x, y, z)));
}

glm::vec3 tint(const scene::UnderstoryLayer& l, growth::Pcg32& rng, float depth)
{
    glm::vec3 c(float(l.color[0]), float(l.color[1]), float(l.color[2]));
    return c * (1.0f + float(l.colorJitter) * rng.uniform(-1.0f, 1.0f)) * depth;
}

// Bounds of the cards as the renderer may turn them about their stalks (any horizontal direction),
// `halfWidth` the blade's widest half-width in card units: tight bounds make a tight impostor card,
// and an impostor's empty pixels cost lavapipe as much as its full ones.
void addCardBounds(TuftMesh& m, const growth::Leaf& c, glm::vec3 stalk, float halfWidth)
{
    glm::vec3 tip = c.position + stalk * (0.98f * c.size);
    glm::vec3 side(halfWidth * c.size, 0, halfWidth * c.size);
    m.boundsMin = glm::min(m.boundsMin, glm::min(c.position, tip) - side);
    m.boundsMax = glm::max(m.boundsMax, glm::max(c.position, tip) + side);
}

// The cards as the renderer's compact ones (growth's LeafInstance has LeafCard's layout), in their own box.
void packCards(TuftMesh& m, const std::vector<growth::Leaf>& cards)
{
    std::vector<growth::LeafInstance> packed;
    const growth::VertexBox box = growth::packLeaves(cards, packed);
    static_assert(sizeof(growth::LeafInstance) == sizeof(engine::LeafCard));
    m.leafBox = {box.origin, box.extent};
    m.leaves.resize(packed.size());
    std::memcpy(m.leaves.data(), packed.data(), packed.size() * sizeof(engine::LeafCard));
}

TuftMesh grassTuft(const scene::UnderstoryLayer& l, growth::Pcg32& rng, float height)
{
    TuftMesh m;
    std::vector<growth::Leaf> cards;
    // A grass blade: about a sixteenth of its length wide at the base, tapering to a point.
    for (size_t i = 0; i < engine::kLeafBladeStations; ++i) {
        float t = (float(i) + 0.5f) / float(engine::kLeafBladeStations);
        m.leafBlade.push_back(0.03f * std::pow(1.0f - t, 0.8f) + 0.003f);
    }
    const float radius = 0.5f * float(l.width);
    for (int b = 0; b < kGrassBlades; ++b) {
        float around = 2.0f * kPi * rng.uniform();
        float out = radius * std::sqrt(rng.uniform());
        glm::vec3 base(out * std::cos(around), 0, out * std::sin(around));
        // Leaning outward, the outer blades more, each a little aside.
        float lean = (0.1f + 0.5f * out / std::max(radius, 1e-3f)) * rng.uniform(0.5f, 1.0f);
        float turn = around + rng.uniform(-0.6f, 0.6f);
        glm::vec3 stalk(std::sin(lean) * std::cos(turn), std::cos(lean), std::sin(lean) * std::sin(turn));
        float length = height * rng.uniform(0.55f, 1.0f) / std::cos(lean);
        growth::Leaf c{};
        c.size = length / kBladeSpan;
        c.position = base - stalk * (kBladeStart * c.size);
        c.orientation = cardOrientation(stalk, glm::vec3(std::cos(around), 0, std::sin(around)));
        c.color = packColor(tint(l, rng, 0.8f + 0.2f * out / std::max(radius, 1e-3f)));
        cards.push_back(c);
        addCardBounds(m, c, stalk, m.leafBlade[0]);
    }
    packCards(m, cards);
    return m;
}

struct StemVertex {
    glm::vec3 position, normal;
    glm::vec2 uv;
};

// A stem: a six-sided tapered tube from `base` to `tip` (its vertices to `stems`, encoded by encodeStems).
void addStem(TuftMesh& m, std::vector<StemVertex>& stems, glm::vec3 base, glm::vec3 tip, float radius)
{
    glm::vec3 axis = glm::normalize(tip - base);
    glm::vec3 u = glm::normalize(glm::cross(axis, std::fabs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    glm::vec3 v = glm::cross(axis, u);
    const uint32_t first = uint32_t(stems.size());
    for (int ring = 0; ring < 2; ++ring)
        for (int s = 0; s < kStemSides; ++s) {
            float a = 2.0f * kPi * float(s) / float(kStemSides);
            glm::vec3 n = u * std::cos(a) + v * std::sin(a);
            StemVertex vert;
            vert.position = (ring == 0 ? base : tip) + n * (ring == 0 ? radius : 0.4f * radius);
            vert.normal = n;
            vert.uv = {float(s) / float(kStemSides), float(ring) * glm::length(tip - base) * 4.0f};
            stems.push_back(vert);
            m.boundsMin = glm::min(m.boundsMin, vert.position);
            m.boundsMax = glm::max(m.boundsMax, vert.position);
        }
    for (uint32_t s = 0; s < kStemSides; ++s) {
        uint32_t a = first + s, b = first + (s + 1) % kStemSides;
        for (uint32_t i : {a, b, b + kStemSides, a, b + kStemSides, a + kStemSides})
            m.indices.push_back(i);
    }
}

// The stems as the renderer's compact vertices, quantized in their own bounds.
void encodeStems(TuftMesh& m, const std::vector<StemVertex>& stems)
{
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const StemVertex& v : stems) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    const growth::VertexBox box = growth::boxOf(lo, hi);
    m.vertexBox = {box.origin, box.extent};
    m.vertices.resize(stems.size());
    for (size_t i = 0; i < stems.size(); ++i) {
        engine::TreeVertex& v = m.vertices[i];
        growth::encodePosition(stems[i].position, box, v.position);
        v.position[3] = 0;
        growth::encodeNormal(stems[i].normal, v.normal);
        growth::encodeUv(stems[i].uv, v.uv);
    }
}

TuftMesh shrubTuft(const scene::UnderstoryLayer& l, growth::Pcg32& rng, float height)
{
    TuftMesh m;
    std::vector<StemVertex> stems;
    const float radius = 0.5f * float(l.width);
    for (int s = 0; s < kShrubStems; ++s) {
        float around = 2.0f * kPi * (float(s) + rng.uniform(-0.3f, 0.3f)) / float(kShrubStems);
        float lean = rng.uniform(0.25f, 0.6f);
        glm::vec3 dir(std::sin(lean) * std::cos(around), std::cos(lean), std::sin(lean) * std::sin(around));
        glm::vec3 base = 0.15f * radius * glm::vec3(std::cos(around), 0, std::sin(around));
        addStem(m, stems, base, base + dir * (height * rng.uniform(0.5f, 0.7f)), 0.012f * height + 0.004f);
    }
    encodeStems(m, stems);
    std::vector<growth::Leaf> cards;
    // Leaves in a dome: near its surface, denser at the top, the inner ones darker (self-shadowed).
    const glm::vec3 centre(0, 0.5f * height, 0), half(radius, 0.5f * height, radius);
    for (int i = 0; i < kShrubLeaves; ++i) {
        glm::vec3 d(rng.uniform(-1.0f, 1.0f), rng.uniform(-0.4f, 1.0f), rng.uniform(-1.0f, 1.0f));
        if (glm::length(d) < 1e-3f)
            d = glm::vec3(0, 1, 0);
        d = glm::normalize(d);
        float depth = rng.uniform(0.65f, 1.0f);
        glm::vec3 stalk = glm::normalize(d + glm::vec3(rng.uniform(-0.5f, 0.5f), 0.6f, rng.uniform(-0.5f, 0.5f)));
        growth::Leaf c{};
        c.size = 0.11f * height + 0.02f;
        c.position = centre + d * half * depth - stalk * (0.3f * c.size);
        c.orientation = cardOrientation(stalk, d);
        c.color = packColor(tint(l, rng, 0.55f + 0.45f * depth));
        cards.push_back(c);
        addCardBounds(m, c, stalk, 0.38f);
    }
    packCards(m, cards);
    return m;
}

} // namespace

TuftMesh makeTuftMesh(const scene::UnderstoryLayer& layer, uint64_t seed)
{
    growth::Pcg32 rng(seed);
    const float height = float(0.5 * (layer.height[0] + layer.height[1]));
    // Bounds start at the base (the origin), which every tuft stands on.
    TuftMesh m = layer.kind == scene::CoverKind::Grass ? grassTuft(layer, rng, height) : shrubTuft(layer, rng, height);
    m.height = height;
    // From the ground up: cards dipping below it are hidden by it, and the impostor stands on it.
    m.boundsMin.y = 0;
    return m;
}

} // namespace sylva
