#include "bark_mesher.h"

#include "frame_math.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace growth {

using detail::perpendicular;
using detail::transport;

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kMaxSides = 32;

// cos/sin of k * 2 pi / sides for every side count, computed once.
struct RingTable {
    std::array<std::array<glm::vec2, kMaxSides + 1>, kMaxSides + 1> dirs;
    RingTable()
    {
        for (int sides = 3; sides <= kMaxSides; ++sides)
            for (int k = 0; k <= sides; ++k) {
                float a = 2.0f * kPi * float(k % sides) / float(sides);
                dirs[size_t(sides)][size_t(k)] = {std::cos(a), std::sin(a)};
            }
    }
};

const RingTable& ringTable()
{
    static const RingTable table;
    return table;
}

int8_t snorm8(float x) { return int8_t(std::lround(std::clamp(x, -1.0f, 1.0f) * 127.0f)); }


} // namespace

void BarkMesher::mesh(const Skeleton& skeleton, const BarkMeshOptions& options, BarkMesh& out)
{
    assert(options.minSides >= 3 && options.minSides <= options.maxSides && options.maxSides <= kMaxSides);
    const size_t branchCount = skeleton.branches.size();
    layout_.resize(branchCount);
    tangents_.resize(skeleton.nodes.size());
    subdivisions_.resize(skeleton.nodes.size());

    // Pass 1: counts. Tangents at the nodes average the adjacent internodes.
    uint32_t vertexCount = 0, indexCount = 0;
    for (size_t b = 0; b < branchCount; ++b) {
        const Branch& br = skeleton.branches[b];
        BranchLayout& lay = layout_[b];
        lay.firstVertex = vertexCount;
        lay.firstIndex = indexCount;
        lay.sides = 0;
        lay.rings = 0;
        if (br.nodeCount < 2)
            continue;
        const Node* n = skeleton.begin(br);
        glm::vec3* t = tangents_.data() + br.firstNode;
        uint8_t* sub = subdivisions_.data() + br.firstNode;
        const uint32_t last = br.nodeCount - 1u;
        glm::vec3 prev = glm::normalize(n[1].position - n[0].position);
        t[0] = prev;
        for (uint32_t j = 1; j < last; ++j) {
            glm::vec3 d = glm::normalize(n[j + 1].position - n[j].position);
            glm::vec3 sum = prev + d;
            float len = glm::length(sum);
            t[j] = len > 1e-6f ? sum / len : d;
            prev = d;
        }
        t[last] = prev;
        uint32_t rings = 1;
        for (uint32_t j = 0; j < last; ++j) {
            float turn = std::acos(std::clamp(glm::dot(t[j], t[j + 1]), -1.0f, 1.0f));
            int s = 1 + std::min(options.maxSubdivisions - 1, int(turn / options.maxTurn));
            sub[j] = uint8_t(s);
            rings += uint32_t(s);
        }
        int sides = int(std::ceil(2.0f * kPi * n[0].radius / options.sideLength));
        sides = std::clamp(sides, options.minSides, options.maxSides);
        lay.sides = uint16_t(sides);
        lay.rings = uint16_t(rings);
        vertexCount += rings * uint32_t(sides + 1) + 1u;
        indexCount += (rings - 1u) * uint32_t(sides) * 6u + uint32_t(sides) * 3u;
    }

    out.vertices.resize(vertexCount);
    out.indices.resize(indexCount);

    // Pass 2: fill each branch's slice.
    const RingTable& table = ringTable();
    for (size_t b = 0; b < branchCount; ++b) {
        const Branch& br = skeleton.branches[b];
        const BranchLayout& lay = layout_[b];
        if (lay.rings == 0)
            continue;
        const Node* n = skeleton.begin(br);
        const glm::vec3* t = tangents_.data() + br.firstNode;
        const uint8_t* sub = subdivisions_.data() + br.firstNode;
        const int sides = lay.sides;
        const glm::vec2* dirs = table.dirs[size_t(sides)].data();
        const float vScale = 1.0f / (2.0f * kPi * std::max(n[0].radius, 1e-4f));
        BarkVertex* v = out.vertices.data() + lay.firstVertex;
        glm::vec3 frame = transport(n[0].normal, t[0]);

        auto emitRing = [&](glm::vec3 centre, glm::vec3 tangent, float radius, float arc) {
            frame = transport(frame, tangent);
            glm::vec3 binormal = glm::cross(tangent, frame);
            float vc = arc * vScale;
            for (int k = 0; k <= sides; ++k) {
                glm::vec3 d = dirs[k].x * frame + dirs[k].y * binormal;
                v->position = centre + radius * d;
                v->normal[0] = snorm8(d.x);
                v->normal[1] = snorm8(d.y);
                v->normal[2] = snorm8(d.z);
                v->normal[3] = 0;
                v->uv = {float(k) / float(sides), vc};
                ++v;
            }
        };

        const uint32_t last = br.nodeCount - 1u;
        for (uint32_t j = 0; j < last; ++j) {
            const int s = sub[j];
            emitRing(n[j].position, t[j], n[j].radius, n[j].arc);
            if (s > 1) {
                // Extra rings on the cubic Hermite curve through the internode's end points.
                glm::vec3 p0 = n[j].position, p1 = n[j + 1].position;
                float len = glm::length(p1 - p0);
                glm::vec3 m0 = t[j] * len, m1 = t[j + 1] * len;
                for (int k = 1; k < s; ++k) {
                    float u = float(k) / float(s);
                    float u2 = u * u, u3 = u2 * u;
                    glm::vec3 p = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 +
                                  (u3 - u2) * m1;
                    glm::vec3 d = (6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 +
                                  (3 * u2 - 2 * u) * m1;
                    float dl = glm::length(d);
                    glm::vec3 tangent = dl > 1e-6f ? d / dl : t[j];
                    float r = n[j].radius + (n[j + 1].radius - n[j].radius) * u;
                    float arc = n[j].arc + (n[j + 1].arc - n[j].arc) * u;
                    emitRing(p, tangent, r, arc);
                }
            }
        }
        emitRing(n[last].position, t[last], n[last].radius, n[last].arc);

        // The tip: one vertex ahead of the last ring closes the tube without degenerate triangles.
        float tipRadius = std::max(n[last].radius, 1e-4f);
        v->position = n[last].position + t[last] * (2.0f * tipRadius);
        v->normal[0] = snorm8(t[last].x);
        v->normal[1] = snorm8(t[last].y);
        v->normal[2] = snorm8(t[last].z);
        v->normal[3] = 0;
        v->uv = {0.5f, (n[last].arc + 2.0f * tipRadius) * vScale};

        uint32_t* idx = out.indices.data() + lay.firstIndex;
        const uint32_t stride = uint32_t(sides) + 1u;
        uint32_t base = lay.firstVertex;
        for (uint32_t r = 0; r + 1 < lay.rings; ++r, base += stride)
            for (uint32_t k = 0; k < uint32_t(sides); ++k) {
                uint32_t a = base + k, c = a + stride;
                idx[0] = a;
                idx[1] = a + 1;
                idx[2] = c;
                idx[3] = a + 1;
                idx[4] = c + 1;
                idx[5] = c;
                idx += 6;
            }
        const uint32_t tip = lay.firstVertex + uint32_t(lay.rings) * stride;
        for (uint32_t k = 0; k < uint32_t(sides); ++k) {
            idx[0] = base + k;
            idx[1] = base + k + 1;
            idx[2] = tip;
            idx += 3;
        }
    }
}

} // namespace growth
