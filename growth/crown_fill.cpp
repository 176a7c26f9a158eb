#include "crown_fill.h"

#include "coverage_raster.h"
#include "frame_math.h"
#include "tree_builder.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace growth {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr int kFrustumSides = 64;
// The procedural blade as leaf_blade.glsl draws it: the blade spans the card from 0.12 to 0.97 of its
// height with half-width 2.18 s (1 - s)(1 - 0.73 s) at fraction s; the stalk below it is a strip of
// about 0.015 half-width.
constexpr float kBladeBase = 0.12f;
constexpr float kBladeTip = 0.97f;
constexpr float kStalkHalfWidth = 0.015f;
constexpr int kBladeStations = 8;
constexpr size_t kDrawnStations = 16;

// An orthographic view from an azimuth: the eye on (sin a, 0, cos a), looking at the tree; 2D
// coordinates are metres to the right and up.
struct View {
    glm::vec3 right;
    glm::vec3 toEye;
    glm::vec2 project(glm::vec3 p) const { return {glm::dot(p, right), p.y}; }
};

View viewAt(float azimuthDegrees)
{
    float a = azimuthDegrees * kPi / 180.0f;
    return {{std::cos(a), 0, -std::sin(a)}, {std::sin(a), 0, std::cos(a)}};
}

glm::vec3 rotate(glm::vec4 q, glm::vec3 v)
{
    glm::vec3 u(q.x, q.y, q.z);
    glm::vec3 t = 2.0f * glm::cross(u, v);
    return v + q.w * t + glm::cross(u, t);
}

// The blade's outline in card units: half-widths at fractions t of the card's height, stalk first.
struct BladeProfile {
    std::vector<glm::vec2> stations; // (t, half-width)
};

BladeProfile bladeProfile(std::span<const float> drawn)
{
    BladeProfile b;
    auto at = [](float s) { return kBladeBase + (kBladeTip - kBladeBase) * s; };
    if (drawn.size() == kDrawnStations) {
        b.stations.push_back({at(0), 0});
        for (size_t i = 0; i < kDrawnStations; ++i)
            b.stations.push_back({at((float(i) + 0.5f) / float(kDrawnStations)), drawn[i]});
        b.stations.push_back({at(1), 0});
    } else {
        for (int i = 0; i <= kBladeStations; ++i) {
            float s = float(i) / float(kBladeStations);
            b.stations.push_back({at(s), 2.18f * s * (1 - s) * (1 - 0.73f * s)});
        }
    }
    return b;
}

// A leaf as the renderer's default (axis) mode draws it: the card turns about its stalk toward the eye.
void drawLeaf(CoverageRaster& r, const View& view, const Leaf& leaf, const BladeProfile& blade)
{
    glm::vec3 stalk = rotate(leaf.orientation, {0, 1, 0});
    glm::vec3 side = glm::cross(stalk, view.toEye);
    if (glm::dot(side, side) < 1e-8f)
        side = glm::cross(stalk, rotate(leaf.orientation, {0, 0, 1}));
    side = glm::normalize(side);
    glm::vec2 o = view.project(leaf.position);
    glm::vec2 y = view.project(stalk * leaf.size);
    glm::vec2 x = view.project(side * leaf.size);
    auto card = [&](float across, float up) { return o + across * x + up * y; };
    r.fillTriangle(card(-kStalkHalfWidth, 0), card(kStalkHalfWidth, 0), card(kStalkHalfWidth, kBladeBase));
    r.fillTriangle(card(-kStalkHalfWidth, 0), card(kStalkHalfWidth, kBladeBase), card(-kStalkHalfWidth, kBladeBase));
    for (size_t i = 0; i + 1 < blade.stations.size(); ++i) {
        glm::vec2 s0 = blade.stations[i], s1 = blade.stations[i + 1];
        r.fillTriangle(card(-s0.y, s0.x), card(s0.y, s0.x), card(s1.y, s1.x));
        r.fillTriangle(card(-s0.y, s0.x), card(s1.y, s1.x), card(-s1.y, s1.x));
    }
}

