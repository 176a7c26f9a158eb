// Wind (docs/renderer.md, "Wind"): hierarchical vertex animation in the manner of GPU Gems 3, chapter 16
// (Crysis' vegetation): the whole tree leans and sways from its base by height, branches bob by their
// distance from the trunk's axis, leaves flutter about their stalk. Gusts travel across the forest
// downwind: a tree's gust is a wave of its base's position along the wind minus the gusts' speed times
// the time. Every displacement is a smooth function of the rest position in the tree, so bark stays
// whole, and a leaf moves with the point of the branch it grows from (plus its flutter). No mesh data
// is needed beyond what is drawn today: the tree's height and width (MeshInfo bounds) and where the
// vertex is in them.
//
// frame.wind: xy = unit direction the wind blows toward (x, z), z = strength, w = time in seconds;
// frame.gusts: x = share of the strength in gusts, y = gust speed m/s, z = 1 / gust length m,
// w = 1 when the shadow pass follows the sway (else the map holds the rest pose). Strength 0 (or no wind)
// leaves every position untouched, bit for bit: windOn() is false and nothing below runs.
// Needs Meshes { MeshInfo meshes[]; } (binding kBindingMeshes); a stage declaring it defines SYLVA_MESHES.
#ifndef SYLVA_MESHES
#define SYLVA_MESHES
layout(std430, set = 0, binding = kBindingMeshes) readonly buffer Meshes { MeshInfo meshes[]; };
#endif

const float kTwoPi = 6.2831853;

// Whether this pass moves with the wind: the main pass, and the shadow pass when it follows the sway.
// Impostor captures keep the rest pose (the card itself sways).
// One comparison that reads the frame's storage buffer, so that lavapipe never specialises the shader
// on the pass (shaders/common.glsl).
bool windOn()
{
    float follows = draw.pass == kPassCapture ? 0.0 : draw.pass == kPassShadow ? frame.gusts.w : 1.0;
    return frame.wind.z * follows > 0.0;
}

struct WindTree {
    vec3 base;     // world position of the tree's base
    float height;  // metres
    float radius;  // half the crown's width, metres
    vec2 lean;     // the top's displacement (x, z) over the height, this frame
    float phase;   // the tree's own phase
    float gust;    // [0, 1] the gust at the tree now
};

// A travelling gust front: a product of two waves so that fronts differ in strength and the pattern
// does not repeat every gust length. s is in gust lengths, `across` in gust lengths across the wind.
float gustWave(float s, float across)
{
    float a = 0.5 + 0.5 * sin(kTwoPi * s + 1.3 * sin(0.7 * across));
    float b = 0.6 + 0.4 * sin(kTwoPi * 0.37 * s + 2.1 + across);
    return a * a * b;
}

WindTree windTree(TreeInstance inst)
{
    MeshInfo mesh = meshes[uint(inst.params.y)];
    float scale = inst.positionScale.w;
    WindTree w;
    w.base = inst.positionScale.xyz;
    w.height = max(mesh.boundsMax.y * scale, 0.2);
    w.radius = max(0.5 * max(mesh.boundsMax.x - mesh.boundsMin.x, mesh.boundsMax.z - mesh.boundsMin.z) * scale, 0.2);
    vec2 dir = frame.wind.xy;
    float t = frame.wind.w, strength = frame.wind.z;
    float along = dot(w.base.xz, dir), across = dot(w.base.xz, vec2(-dir.y, dir.x));
    w.gust = gustWave((along - frame.gusts.y * t) * frame.gusts.z, across * frame.gusts.z);
    // A hash of the base: neighbours sway out of step.
    w.phase = fract(sin(dot(w.base.xz, vec2(12.9898, 78.233))) * 43758.5453) * kTwoPi;
    // The steady lean (a share of the strength, the rest in gusts) plus the trunk's own sway, slower for
    // taller trees (a cantilever's frequency falls with its length).
    float steady = 1.0 - frame.gusts.x + frame.gusts.x * w.gust;
    float sway = sin(kTwoPi * t * 1.2 / sqrt(w.height + 1.0) + w.phase);
    vec2 side = vec2(-dir.y, dir.x) * 0.35 * sin(kTwoPi * t * 0.9 / sqrt(w.height + 1.0) + 1.7 * w.phase);
    w.lean = strength * (0.025 * steady * dir + 0.008 * (sway * dir + side) * (0.4 + w.gust));
    return w;
}

// The trunk's bend alone (the impostor's card): the point at relative height h in the tree moves by
// the lean times h squared (stiff at the base), times the height.
vec3 windBend(WindTree w, vec3 world)
{
    vec3 rel = world - w.base;
    float h = max(rel.y, 0.0) / w.height;
    rel.xz += w.lean * (h * h * w.height);
    return w.base + rel;
}

// A point of the tree (bark, or where a leaf grows) moved by the bend, keeping its distance from the
// base (Crysis' renormalisation: the tree bends rather than shears), and by its branch's bobbing, which
// grows with the square of its distance from the trunk's axis.
vec3 windDisplace(WindTree w, vec3 world)
{
    vec3 rest = world - w.base;
    float len = length(rest);
    vec3 bent = windBend(w, world) - w.base;
    bent = len > 1e-4 ? normalize(bent) * len : bent;
    float r = length(rest.xz) / w.radius;
    float t = frame.wind.w, strength = frame.wind.z;
    float phase = w.phase + dot(rest, vec3(0.9, 0.6, 1.3)) * 1.5;
    float bob = sin(kTwoPi * 1.1 * t + phase) + 0.5 * sin(kTwoPi * 2.3 * t + 1.7 * phase);
    float amount = 0.03 * strength * (0.5 + w.gust) * w.radius * min(r * r, 1.5);
    bent.y += amount * bob;
    bent.xz += frame.wind.xy * (0.5 * amount * (1.0 + bob));
    return w.base + bent;
}

// A leaf's flutter: how far its tip moves along its normal, in units of its size.
float windFlutter(WindTree w, uint leaf)
{
    float phase = float(leaf % 4096u) * 2.3999632 + w.phase;
    float t = frame.wind.w;
    float f = sin(kTwoPi * 3.1 * t + phase) + 0.4 * sin(kTwoPi * 5.3 * t + 2.0 * phase);
    return 0.22 * min(frame.wind.z, 1.5) * (0.4 + w.gust) * f;
}

// Where a moved point reads the shadow map: itself when the map follows the sway, else its rest
// position, so the light and shade on a swaying surface stay fixed to it (no swimming self-shadow).
vec3 windShadowPoint(vec3 rest, vec3 moved)
{
    return frame.gusts.w > 0.5 ? moved : rest;
}
