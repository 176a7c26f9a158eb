// predict(), pick(), pickLasso(): predicted children after Weber and Penn (thesis Sec. 3.4, 4.5;
// docs/sketch-model.md, "Prediction").
#include "branch_axis.h"
#include "sketch_camera.h"
#include "sketch_edit.h"
#include "shape_ratio.h"

#include "growth/rng.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace sketch {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint64_t kPredictStream = 0x5ce7c4;
constexpr int kMinPredicted = 3;
constexpr double kDefaultLengthRatio = 0.5; // a parent with no children to learn from
constexpr double kDefaultDownAngle = 45;    // degrees
constexpr double kDefaultTrunkStart = 0.3;  // a childless trunk's lowest position
constexpr double kRotationFromTrunk = 140;  // degrees, non-trunk parents, with probability 0.8
constexpr double kRotationChance = 0.8;
constexpr double kMinLength = 1e-3;         // metres

glm::dvec3 perpTo(glm::dvec3 v, glm::dvec3 axis)
{
    glm::dvec3 p = v - glm::dot(v, axis) * axis;
    double l = glm::length(p);
    return l > 1e-12 ? p / l : glm::dvec3(0);
}

double angleBetween(glm::dvec3 a, glm::dvec3 b)
{
    return std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)) * 180.0 / kPi;
}

// One child of the parent as prediction sees it.
struct Sibling {
    int index;
    double t, length, down, azimuth; // azimuth: radians around the parent from its frame's normal
};

struct Parent {
    int index;
    bool trunk;
    Axis axis;
    std::vector<Sibling> existing, all; // all: existing and predicted so far
};

Sibling describe(const SketchTree& tree, const Parent& p, int index)
{
    const SketchBranch& b = tree.branches[size_t(index)];
    Axis axis = axisOf(b.shape->outline);
    Frame f = frameAt(p.axis, b.position);
    glm::dvec3 d = baseDirection(axis);
    glm::dvec3 r = perpTo(d, f.basis[0]);
    double azimuth = std::atan2(glm::dot(r, f.basis[2]), glm::dot(r, f.basis[1]));
    return {index, b.position, axis.length(), angleBetween(d, f.basis[0]), azimuth};
}

// Midpoint of the widest gap between the given positions within [lo, hi].
double widestGap(std::vector<double> ts, double lo, double hi)
{
    ts.push_back(lo);
    ts.push_back(hi);
    std::sort(ts.begin(), ts.end());
    double best = -1, at = 0.5 * (lo + hi);
    for (size_t i = 0; i + 1 < ts.size(); ++i) {
        if (ts[i] < lo || ts[i + 1] > hi)
            continue;
        if (ts[i + 1] - ts[i] > best) {
            best = ts[i + 1] - ts[i];
            at = 0.5 * (ts[i] + ts[i + 1]);
        }
    }
    return at;
}

// Midpoint of the widest angular gap between the given azimuths (radians).
double widestAzimuthGap(std::vector<double> az)
{
    if (az.empty())
        return 0;
    for (double& a : az)
        a = std::fmod(std::fmod(a, 2 * kPi) + 2 * kPi, 2 * kPi);
    std::sort(az.begin(), az.end());
    double best = -1, at = 0;
    for (size_t i = 0; i < az.size(); ++i) {
        double next = i + 1 < az.size() ? az[i + 1] : az[0] + 2 * kPi;
        if (next - az[i] > best) {
            best = next - az[i];
            at = az[i] + 0.5 * best;
        }
    }
    return at;
}

class Predictor {
public:
    Predictor(SketchTree& tree, int parent, uint64_t seed)
        : tree_(tree), rng_(growth::hash64(seed, kPredictStream, tree.predictions))
    {
        p_.index = parent;
        p_.trunk = tree.branches[size_t(parent)].parent == kNoParent;
        p_.axis = axisOf(tree.branches[size_t(parent)].shape->outline);
        const uint32_t id = tree.branches[size_t(parent)].id;
        for (size_t i = 0; i < tree.branches.size(); ++i)
            if (tree.branches[i].parent == id && tree.branches[i].kind != BranchKind::Predicted)
                p_.existing.push_back(describe(tree, p_, int(i)));
        p_.all = p_.existing;
        if (!p_.existing.empty()) {
            lowest_ = 1.0;
            for (const Sibling& s : p_.existing)
                lowest_ = std::min(lowest_, s.t);
        }
    }