// A frustum's projection: the union of its faces' (caps and side quads).
void drawFrustum(CoverageRaster& r, const View& view, const Volume& v)
{
    glm::vec3 e1 = detail::perpendicular(v.axis);
    glm::vec3 e2 = glm::cross(v.axis, e1);
    glm::vec2 cb = view.project(v.cb), ct = view.project(v.ct);
    glm::vec2 pb0{}, pt0{};
    for (int i = 0; i <= kFrustumSides; ++i) {
        float a = 2.0f * kPi * float(i % kFrustumSides) / float(kFrustumSides);
        glm::vec3 dir = std::cos(a) * e1 + std::sin(a) * e2;
        glm::vec2 pb = view.project(v.cb + 0.5f * v.wb * dir);
        glm::vec2 pt = view.project(v.ct + 0.5f * v.wt * dir);
        if (i > 0) {
            r.fillTriangle(cb, pb0, pb);
            r.fillTriangle(ct, pt0, pt);
            r.fillTriangle(pb0, pb, pt);
            r.fillTriangle(pb0, pt, pt0);
        }
        pb0 = pb;
        pt0 = pt;
    }
}

struct Bounds {
    glm::vec2 min{INFINITY};
    glm::vec2 max{-INFINITY};
    void add(glm::vec2 p)
    {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
};

Bounds boundsOf(const FillGeometry& g, const View& view)
{
    Bounds b;
    for (const glm::vec3& p : g.barkPositions)
        b.add(view.project(p));
    for (const Leaf& l : g.leaves) {
        glm::vec2 p = view.project(l.position);
        b.add(p - l.size);
        b.add(p + l.size);
    }
    for (const Volume& v : g.volumes) {
        float r = 0.5f * std::max(v.wb, v.wt);
        for (glm::vec3 c : {v.cb, v.ct}) {
            b.add(view.project(c) - r);
            b.add(view.project(c) + r);
        }
    }
    return b;
}

VolumeFill measureVolume(const CoverageRaster& silhouette, const View& view, const Volume& part, float slice, float pixel,
                         glm::vec2 min, glm::vec2 max)
{
    CoverageRaster outline(min, max, pixel);
    drawFrustum(outline, view, part);
    // Slices along the projected axis: a pixel's axial distance is its projection onto the axis' image,
    // in the axis' own metres. round(h / slice) equal slices, at least one.
    glm::vec2 base = view.project(part.cb);
    glm::vec2 axis2 = view.project(part.axis);
    float axisScale = std::max(glm::dot(axis2, axis2), 1e-4f);
    int slices = std::max(1, int(std::lround(part.height / slice)));
    std::vector<size_t> inSlice(size_t(slices), 0), coveredInSlice(size_t(slices), 0);
    size_t total = 0, covered = 0;
    for (int y = 0; y < outline.height(); ++y)
        for (int x = 0; x < outline.width(); ++x) {
            if (!outline.covered(x, y))
                continue;
            float along = glm::dot(outline.center(x, y) - base, axis2) / axisScale;
            int k = std::clamp(int(std::floor(along / part.height * float(slices))), 0, slices - 1);
            bool hit = silhouette.covered(x, y);
            inSlice[size_t(k)]++;
            coveredInSlice[size_t(k)] += hit;
            total++;
            covered += hit;
        }
    VolumeFill f;
    f.slices = slices;
    f.fill = total > 0 ? double(covered) / double(total) : 1.0;
    f.minSlice = 1.0;
    for (int k = 0; k < slices; ++k) {
        if (inSlice[size_t(k)] == 0)
            continue;
        double share = double(coveredInSlice[size_t(k)]) / double(inSlice[size_t(k)]);
        if (share < f.minSlice) {
            f.minSlice = share;
            f.minSliceIndex = k;
        }
    }
    return f;
}

ViewFill measureView(const FillGeometry& g, const FillOptions& options, float azimuth, float& pixel)
{
    View view = viewAt(azimuth);
    Bounds b = boundsOf(g, view);
    if (!(b.min.x <= b.max.x))
        b = {{0, 0}, {0, 0}};
    float extent = std::max(b.max.x - b.min.x, b.max.y - b.min.y);
    pixel = std::max(options.pixel, extent / float(std::max(options.maxPixels, 1)));
    glm::vec2 min = b.min - pixel, max = b.max + pixel;

    CoverageRaster silhouette(min, max, pixel);
    for (size_t i = 0; i + 2 < g.barkIndices.size(); i += 3)
        silhouette.fillTriangle(view.project(g.barkPositions[g.barkIndices[i]]),
                                view.project(g.barkPositions[g.barkIndices[i + 1]]),
                                view.project(g.barkPositions[g.barkIndices[i + 2]]));
    BladeProfile blade = bladeProfile(g.leafBlade);
    for (const Leaf& leaf : g.leaves)
        drawLeaf(silhouette, view, leaf, blade);

    ViewFill vf;
    vf.azimuth = azimuth;
    CoverageRaster outlines(min, max, pixel);
    for (const Volume& v : g.volumes) {
        drawFrustum(outlines, view, v);
        vf.volumes.push_back(measureVolume(silhouette, view, measuredPart(v), options.slice, pixel, min, max));
    }
    size_t outside = 0;
    for (int y = 0; y < silhouette.height(); ++y)
        for (int x = 0; x < silhouette.width(); ++x)
            if (silhouette.covered(x, y)) {
                vf.silhouettePixels++;
                outside += !outlines.covered(x, y);
            }
    vf.spill = vf.silhouettePixels > 0 ? double(outside) / double(vf.silhouettePixels) : 0.0;
    return vf;
}

} // namespace

