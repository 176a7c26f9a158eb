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

// cos/sin of k * 2 pi / sides for every side count, and u = k / sides as a half float, computed once.
struct RingTable {
    std::array<std::array<glm::vec2, kMaxSides + 1>, kMaxSides + 1> dirs;
    std::array<std::array<uint16_t, kMaxSides + 1>, kMaxSides + 1> u;
    RingTable()
    {
        for (int sides = 3; sides <= kMaxSides; ++sides)
            for (int k = 0; k <= sides; ++k) {
                float a = 2.0f * kPi * float(k % sides) / float(sides);
                dirs[size_t(sides)][size_t(k)] = {std::cos(a), std::sin(a)};
                u[size_t(sides)][size_t(k)] = toHalf(float(k) / float(sides));
            }
    }
};

const RingTable& ringTable()
{
    static const RingTable table;
    return table;
}


// Root flare and branch collars (docs/growth_model.md, "Pipe model, flare and collars").
constexpr float kFlareHeightRadii = 4.0f; // the flare rises 4 base radii, within [0.5, 1] m
constexpr float kFlareMinHeight = 0.5f;
constexpr float kFlareMaxHeight = 1.0f;
constexpr float kFlareValley = 0.2f;      // the flare between two buttresses, relative to on one
constexpr int kFlareSides = 24;           // a flared trunk gets at least this many sides
constexpr float kFlareStops[] = {0.06f, 0.15f, 0.28f, 0.45f, 0.7f, 1.0f}; // extra rings, fractions of its height
constexpr float kCollar = 0.3f;           // a collar swells a branch's base by 30% ...
constexpr float kCollarExit = 1.1f;       // ... up to where it leaves its parent's bark (parent radii) ...
constexpr float kCollarLength = 2.5f;     // ... fading over this many of its own base radii beyond
constexpr float kCollarMinRadius = 0.02f; // thinner branches get none (too small to see, rings to pay)
constexpr float kMinStopGap = 0.04f;      // rings closer than this (in internode fractions) merge
constexpr int kMaxStops = 16;             // rings per internode at most

// The swellings of one branch's tube: the main trunk's flare, a branch's collar.
struct TubeShape {
    float flare = 0;        // extra radius at the foot on a buttress, relative
    float flareHeight = 0;  // metres of arc it rises
    float lobes = 0;        // buttresses around the trunk
    float phase = 0;        // their azimuth, radians
    float collar = 0;       // extra radius at the base, relative
    float collarExit = 0;   // arc where the collar starts to fade ...
    float collarEnd = 0;    // ... and where it is gone
    float stops[8] = {};    // arcs that get a ring of their own
    int stopCount = 0;
};

TubeShape tubeShape(const Skeleton& sk, const Branch& br)
{
    TubeShape t;
    const Node* n = sk.begin(br);
    const float r0 = n[0].radius;
    if (br.parent < 0 && br.trunk && sk.flare > 0) {
        t.flare = sk.flare;
        t.flareHeight = std::clamp(kFlareHeightRadii * r0, kFlareMinHeight, kFlareMaxHeight);
        t.lobes = float(4 + int(br.seed % 3));
        t.phase = float((br.seed >> 8) % 1024u) * (2.0f * kPi / 1024.0f);
        for (float f : kFlareStops)
            t.stops[t.stopCount++] = f * t.flareHeight;
    } else if (br.parent >= 0 && size_t(br.parent) < sk.branches.size() && r0 >= kCollarMinRadius) {
        const Branch& pb = sk.branches[size_t(br.parent)];
        const float pr = sk.nodes[pb.firstNode + std::min<uint32_t>(br.attachNode, pb.nodeCount - 1u)].radius;
        t.collar = std::clamp(pr / r0 - 1.0f, 0.0f, kCollar); // no collar where a fork splits evenly
        if (t.collar > 0) {
            t.collarExit = kCollarExit * pr;
            t.collarEnd = t.collarExit + kCollarLength * r0;
            t.stops[t.stopCount++] = t.collarExit;
            t.stops[t.stopCount++] = t.collarEnd;
        }
    }
    return t;
}

