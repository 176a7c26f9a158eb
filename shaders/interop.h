// Layouts and binding slots shared by the C++ renderer and the GLSL shaders. One set (set 0) serves
// every pipeline. C++ checks the struct layouts with static_asserts in engine/renderer.cpp.
#ifndef SYLVA_SHADERS_INTEROP_H
#define SYLVA_SHADERS_INTEROP_H

#ifdef __cplusplus
#include <glm/glm.hpp>
#include <cstdint>
namespace shader {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using uint = uint32_t;
#define SYLVA_CONST static constexpr uint
#else
#define SYLVA_CONST const uint
#endif

SYLVA_CONST kBindingFrame = 0;         // storage FrameUniforms (shaders/common.glsl says why not uniform)
SYLVA_CONST kBindingInstances = 1;     // storage TreeInstance[]: one per drawn tree
SYLVA_CONST kBindingLeaves = 2;        // storage uint[]: leaves, kLeafWords words each
                                       // 3: free (leaves were textured; shaders/leaf_blade.glsl)
SYLVA_CONST kBindingBarkTexture = 4;   // combined image sampler: the generated barks, an array with one
                                       // layer per look (engine/tree_look.h), relief height in alpha
SYLVA_CONST kBindingShadowMap = 5;     // combined image sampler with depth compare: the sun's shadow map
SYLVA_CONST kBindingMeshes = 6;        // storage MeshInfo[]: per tree mesh, for impostors
SYLVA_CONST kBindingImpostors = 7;     // combined image sampler: the impostor atlas, one cell per mesh
SYLVA_CONST kBindingBackdrop = 8;      // combined image sampler: the reference photo (Kim 2013, Fig. 8)

SYLVA_CONST kLeafWords = 4;            // engine::LeafCard: unorm16 position xy; z and half size; quaternion; RGBA8 colour

SYLVA_CONST kPassMain = 0;             // push constant `pass`: shade into the colour target
SYLVA_CONST kPassShadow = 1;           // ... or write depth as seen from the sun
SYLVA_CONST kPassCapture = 2;          // ... or draw one mesh into its impostor cell (captureViewProj)
SYLVA_CONST kPassBackdrop = 3;         // ... or the reference photo: captureViewProj's columns hold its
                                       // corners (xyz) and w of column 0 its opacity

SYLVA_CONST kSkyColumns = 32;         // the sky's screen grid (sky.vert.glsl): 6 vertices a cell
SYLVA_CONST kSkyRows = 18;

SYLVA_CONST kLeafModeAxis = 0;         // leaves turn about their stalk axis toward the camera
SYLVA_CONST kLeafModeFacing = 1;       // leaves face the camera (screen-aligned)
SYLVA_CONST kLeafModeCard = 2;         // leaves keep their grown 3D orientation

// Per frame, a read-only storage buffer (std430; only vec4 and mat4 members, so std140 would match).
struct FrameUniforms {
    mat4 viewProj;
    mat4 inverseViewProj;
    mat4 lightViewProj;
    vec4 cameraPosition;   // xyz world position, w unused
    vec4 cameraRight;      // xyz, w = leaf mode
    vec4 cameraUp;         // xyz, w unused
    vec4 sunDirection;     // xyz unit vector toward the sun, w = 1 with shadows, 0 without
    vec4 sunColor;         // rgb radiance of the sun
    vec4 skyHorizon;       // rgb, w = fog density per metre
    vec4 skyZenith;        // rgb, w unused
    vec4 shadowParams;     // x = 1 / shadow map size, y = depth bias, zw unused
    vec4 atlasParams;      // x = impostor cells per atlas row, y = atlas rows, z = cell height and
                           // w = viewport height, pixels
    // Materials and seasons (shaders/season.glsl; engine::SeasonState): x = fresh (spring), y = autumn
    // colour, z = share of deciduous leaves shed, w = winter.
    vec4 season;
    // Wind and the sky model (shaders/wind.glsl, shaders/sky_model.glsl): all zero when off.
    vec4 wind;             // xy = unit direction blown toward (x, z), z = strength, w = time, seconds
    vec4 gusts;            // x = share in gusts, y = gust speed m/s, z = 1 / gust length m, w = 1 when
                           // the shadow pass follows the sway
    vec4 skyPerez[5];      // Perez coefficients A..E for (Y, x, y) in xyz; [0].w = 1 with the sky model
    vec4 skyZenithYxy;     // xyz = zenith (Y, x, y) over F(0, sun), Y times the exposure; w unused
};

// Per drawn tree. std430.
struct TreeInstance {
    vec4 positionScale;    // world position of the tree's base, uniform scale
    vec4 rotation;         // unit quaternion xyzw, tree-local to world
    vec4 barkColor;        // rgb tint of the bark texture, w = 1 when highlighted (selection)
    vec4 params;           // x = leaf size scale (thinned leaves grow to keep the crown's cover),
                           // y = mesh index, zw unused
};

SYLVA_CONST kLeafBladeStations = 16;   // a drawn leaf blade's half-widths (engine/render_types.h)

// Per tree mesh. std430. Read by the impostors' vertex stage and the leaves' fragment stages.
struct MeshInfo {
    vec4 boundsMin;        // tree-local bounds; w = impostor atlas cell, or -1 without one
    vec4 boundsMax;        // w = 1 when the leaves have a drawn blade (leafBlade), else 0
    vec4 leafBlade[4];     // the drawn blade's kLeafBladeStations half-widths, stalk to tip
    vec4 look;             // x = the mesh's look (engine::TreeLook: bark layer, leaf shape), y = 1 when
                           // evergreen, zw unused
    vec4 autumn;           // rgb: the look's autumn leaf colour, linear; w unused
    vec4 vertexOrigin;     // xyz: the bark vertices' box (engine::VertexBox): a position is origin +
    vec4 vertexExtent;     //   its unorm16 xyz (in [0, 1]) times extent; w unused
    vec4 leafOrigin;       // xyz: the leaves' box (TreeMeshDesc::leafBox), as vertexOrigin and
    vec4 leafExtent;       //   vertexExtent are the bark's; w unused
};

// Push constants.
struct DrawConstants {
    uint pass;             // kPassMain, kPassShadow, kPassCapture or kPassBackdrop
    uint captureMesh;      // kPassCapture: the mesh drawn (its MeshInfo; the capture instance is shared)
    uint padding1;
    uint padding2;
    mat4 captureViewProj;  // kPassCapture: the impostor cell's orthographic view; kPassBackdrop: the
                           // photo's corners and opacity (see kPassBackdrop)
};

#ifdef __cplusplus
} // namespace shader
#endif

#endif