    void run(CrownShape shape)
    {
        shape_ = shape;
        ratio_ = lengthRatio();
        int count = std::max(kMinPredicted, int(p_.existing.size()));
        for (int k = 0; k < count; ++k)
            addOne();
    }

private:
    // Weber-Penn's length of a child at t before the ratio: the trunk's ShapeRatio term, or a branch's
    // (L_parent - 0.6 offset).
    double lengthFactor(double t) const
    {
        const double L = p_.axis.length();
        if (p_.trunk) {
            double base = lowest_ * L;
            double r = L - base > 1e-9 ? (L - t * L) / (L - base) : 1.0;
            return L * shapeRatio(shape_, r);
        }
        return L - 0.6 * t * L;
    }

    // Weber-Penn's length ratio (nLength) from the existing children: the largest of their lengths
    // over the parent's length (trunk) or over (L_parent - 0.6 offset) (other branches), so no
    // prediction outgrows the longest child the user drew.
    double lengthRatio() const
    {
        const double L = p_.axis.length();
        double best = 0;
        for (const Sibling& s : p_.existing) {
            double f = p_.trunk ? L : L - 0.6 * s.t * L;
            if (f > 1e-6)
                best = std::max(best, s.length / f);
        }
        return best > 0 ? best : kDefaultLengthRatio;
    }

    double azimuth(const Frame& f)
    {
        if (p_.trunk) {
            std::vector<double> az;
            for (const Sibling& s : p_.all)
                az.push_back(s.azimuth);
            return az.empty() ? rng_.uniform(0.0f, float(2 * kPi)) : widestAzimuthGap(az);
        }
        if (rng_.uniform() < kRotationChance) {
            // The rotation vector at 140 degrees from the trunk vector (the tree's up), on a random side.
            glm::dvec3 trunkUp = baseDirection(axisOf(tree_.branches[0].shape->outline));
            double c = glm::dot(trunkUp, f.basis[1]), s = glm::dot(trunkUp, f.basis[2]);
            double reach = std::sqrt(c * c + s * s), toward = std::atan2(s, c);
            double want = std::cos(kRotationFromTrunk * kPi / 180.0);
            double off = reach > std::fabs(want) ? std::acos(want / reach) : kPi;
            return toward + (rng_.uniform() < 0.5f ? off : -off);
        }
        return rng_.uniform(0.0f, float(2 * kPi));
    }

    void addOne()
    {
        std::vector<double> ts;
        for (const Sibling& s : p_.all)
            ts.push_back(s.t);
        double t = widestGap(ts, p_.trunk ? lowest_ : 0.0, 1.0);
        double length = std::max(kMinLength, ratio_ * lengthFactor(t));
        double lo = kDefaultDownAngle, hi = kDefaultDownAngle;
        if (!p_.existing.empty()) {
            lo = hi = p_.existing[0].down;
            for (const Sibling& s : p_.existing) {
                lo = std::min(lo, s.down);
                hi = std::max(hi, s.down);
            }
        }
        double down = (lo + (hi - lo) * double(rng_.uniform())) * kPi / 180.0;
        Frame f = frameAt(p_.axis, t);
        double az = azimuth(f);
        glm::dvec3 rot = std::cos(az) * f.basis[1] + std::sin(az) * f.basis[2];
        glm::dvec3 dir = std::cos(down) * f.basis[0] + std::sin(down) * rot;
        Outline outline = outlineFor(f.origin, dir, length, t);

        SketchBranch b;
        b.id = tree_.nextId++;
        b.parent = tree_.branches[size_t(p_.index)].id;
        b.position = t;
        b.kind = BranchKind::Predicted;
        b.shape = std::make_shared<const BranchShape>(BranchShape{std::move(outline), std::nullopt});
        tree_.branches.push_back(std::move(b));
        p_.all.push_back({int(tree_.branches.size() - 1), t, length, down * 180.0 / kPi, az});
    }

    // A child's base frame: its direction, and the parent's overall direction made perpendicular to it
    // (world up, then +X, when they are parallel).
    Frame baseFrame(glm::dvec3 origin, glm::dvec3 dir) const
    {
        glm::dvec3 n = perpTo(p_.axis.points.back() - p_.axis.points.front(), dir);
        if (glm::length(n) < 0.5)
            n = perpTo(glm::dvec3(0, 1, 0), dir);
        if (glm::length(n) < 0.5)
            n = perpTo(glm::dvec3(1, 0, 0), dir);
        Frame f;
        f.origin = origin;
        f.basis = glm::dmat3(dir, n, glm::cross(dir, n));
        return f;
    }

