// Procedural textures for trees: a leaf blade and a tileable bark, and PNG encoding for export.
//
// Both generators are pure and deterministic: the pixels depend only on `size`, never on the
// compiler's standard library (our own hash-lattice noise, no std distributions). They are tinted at
// draw time, so their colours are light and nearly neutral: base colour = texture x per-instance colour.
// Thread-safe; no GPU, no file access.
#pragma once

#include "../render_types.h"
#include "../tree_look.h"

#include <cstdint>
#include <span>
#include <vector>

namespace engine {

// Straight (non-premultiplied) 8-bit RGBA pixels, rows from the top of the image to the bottom,
// rgba.size() == width * height * 4. sRGB-encoded colour, linear alpha.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba;
};

// A leaf card texture, size x size pixels, size in [16, 4096] (asserted in debug builds).
// Layout matches LeafCard's card (render_types.h) (x in [-size/2, size/2], y in [0, size]) mapped with
// u = x / size + 0.5 and v = 1 - y / size (glTF's uv origin is the image's top-left corner): the stalk
// enters at the bottom centre (column size/2, bottom row), the tip is near the top centre, the blade
// is symmetric about the vertical centre line. Alpha is 255 inside the blade and stalk and 0 outside
// (a one-pixel ramp at the edge), so an alpha cutoff of 0.5 cuts the shape out; transparent pixels
// carry the edge colour so filtering shows no dark fringe. A lighter midrib and lateral veins, and
// low-contrast blotches, on a pale neutral green. `blade`, when it holds kLeafBladeStations half-widths
// (render_types.h: a sketched tree's drawn leaf shape), replaces the procedural outline (and its
// serration) with that profile, as shaders/leaf_blade.glsl draws it; any other size is ignored. `look`
// picks the procedural outline as the leaf shaders draw it: broadleaf's lobed blade, birch's ovate
// double-toothed one, poplar's deltoid one, a conifer's needle spray (a twig with slanting needles);
// ground cover's is the plain serrated blade (the outline before looks).
Image makeLeafTexture(int size = 256, std::span<const float> blade = {}, TreeLook look = TreeLook::GroundCover);

// A bark texture, size x size pixels, size in [16, 4096] (asserted in debug builds), tileable in both u
// and v (the pattern wraps seamlessly across opposite edges; u goes around the branch, v along it);
// opaque. Per look (the layer of the renderer's bark array; ground cover uses broadleaf's):
// - Broadleaf: vertical furrows between grey plates, fine grain and horizontal cracks.
// - Birch: chalk white with dark horizontal lenticels and ragged black patches.
// - Conifer: red-brown scaly plates between deep dark furrows.
// - Poplar: smooth pale grey-green with dark diamond-shaped lenticels.
// Light and nearly neutral where the species' bark colour tints it (base = texture x tint), coloured
// where the look is (birch's black marks, the conifer's red-brown).
Image makeBarkTexture(int size = 256, TreeLook look = TreeLook::Broadleaf);

// The bark's relief height in [0, 1] (1 on the plates, 0 deep in a furrow), size x size values, rows
// as in makeBarkTexture. The renderer keeps it in the bark texture's alpha and bumps from it.
std::vector<float> makeBarkHeight(int size = 256, TreeLook look = TreeLook::Broadleaf);

// The bark's tangent-space normal map from makeBarkHeight (glTF's convention: x toward +u, y toward
// -v, i.e. up the image, z out of the surface; rgb = n * 0.5 + 0.5), opaque, tileable as the height is.
Image makeBarkNormalMap(int size = 256, TreeLook look = TreeLook::Broadleaf);

// The image as a PNG file's bytes (stb_image_write, 4 channels). Empty when the image is malformed
// (non-positive size or rgba.size() != width * height * 4) or encoding fails.
std::vector<uint8_t> encodePng(const Image& image);

} // namespace engine
