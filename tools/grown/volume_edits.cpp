#include "grown/volume_edits.h"

#include "growth/scene/expand.h"

#include <cmath>

namespace sylva {

namespace {

scene::Vec3 add(scene::Vec3 a, scene::Vec3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
scene::Vec3 sub(scene::Vec3 a, scene::Vec3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
scene::Vec3 scale(scene::Vec3 a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
scene::Vec3 mid(scene::Vec3 a, scene::Vec3 b) { return scale(add(a, b), 0.5); }
double length(scene::Vec3 a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

} // namespace

std::optional<scene::Tree> documentTree(const scene::Scene& scene, uint32_t id)
{
    scene::UniqueTreeResult r = scene::uniqueTree(scene, id);
    return r.tree;
}

scene::Frustum frustumOf(const scene::Volume& v)
{
    if (const scene::Frustum* f = std::get_if<scene::Frustum>(&v.shape))
        return *f;
    // The drawn form: the internal volume is what the window shows and edits (two_line.h); midpoints
    // and line lengths are close enough for handles.
    const scene::Lines& l = std::get<scene::Lines>(v.shape);
    return {mid(l.bottom[0], l.bottom[1]), mid(l.top[0], l.top[1]), length(sub(l.bottom[1], l.bottom[0])),
            length(sub(l.top[1], l.top[0]))};
}

scene::Command reshapeVolume(uint32_t tree, int index, const scene::Volume& v, double wb, double wt,
                             const scene::Vec3& ct)
{
    scene::SetVolume c{tree, index, v.shape};
    if (scene::Frustum* f = std::get_if<scene::Frustum>(&c.shape)) {
        f->wb = wb;
        f->wt = wt;
        f->ct = ct;
        return c;
    }
    // Drawn lines: scale each about its midpoint, and move the top line with the top centre.
    scene::Lines& l = std::get<scene::Lines>(c.shape);
    scene::Frustum old = frustumOf(v);
    auto rescale = [](std::array<scene::Vec3, 2>& line, double from, double to, scene::Vec3 centre) {
        double s = from > 1e-9 ? to / from : 1.0;
        const scene::Vec3 m = mid(line[0], line[1]);
        for (scene::Vec3& p : line)
            p = add(centre, scale(sub(p, m), s));
    };
    rescale(l.bottom, old.wb, wb, old.cb);
    rescale(l.top, old.wt, wt, ct);
    return c;
}

int stackTop(const scene::Tree& tree)
{
    int top = 0;
    for (bool found = true; found;) {
        found = false;
        for (size_t v = 0; v < tree.volumes.size(); ++v)
            if (tree.volumes[v].kind == scene::VolumeKind::Stacked && tree.volumes[v].parent == top) {
                top = int(v);
                found = true;
            }
    }
    return top;
}

scene::Command addStackedVolume(uint32_t tree, const scene::Tree& t, int top)
{
    const scene::Volume& below = t.volumes[size_t(top)];
    scene::Frustum f = frustumOf(below);
    double h = 0.6 * length(sub(f.ct, f.cb));
    scene::Volume v;
    v.kind = scene::VolumeKind::Stacked;
    v.parent = top;
    v.params = below.params;
    v.shape = scene::Frustum{f.ct, add(f.ct, {0, h, 0}), f.wt, 0.4 * f.wt};
    return scene::AddVolume{tree, v};
}

scene::Command addIndependentVolume(uint32_t tree, const scene::Tree& t, int host)
{
    const scene::Volume& base = t.volumes[size_t(host)];
    scene::Frustum f = frustumOf(base);
    scene::Vec3 attach = add(f.cb, scale(sub(f.ct, f.cb), 0.4));
    double h = 0.45 * length(sub(f.ct, f.cb));
    const double lean = 50.0 * 3.14159265358979 / 180.0;
    scene::Volume v;
    v.kind = scene::VolumeKind::Independent;
    v.parent = host;
    v.attach = attach;
    v.params = base.params;
    v.params.firstBuds = {5, 8};
    v.shape = scene::Frustum{attach, add(attach, {h * std::sin(lean), h * std::cos(lean), 0}), 0.3 * f.wb, 0.5 * f.wb};
    return scene::AddVolume{tree, v};
}

} // namespace sylva
