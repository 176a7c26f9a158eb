// Growth volumes (Kim 2013, Sec. 3.1-3.2; docs/growth_model.md): a frustum that gives a tree its shape
// and the growth parameters of the buds it owns.
//
// Units: metres, Y up, angles in radians (the scene format stores degrees). A Volume is a plain value:
// build one with makeVolume() or the two-line functions in two_line.h, never by filling the derived
// fields by hand.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>

namespace growth {

struct IntRange {
    int min = 0;
    int max = 0;
    bool operator==(const IntRange&) const = default;
};

enum class VolumeKind : uint8_t {
    Stacked,     // continues its parent's trunk (the volume below it); the root volume is stacked too
    Independent, // grows its own sub-trunk from a point on its parent's trunk (Kim 2013, Algorithm 2)
};

// Leaves a volume's terminal branches carry.
struct LeafParams {
    int perBranch = 12;                        // leaves per terminal branch, [0, 256]
    float size = 0.12f;                        // leaf length in metres, (0, 5]
    glm::vec3 color = {0.23f, 0.45f, 0.12f};   // linear RGB in [0, 1]
    float colorJitter = 0.15f;                 // relative brightness jitter per leaf, [0, 1]
    int perNode = 1;                           // leaves per leaf node, [1, 8] (growth/leaves.h)
    float divergence = 2.399828f;              // 137.5 deg: azimuth from one leaf node to the next
    bool operator==(const LeafParams&) const = default;
};

// Bark form and branching habit (growth/pipe_model.h, growth/branch_form.h).
struct FormParams {
    float pipeExponent = 2.0f; // r_parent^e = sum r_child^e, [1.5, 3.5]
    float twigRadius = 0.004f; // metres at a shoot's tip, (0, 0.05]
    float flare = 0.6f;        // root flare (root volume only): extra radius at the trunk's foot, [0, 3]
    int whorl = 0;             // trunk branches per whorl, [0, 12]; 0 or 1: no whorls
    float droop = 0.0f;        // per metre, [0, 2]: sag of the lower branches toward their tips
    bool operator==(const FormParams&) const = default;
};

// Every growth parameter a volume carries, with its default (docs/growth_model.md; scenes/README.md lists them).
struct VolumeParams {
    IntRange firstBuds = {8, 16};     // branches the trunk puts out inside this volume
    IntRange secondBuds = {4, 10};    // children of each first-level branch
    float branchAngleBottom = 1.308997f; // 75 deg: angle from the parent at the volume's bottom
    float branchAngleTop = 0.610865f;    // 35 deg: ... at its top, interpolated along the axis
    float branchAngleJitter = 0.087266f; // 5 deg, uniform +-
    float phyllotaxis = 2.399828f;       // 137.5 deg between consecutive children
    float azimuthJitter = 0.174533f;     // 10 deg, uniform +- on each phyllotaxis step (ours)
    float crownStart = 0.25f;         // fraction of the lowest volume below which the trunk is bare
    float gravitropism = 0.2f;        // per metre, [-1, 1]: > 0 bends shoots up, < 0 makes them droop
    float phototropism = 0.1f;        // per metre, [0, 1]: bends shoots toward the light
    float lengthRatio = 0.6f;         // Weber-Penn length of a child relative to its parent, (0, 2]
    int maxLevel = 3;                 // branch level (below its trunk) that has no children, [1, 4]
    // External forces (Kim 2013, Eq. 1) and their weight omega = 1 / (a0 + a1 * order).
    float slopeForce = 0.5f;          // k_s
    float tiltForce = 0.3f;           // k_theta
    float offsetForce = 0.5f;         // k_g
    float inclinationForce = 0.5f;    // k_i
    float forceA0 = 1.0f;             // a0 > 0
    float forceA1 = 1.0f;             // a1 >= 0
    LeafParams leaves;
    FormParams form;
    bool operator==(const VolumeParams&) const = default;
};

// A frustum with its derived quantities. Widths are diameters.
struct Volume {
    glm::vec3 cb = {0, 0, 0}; // bottom centre
    glm::vec3 ct = {0, 1, 0}; // top centre
    float wb = 1.0f;          // bottom diameter
    float wt = 1.0f;          // top diameter

    // Derived by makeVolume(): axis = normalize(ct - cb), height = |ct - cb|.
    glm::vec3 axis = {0, 1, 0};
    float height = 1.0f;

    // Drawn volumes only: the drawing plane's normal and the lines' mean tilt 0.5 * (sin theta_t +
    // sin theta_b); zero for a generated volume. Kept so e_s can be recomputed when the axis moves.
    glm::vec3 planeNormal = {0, 0, 0};
    float lineTilt = 0.0f;

    // External forces on bud placement (Kim 2013, Eq. 1): e_s from the volume's own slope and drawn
    // lines, e_g from its offset against the volume below (zero for a root or independent volume).
    glm::vec3 slopeForce = {0, 0, 0};
    glm::vec3 offsetForce = {0, 0, 0};

    VolumeKind kind = VolumeKind::Stacked;
    int parent = -1; // index of the parent volume in the tree's list, -1 for the root
    glm::vec3 attach = {0, 0, 0}; // independent volumes: where the user attached it (tree-local)

    VolumeParams params;
    bool operator==(const Volume&) const = default;
};

// A frustum from its centres and diameters; derives axis, height and the slope force of a volume
// without drawn lines (e_s = k_s * (a - up)). Requires ct != cb and widths >= 0.
Volume makeVolume(glm::vec3 cb, glm::vec3 ct, float wb, float wt, const VolumeParams& params = {});

// Recomputes axis, height and e_s = k_s * (a - up) + k_theta * lineTilt * normalize(cross(a, n))
// after cb or ct changed.
void refreshDerived(Volume& v);

// Radius at axial fraction s (not clamped): R(s) = 0.5 * lerp(wb, wt, s).
inline float radiusAt(const Volume& v, float s) { return 0.5f * (v.wb + (v.wt - v.wb) * s); }

// A point in the volume's cylindrical coordinates: axial fraction s (0 at cb, 1 at ct) and distance
// from the axis.
struct AxialCoords {
    float s;
    float radial;
};

AxialCoords axialCoords(const Volume& v, glm::vec3 p);

// True when p lies inside the frustum, grown by tolerance metres on every side.
bool contains(const Volume& v, glm::vec3 p, float tolerance = 0.0f);

// Signed distance to the frustum's surface along cylindrical coordinates: negative inside. Exact on
// the caps and the side away from edges; an upper bound near the rims (good enough for picking).
float signedDistance(const Volume& v, glm::vec3 p);

// Moves the whole volume (centres and attach point) by delta.
void translate(Volume& v, glm::vec3 delta);

} // namespace growth
