// Per-mesh looks (engine/tree_look.h) for the bark and leaf shaders: the meshes' MeshInfo (bounds, a
// drawn blade, the look and its autumn colour) and a cheap integer hash for per-leaf variation.
#ifndef SYLVA_MATERIAL_GLSL
#define SYLVA_MATERIAL_GLSL

layout(std430, set = 0, binding = kBindingMeshes) readonly buffer MeshInfos { MeshInfo meshInfos[]; };

const uint kLookBroadleaf = 0u, kLookBirch = 1u, kLookConifer = 2u, kLookPoplar = 3u, kLookGroundCover = 4u;

uint meshLook(uint mesh) { return uint(meshInfos[mesh].look.x); }

// What the leaf fragment stages need of a mesh, packed into one flat varying so that they read no
// buffer per fragment: the mesh (low 24 bits, for a drawn blade's stations) and its leaf shape (high 8
// bits: its look, or kShapeDrawn for a drawn blade).
const uint kShapeDrawn = 15u;

uint leafShapeCode(uint mesh)
{
    return mesh | ((meshInfos[mesh].boundsMax.w > 0.5 ? kShapeDrawn : meshLook(mesh)) << 24);
}

// The bark texture array's layer of a look: ground cover's stems use broadleaf's.
float barkLayer(uint look) { return look >= kLookGroundCover ? 0.0 : float(look); }

// A 32-bit integer hash (Wellons' lowbias32), the same on every device.
uint hashUint(uint x)
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

float hash01(uint x) { return float(hashUint(x) >> 8) * (1.0 / 16777216.0); }

#endif