Volume measuredPart(const Volume& v)
{
    bool startsTrunk = v.parent < 0 || v.kind == VolumeKind::Independent;
    float s = startsTrunk ? std::clamp(v.params.crownStart, 0.0f, 0.99f) : 0.0f;
    if (s <= 0)
        return v;
    Volume part = v;
    part.cb = v.cb + v.axis * (s * v.height);
    part.wb = 2.0f * radiusAt(v, s);
    part.height = v.height * (1 - s);
    return part;
}

CrownFill measureCrownFill(const FillGeometry& g, const FillOptions& options)
{
    CrownFill out;
    out.mean.assign(g.volumes.size(), VolumeFill{0, 1, 0, 0});
    for (float azimuth : options.azimuths) {
        float pixel = options.pixel;
        out.views.push_back(measureView(g, options, azimuth, pixel));
        out.pixel = std::max(out.pixel, pixel);
        const ViewFill& vf = out.views.back();
        out.spill += vf.spill;
        for (size_t i = 0; i < vf.volumes.size(); ++i) {
            out.mean[i].fill += vf.volumes[i].fill;
            out.mean[i].slices = vf.volumes[i].slices;
            if (vf.volumes[i].minSlice < out.mean[i].minSlice) {
                out.mean[i].minSlice = vf.volumes[i].minSlice;
                out.mean[i].minSliceIndex = vf.volumes[i].minSliceIndex;
            }
        }
    }
    double n = double(std::max<size_t>(options.azimuths.size(), 1));
    out.spill /= n;
    for (VolumeFill& f : out.mean)
        f.fill /= n;
    return out;
}

FillGeometry fillGeometryOf(const TreeResult& result, const TreeSpec& grownSpec)
{
    std::vector<glm::vec3> positions(result.bark.vertices.size());
    for (size_t i = 0; i < positions.size(); ++i)
        positions[i] = result.bark.position(i);
    std::vector<Leaf> leaves(result.leaves.size());
    for (size_t i = 0; i < leaves.size(); ++i)
        leaves[i] = unpackLeaf(result.leaves[i], result.leafBox);
    return {std::move(positions), barkIndices(result.bark), std::move(leaves), result.leafBlade, grownSpec.volumes};
}

} // namespace growth
