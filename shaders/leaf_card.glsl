// Leaf cards expanded from leaf instances, for leaf.vert.glsl and leaf_shadow.vert.glsl: four vertices
// per leaf (two indexed triangles), gl_VertexIndex / 4 the leaf (the indirect command's vertexOffset
// points at the tree's first leaf), gl_InstanceIndex the tree instance.
layout(std430, set = 0, binding = kBindingInstances) readonly buffer Instances { TreeInstance instances[]; };
layout(std430, set = 0, binding = kBindingLeaves) readonly buffer Leaves { uint leafWords[]; };
#include "material.glsl"
#include "season.glsl"
#include "wind.glsl"

// The mesh this leaf belongs to (its MeshInfo holds a drawn blade, leaf_blade.glsl), for the fragment
// stage: the capture pass draws one mesh through a shared instance, so it names the mesh itself.
uint leafMesh()
{
    return draw.pass == kPassCapture ? draw.captureMesh : uint(instances[gl_InstanceIndex].params.y);
}

// The blade's two colours, linear, which leaf.vert.glsl lights and the fragment stage mixes
// (leaf_blade.glsl): the pale blade and its veins (makeLeafTexture's, decoded).
const vec3 kBladeAlbedo = vec3(0.45, 0.59, 0.31);
const vec3 kVeinOverBlade = vec3(0.93 / 0.78, 0.96 / 0.88, 0.80 / 0.66); // encoded vein / blade

struct LeafCorner {
    vec3 world;
    vec3 rest;   // the corner without wind (wind.glsl: where it reads the shadow map)
    vec3 normal;
    vec2 uv;     // x across the card, y from the tip's end (0) to the stalk's (1)
    vec4 color;  // the leaf's tint
    vec3 local;  // the leaf's tree-local position (its place in the crown)
    float hash;  // leafHash(): per-leaf variation and shedding
    uint mesh;   // leafMesh()
};

// engine::LeafCard's orientation: "smallest three" (growth/vertex_codec.h, decodeQuaternion).
vec4 decodeQuaternion(uint bits)
{
    const float kRange = 0.70710678;
    uint largest = bits >> 30;
    vec3 c = (vec3(uvec3(bits >> 20, bits >> 10, bits) & 1023u) * (2.0 / 1023.0) - 1.0) * kRange;
    float w = sqrt(max(1.0 - dot(c, c), 0.0));
    return largest == 0u ? vec4(w, c) : largest == 1u ? vec4(c.x, w, c.yz) : largest == 2u ? vec4(c.xy, w, c.z) : vec4(c, w);
}

// The card trimmed to the blade (leaf_blade.glsl: |x| <= 0.37, y <= 0.97 in card units): a quarter
// less area than the unit square the leaf's size names, which lavapipe pays for in rasterized blocks.
// A drawn blade (a sketch's, a grass blade) may be that wide anywhere along it and keeps this quad.
const vec2 kCorners[4] = vec2[](vec2(-0.38, 0.0), vec2(0.38, 0.0), vec2(0.38, 0.98), vec2(-0.38, 0.98));
// The looks' blades (broadleaf, birch, poplar, a conifer's spray, and the stalk) all fit one triangle
// of the quad's area, the smallest with its base at the stalk's end: half the triangles and three
// quarters of the vertices for lavapipe to set up, which cost it more than the blade's pixels
// (docs/renderer.md, "Leaves"). The fourth vertex is never run (the triangle list skips it).
const vec2 kTriangleCorners[3] = vec2[](vec2(-0.665, 0.0), vec2(0.665, 0.0), vec2(0.0, 1.15));

// The corner of this vertex, the card turned toward `toward` (the eye, or the sun for shadows)
// as the leaf mode says; `screenAligned` allows the camera-facing mode.
LeafCorner leafCorner(vec3 toward, bool screenAligned)
{
    uint leaf = uint(gl_VertexIndex) / 4u;
    uint mesh = leafMesh();
    uint k = uint(gl_VertexIndex) % 4u;
    vec2 corner = meshInfos[mesh].boundsMax.w > 0.5 ? kCorners[k] : kTriangleCorners[min(k, 2u)];
    uint base = leaf * kLeafWords;
    uvec4 words = uvec4(leafWords[base], leafWords[base + 1u], leafWords[base + 2u], leafWords[base + 3u]);
    vec3 position = meshInfos[mesh].leafOrigin.xyz +
                    vec3(unpackUnorm2x16(words.x), unpackUnorm2x16(words.y).x) * meshInfos[mesh].leafExtent.xyz;
    float size = unpackHalf2x16(words.y).y;
    vec4 q = decodeQuaternion(words.z);

    TreeInstance inst = instances[gl_InstanceIndex];
    float scale = inst.positionScale.w;
    vec3 world = rotateByQuaternion(inst.rotation, position * scale) + inst.positionScale.xyz;
    // Wind: the leaf moves with the point of its branch it grows from, and flutters about its stalk.
    vec3 anchor = world;
    float flutter = 0.0;
    if (windOn()) {
        WindTree w = windTree(inst);
        world = windDisplace(w, world);
        flutter = windFlutter(w, leaf);
    }
    vec3 stalk = rotateByQuaternion(inst.rotation, rotateByQuaternion(q, vec3(0, 1, 0)));
    vec3 blade = rotateByQuaternion(inst.rotation, rotateByQuaternion(q, vec3(0, 0, 1)));

    vec3 toEye = toward == vec3(0) ? normalize(frame.cameraPosition.xyz - world) : toward;
    uint mode = uint(frame.cameraRight.w);
    vec3 xAxis, yAxis, normal;
    if (mode == kLeafModeFacing && screenAligned) {
        xAxis = frame.cameraRight.xyz;
        yAxis = frame.cameraUp.xyz;
        normal = normalize(mix(blade, toEye, 0.5));
    } else if (mode == kLeafModeCard) {
        yAxis = stalk;
        xAxis = normalize(cross(stalk, blade));
        normal = blade;
    } else {
        yAxis = stalk;
        vec3 side = cross(stalk, toEye);
        xAxis = dot(side, side) > 1e-8 ? normalize(side) : normalize(cross(stalk, blade));
        normal = normalize(mix(blade, toEye, 0.5));
    }
    LeafCorner c;
    c.mesh = mesh;
    c.hash = leafHash(words.xyz);
    // A shed leaf (the season, season.glsl) collapses to its stalk's point: no fragments.
    float s = leafShed(c.mesh, c.hash) ? 0.0 : size * scale * inst.params.x * leafSeasonSize(c.mesh);
    c.world = world + (xAxis * corner.x + yAxis * corner.y) * s;
    c.local = position;
    c.rest = anchor + (xAxis * corner.x + yAxis * corner.y) * s;
    if (flutter != 0.0)
        c.world += normal * (flutter * corner.y * s);
    c.normal = normal;
    c.uv = vec2(corner.x + 0.5, 1.0 - corner.y);
    c.color = unpackUnorm4x8(words.w);
    return c;
}