    // A random existing sibling's outlines, turned onto `dir` and scaled to `length`; a plain taper
    // when the parent has no children yet.
    Outline outlineFor(glm::dvec3 base, glm::dvec3 dir, double length, double t)
    {
        const Frame to = baseFrame(base, dir);
        if (p_.existing.empty())
            return taper(to, length, 0.6 * radiusAt(p_.axis, t));
        const Sibling& s = p_.existing[size_t(rng_.uniformInt(0, int(p_.existing.size()) - 1))];
        const SketchBranch& sib = tree_.branches[size_t(s.index)];
        Axis axis = axisOf(sib.shape->outline);
        const Frame from = baseFrame(axis.points.front(), baseDirection(axis));
        return transformed(sib.shape->outline, {from, to, s.length > 1e-9 ? length / s.length : 1.0});
    }

    static Outline taper(const Frame& f, double length, double radius)
    {
        Outline o;
        constexpr int n = 6;
        for (int i = 0; i < n; ++i) {
            double u = double(i) / double(n - 1);
            double r = radius * (1.0 - 0.8 * u);
            glm::dvec3 c = f.origin + u * length * f.basis[0];
            o.left.push_back(c + r * f.basis[1]);
            o.right.push_back(c - r * f.basis[1]);
        }
        return o;
    }

    SketchTree& tree_;
    growth::Pcg32 rng_;
    Parent p_;
    CrownShape shape_ = CrownShape::Conical;
    double lowest_ = kDefaultTrunkStart;
    double ratio_ = kDefaultLengthRatio;
};

void dropPredictions(SketchTree& tree)
{
    std::vector<char> gone(tree.branches.size(), 0);
    for (size_t i = 0; i < tree.branches.size(); ++i)
        gone[i] = tree.branches[i].kind == BranchKind::Predicted;
    removeSubtrees(tree, std::move(gone));
}

bool inside(const std::vector<glm::dvec2>& polygon, glm::dvec2 p)
{
    bool in = false;
    for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        glm::dvec2 a = polygon[i], b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
            in = !in;
    }
    return in;
}

} // namespace

EditResult predict(SketchTree& tree, uint32_t branch, uint64_t seed)
{
    int index = findBranch(tree, branch);
    if (index < 0)
        return {false, "branch", "no branch with id " + std::to_string(branch)};
    if (tree.branches[size_t(index)].kind == BranchKind::Predicted)
        return {false, "branch", "branch " + std::to_string(branch) + " is a prediction: pick it first"};
    CrownShape shape = tree.prediction.shape;
    const bool trunk = tree.branches[size_t(index)].parent == kNoParent;
    if (trunk && tree.prediction.branch == branch && tree.prediction.fresh)
        shape = nextShape(shape);
    if (!trunk)
        shape = tree.prediction.shape; // branches other than the trunk use no crown shape
    dropPredictions(tree);
    index = findBranch(tree, branch);
    Predictor(tree, index, seed).run(shape);
    tree.predictions++;
    tree.prediction = {branch, shape, true};
    return {};
}

EditResult pick(SketchTree& tree, const std::vector<uint32_t>& ids)
{
    std::vector<int> indices;
    for (uint32_t id : ids) {
        int i = findBranch(tree, id);
        if (i < 0)
            return {false, "branches", "no branch with id " + std::to_string(id)};
        if (tree.branches[size_t(i)].kind != BranchKind::Predicted)
            return {false, "branches", "branch " + std::to_string(id) + " is not a prediction"};
        indices.push_back(i);
    }
    for (int i : indices)
        tree.branches[size_t(i)].kind = BranchKind::Picked;
    if (!indices.empty())
        tree.prediction.fresh = false;
    return {};
}

EditResult pickLasso(SketchTree& tree, const SketchCamera& camera, const Stroke& polygon)
{
    if (polygon.size() < 3)
        return {false, "lasso", "a lasso needs at least 3 points"};
    CameraModel cam(camera);
    std::vector<uint32_t> ids;
    for (const SketchBranch& b : tree.branches) {
        if (b.kind != BranchKind::Predicted)
            continue;
        Axis axis = axisOf(b.shape->outline);
        size_t in = 0;
        for (glm::dvec3 p : axis.points)
            in += inside(polygon, cam.project(p));
        if (2 * in >= axis.points.size())
            ids.push_back(b.id);
    }
    if (ids.empty())
        return {false, "lasso", "the lasso encloses no predicted branch"};
    return pick(tree, ids);
}

} // namespace sketch