// The ring positions of internode j, as fractions u in [0, 1) of it, ascending: its `sub` even
// subdivisions and the shape's stops that fall inside. Returns how many.
int internodeStops(const Node* n, uint32_t j, int sub, const TubeShape& shape, float* u)
{
    int count = 0;
    for (int k = 0; k < sub; ++k)
        u[count++] = float(k) / float(sub);
    if (shape.stopCount == 0)
        return count;
    const float a = n[j].arc, len = n[j + 1].arc - n[j].arc;
    for (int i = 0; i < shape.stopCount && count < kMaxStops && len > 0; ++i) {
        float f = (shape.stops[i] - a) / len;
        if (f > kMinStopGap && f < 1.0f - kMinStopGap)
            u[count++] = f;
    }
    std::sort(u, u + count);
    int kept = 1;
    for (int i = 1; i < count; ++i)
        if (u[i] - u[kept - 1] >= kMinStopGap)
            u[kept++] = u[i];
    return kept;
}

// Radius factor of the flare at height h above the foot (1 + f(h) * lobe) and its slope, for
// the side whose ring direction has angle theta.
struct Swell {
    float factor;
    float slope; // d factor / d arc
};

Swell swellAt(const TubeShape& s, float arc, float theta)
{
    Swell w{1.0f, 0.0f};
    if (s.flare > 0 && arc < s.flareHeight) {
        float x = 1.0f - arc / s.flareHeight;
        float c = 0.5f + 0.5f * std::cos(s.lobes * theta + s.phase);
        float lobe = kFlareValley + (1.0f - kFlareValley) * c * c;
        w.factor += s.flare * x * x * lobe;
        w.slope = -2.0f * s.flare * x * lobe / s.flareHeight;
    }
    if (s.collar > 0 && arc < s.collarEnd) {
        float x = arc <= s.collarExit ? 1.0f : 1.0f - (arc - s.collarExit) / (s.collarEnd - s.collarExit);
        w.factor *= 1.0f + s.collar * x * x;
    }
    return w;
}


} // namespace

