// What bark.vert.glsl hands bark.frag.glsl. The including stage defines BARK_VARYING first: `out` in
// the vertex stage, `in` in the fragment stage.
layout(location = 0) BARK_VARYING vec3 barkWorld;  // world position
layout(location = 1) BARK_VARYING vec3 barkNormal; // world normal
layout(location = 2) BARK_VARYING vec2 barkUv;     // the mesh's texture coordinates
layout(location = 3) BARK_VARYING vec4 barkColor;  // TreeInstance::barkColor (rgb tint, w = highlighted, + 2 for a suggestion)
layout(location = 4) BARK_VARYING vec3 barkLight;  // lightSpace() of the point
layout(location = 5) BARK_VARYING vec4 barkFog;    // fogAt() the point
layout(location = 6) flat BARK_VARYING float barkLayerIndex; // the bark texture array's layer (material.glsl)
