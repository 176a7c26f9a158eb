// Per-mesh looks (engine/tree_look.h) for the bark and leaf shaders: the meshes' MeshInfo (bounds, a
// drawn blade, the look and its autumn colour) and a cheap integer hash for per-leaf variation.
#ifndef SYLVA_MATERIAL_GLSL
#define SYLVA_MATERIAL_GLSL

layout(std430, set = 0, binding = kBindingMeshes) readonly buffer MeshInfos { MeshInfo meshInfos[]; };

const uint kLookBroadleaf = 0u, kLookBirch = 1u, kLookConifer = 2u, kLookPoplar = 3u, kLookGroundCover = 4u;

uint meshLook(uint mesh) { return uint(meshInfos[mesh].look.x); }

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