void BarkMesher::mesh(const Skeleton& skeleton, const BarkMeshOptions& options, BarkMesh& out)
{
    assert(options.minSides >= 3 && options.minSides <= options.maxSides && options.maxSides <= kMaxSides);
    const size_t branchCount = skeleton.branches.size();
    layout_.resize(branchCount);
    tangents_.resize(skeleton.nodes.size());
    subdivisions_.resize(skeleton.nodes.size());

    // Pass 1: counts. Tangents at the nodes average the adjacent internodes.
    uint32_t vertexCount = 0, tubeCount = 0;
    for (size_t b = 0; b < branchCount; ++b) {
        const Branch& br = skeleton.branches[b];
        BranchLayout& lay = layout_[b];
        lay.firstVertex = vertexCount;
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
        const TubeShape shape = tubeShape(skeleton, br);
        uint32_t rings = 1;
        float stops[kMaxStops];
        for (uint32_t j = 0; j < last; ++j) {
            float turn = std::acos(std::clamp(glm::dot(t[j], t[j + 1]), -1.0f, 1.0f));
            int s = 1 + std::min(options.maxSubdivisions - 1, int(turn / options.maxTurn));
            sub[j] = uint8_t(s);
            rings += uint32_t(internodeStops(n, j, s, shape, stops));
        }
        int sides = int(std::ceil(2.0f * kPi * n[0].radius / options.sideLength));
        sides = std::clamp(sides, options.minSides, options.maxSides);
        if (shape.flare > 0) // buttresses need sides enough to be round
            sides = std::max(sides, std::min(kFlareSides, kMaxSides));
        lay.sides = uint16_t(sides);
        lay.rings = uint16_t(rings);
        vertexCount += rings * uint32_t(sides + 1) + 1u;
        tubeCount++;
    }

    out.vertices.resize(vertexCount);
    positions_.resize(vertexCount);
    out.tubes.resize(tubeCount);
    BarkTube* tube = out.tubes.data();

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
        const uint16_t* us = table.u[size_t(sides)].data();
        const float vScale = 1.0f / (2.0f * kPi * std::max(n[0].radius, 1e-4f));
        BarkVertex* v = out.vertices.data() + lay.firstVertex;
        glm::vec3* pos = positions_.data() + lay.firstVertex;
        glm::vec3 frame = transport(n[0].normal, t[0]);

        const TubeShape shape = tubeShape(skeleton, br);
        const bool shaped = shape.flare > 0 || shape.collar > 0;
        auto emitRing = [&](glm::vec3 centre, glm::vec3 tangent, float radius, float arc) {
            frame = transport(frame, tangent);
            glm::vec3 binormal = glm::cross(tangent, frame);
            const uint16_t vc = toHalf(arc * vScale);
            for (int k = 0; k <= sides; ++k) {
                glm::vec3 d = dirs[k].x * frame + dirs[k].y * binormal;
                glm::vec3 normal = d;
                float r = radius;
                if (shaped) {
                    Swell w = swellAt(shape, arc, 2.0f * kPi * float(k) / float(sides));
                    r *= w.factor;
                    normal = glm::normalize(d - (radius * w.slope) * tangent); // a widening foot faces up
                }
                *pos++ = centre + r * d;
                v->position[3] = 0;
                encodeNormal(normal, v->normal);
                v->uv[0] = us[k];
                v->uv[1] = vc;
                ++v;
            }
        };

        const uint32_t last = br.nodeCount - 1u;
        float stops[kMaxStops];
        for (uint32_t j = 0; j < last; ++j) {
            const int s = internodeStops(n, j, sub[j], shape, stops);
            emitRing(n[j].position, t[j], n[j].radius, n[j].arc);
            if (s > 1) {
                // Extra rings on the cubic Hermite curve through the internode's end points.
                glm::vec3 p0 = n[j].position, p1 = n[j + 1].position;
                float len = glm::length(p1 - p0);
                glm::vec3 m0 = t[j] * len, m1 = t[j + 1] * len;
                for (int k = 1; k < s; ++k) {
                    float u = stops[k];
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
        *pos = n[last].position + t[last] * (2.0f * tipRadius);
        v->position[3] = 0;
        encodeNormal(t[last], v->normal);
        encodeUv({0.5f, (n[last].arc + 2.0f * tipRadius) * vScale}, v->uv);

        *tube++ = {lay.firstVertex, lay.sides, lay.rings};
    }

    // Pass 3: the positions, quantized in their exact bounds.
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : positions_) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    out.box = boxOf(lo, hi);
    const Quantizer quantizer(out.box);
    for (size_t i = 0; i < positions_.size(); ++i)
        quantizer.encode(positions_[i], out.vertices[i].position);
}

VertexBox unionBox(const VertexBox& a, const VertexBox& b)
{
    if (a.extent == glm::vec3(0))
        return b;
    if (b.extent == glm::vec3(0))
        return a;
    return boxOf(glm::min(a.origin, b.origin), glm::max(a.origin + a.extent, b.origin + b.extent));
}

namespace {

// Positions quantized in `from` quantized again in `to`.
void requantize(std::span<BarkVertex> vertices, const VertexBox& from, const VertexBox& to)
{
    if (from == to)
        return;
    for (BarkVertex& v : vertices)
        encodePosition(decodePosition(v.position, from), to, v.position);
}

} // namespace

void reboxBark(BarkMesh& mesh, const VertexBox& box)
{
    requantize(mesh.vertices, mesh.box, box);
    mesh.box = box;
}

void appendBark(BarkMesh& to, const BarkMesh& from)
{
    const uint32_t base = uint32_t(to.vertices.size());
    to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
    requantize(std::span(to.vertices).subspan(base), from.box, to.box);
    for (BarkTube t : from.tubes) {
        t.firstVertex += base;
        to.tubes.push_back(t);
    }
}

size_t triangleCount(std::span<const BarkTube> tubes)
{
    size_t n = 0;
    for (const BarkTube& t : tubes)
        n += t.triangleCount();
    return n;
}

size_t BarkMesh::triangleCount() const { return growth::triangleCount(tubes); }

void writeBarkIndices(std::span<const BarkTube> tubes, uint32_t* idx)
{
    for (const BarkTube& t : tubes) {
        const uint32_t sides = t.sides, stride = sides + 1u;
        uint32_t base = t.firstVertex;
        for (uint32_t r = 0; r + 1 < t.rings; ++r, base += stride)
            for (uint32_t k = 0; k < sides; ++k) {
                uint32_t a = base + k, c = a + stride;
                idx[0] = a;
                idx[1] = a + 1;
                idx[2] = c;
                idx[3] = a + 1;
                idx[4] = c + 1;
                idx[5] = c;
                idx += 6;
            }
        const uint32_t tip = base + stride;
        for (uint32_t k = 0; k < sides; ++k) {
            idx[0] = base + k;
            idx[1] = base + k + 1;
            idx[2] = tip;
            idx += 3;
        }
    }
}

void barkIndices(const BarkMesh& mesh, std::vector<uint32_t>& out)
{
    out.resize(mesh.indexCount());
    writeBarkIndices(mesh.tubes, out.data());
}

std::vector<uint32_t> barkIndices(const BarkMesh& mesh)
{
    std::vector<uint32_t> out;
    barkIndices(mesh, out);
    return out;
}

} // namespace growth
