#include "bark_levels.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace growth {

namespace {

// A tube's level: which rings and columns it keeps (columns 0 to sides, the seam's duplicate last);
// `wider` is keptColumns' scratch, kept across tubes.
struct TubePlan {
    std::vector<uint32_t> rings, columns, wider;
};

// The tube's vertex positions, ring by ring (sides + 1 a ring), then the tip.
void decodeTube(const BarkMesh& mesh, const BarkTube& t, std::vector<glm::vec3>& p)
{
    p.resize(t.vertexCount());
    for (uint32_t i = 0; i < p.size(); ++i)
        p[i] = mesh.position(t.firstVertex + i);
}

// The ring's centre (the mean of its vertices, the seam's duplicate left out) and its largest radius.
void ringShape(const std::vector<glm::vec3>& p, uint32_t sides, uint32_t ring, glm::vec3& centre, float& radius)
{
    const glm::vec3* v = &p[size_t(ring) * (sides + 1u)];
    centre = glm::vec3(0);
    for (uint32_t k = 0; k < sides; ++k)
        centre += v[k];
    centre /= float(sides);
    radius = 0;
    for (uint32_t k = 0; k < sides; ++k)
        radius = std::max(radius, glm::length(v[k] - centre));
}

// The distance from p to the segment ab.
float distanceToSegment(glm::vec3 p, glm::vec3 a, glm::vec3 b)
{
    const glm::vec3 ab = b - a;
    const float l2 = glm::dot(ab, ab);
    const float t = l2 > 0 ? std::clamp(glm::dot(p - a, ab) / l2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + t * ab));
}

// The columns 0, k, 2k, ... and the seam's last one.
void columnsEvery(uint32_t k, uint32_t sides, std::vector<uint32_t>& out)
{
    out.clear();
    for (uint32_t c = 0; c < sides; c += k)
        out.push_back(c);
    out.push_back(sides);
}

// Whether every ring's dropped vertices lie within `error` of the chords between its kept ones (rings
// need not be circles: a flared base has lobes).
bool columnsKeep(const std::vector<glm::vec3>& p, const BarkTube& t, const std::vector<uint32_t>& columns, float error)
{
    const uint32_t stride = t.sides + 1u;
    for (uint32_t r = 0; r < t.rings; ++r) {
        const glm::vec3* v = &p[size_t(r) * stride];
        for (size_t c = 0; c + 1 < columns.size(); ++c)
            for (uint32_t j = columns[c] + 1; j < columns[c + 1]; ++j)
                if (distanceToSegment(v[j], v[columns[c]], v[columns[c + 1]]) > error)
                    return false;
    }
    return true;
}

// Every k-th column, the largest k that keeps three sides at least and every ring within `error`.
void keptColumns(const std::vector<glm::vec3>& p, const BarkTube& t, float error, std::vector<uint32_t>& out,
                 std::vector<uint32_t>& wider)
{
    columnsEvery(1, t.sides, out);
    for (uint32_t k = 2; (t.sides + k - 1) / k >= 3; ++k) {
        columnsEvery(k, t.sides, wider);
        if (!columnsKeep(p, t, wider, error))
            break;
        out.swap(wider);
    }
}

// Whether ring m lies within `error` of the straight surface between kept rings a and b: each kept
// column's vertex against the point between a's and b's at m's place along the axis.
bool ringDroppable(const std::vector<glm::vec3>& p, const std::vector<glm::vec3>& centres, uint32_t sides,
                   const std::vector<uint32_t>& columns, uint32_t a, uint32_t m, uint32_t b, float error)
{
    const glm::vec3 axis = centres[b] - centres[a];
    const float length2 = glm::dot(axis, axis);
    const float t = length2 > 0 ? std::clamp(glm::dot(centres[m] - centres[a], axis) / length2, 0.0f, 1.0f) : 0.5f;
    const uint32_t stride = sides + 1u;
    for (uint32_t c : columns) {
        const glm::vec3 at = glm::mix(p[a * stride + c], p[b * stride + c], t);
        if (glm::length(p[m * stride + c] - at) > error)
            return false;
    }
    return true;
}

// Rings kept greedily from the first: each span reaches as far as every ring inside it can be dropped.
void keptRings(const std::vector<glm::vec3>& p, const std::vector<glm::vec3>& centres, const BarkTube& t,
               const std::vector<uint32_t>& columns, float error, std::vector<uint32_t>& out)
{
    out.clear();
    out.push_back(0);
    uint32_t a = 0;
    while (a + 1 < t.rings) {
        uint32_t b = a + 1;
        while (b + 1 < t.rings) {
            bool ok = true;
            for (uint32_t m = a + 1; m <= b && ok; ++m)
                ok = ringDroppable(p, centres, t.sides, columns, a, m, b + 1, error);
            if (!ok)
                break;
            ++b;
        }
        out.push_back(b);
        a = b;
    }
}

// Plans a tube: false when it is left out.
bool planTube(const BarkMesh& mesh, const BarkTube& t, float error, std::vector<glm::vec3>& p,
              std::vector<glm::vec3>& centres, TubePlan& plan)
{
    decodeTube(mesh, t, p);
    centres.resize(t.rings);
    float thickest = 0;
    for (uint32_t r = 0; r < t.rings; ++r) {
        float radius;
        ringShape(p, t.sides, r, centres[r], radius);
        thickest = std::max(thickest, radius);
    }
    if (thickest <= error)
        return false;
    // Half the error to the sides, half to the rings: a vertex of a dropped ring in a dropped column
    // is then within the whole error.
    keptColumns(p, t, 0.5f * error, plan.columns, plan.wider);
    keptRings(p, centres, t, plan.columns, 0.5f * error, plan.rings);
    return true;
}

void writeTube(const BarkTube& t, const TubePlan& plan, std::vector<uint32_t>& out)
{
    const uint32_t stride = t.sides + 1u;
    for (size_t r = 0; r + 1 < plan.rings.size(); ++r) {
        const uint32_t lower = t.firstVertex + plan.rings[r] * stride, upper = t.firstVertex + plan.rings[r + 1] * stride;
        for (size_t c = 0; c + 1 < plan.columns.size(); ++c) {
            const uint32_t a = lower + plan.columns[c], a1 = lower + plan.columns[c + 1];
            const uint32_t u = upper + plan.columns[c], u1 = upper + plan.columns[c + 1];
            out.insert(out.end(), {a, a1, u, a1, u1, u});
        }
    }
    const uint32_t last = t.firstVertex + plan.rings.back() * stride, tip = t.firstVertex + t.rings * stride;
    for (size_t c = 0; c + 1 < plan.columns.size(); ++c)
        out.insert(out.end(), {last + plan.columns[c], last + plan.columns[c + 1], tip});
}

} // namespace

void barkLevelIndices(const BarkMesh& mesh, float relativeError, std::vector<uint32_t>& out)
{
    out.clear();
    const float error = relativeError * std::max(mesh.box.extent.x, std::max(mesh.box.extent.y, mesh.box.extent.z));
    std::vector<glm::vec3> p, centres;
    TubePlan plan;
    for (const BarkTube& t : mesh.tubes)
        if (planTube(mesh, t, error, p, centres, plan))
            writeTube(t, plan, out);
}

} // namespace growth
