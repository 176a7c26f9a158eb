// Procedural textures for trees: a leaf blade and a tileable bark, and PNG encoding for export.
//
// Both generators are pure and deterministic: the pixels depend only on `size`, never on the
// compiler's standard library (our own hash-lattice noise, no std distributions). They are tinted at
// draw time, so their colours are light and nearly neutral: base colour = texture x per-instance colour.
// Thread-safe; no GPU, no file access.
#pragma once

#include "../render_types.h"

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
// serration) with that profile, as shaders/leaf_blade.glsl draws it; any other size is ignored.
Image makeLeafTexture(int size = 256, std::span<const float> blade = {});

// A bark texture, size x size pixels, size in [16, 4096] (asserted in debug builds), tileable in both u and v (the
// pattern wraps seamlessly across opposite edges) with vertical furrows (along v, i.e. along the
// branch) and fine grain; opaque; greyscale with a slight warm cast.
Image makeBarkTexture(int size = 256);

// The image as a PNG file's bytes (stb_image_write, 4 channels). Empty when the image is malformed
// (non-positive size or rgba.size() != width * height * 4) or encoding fails.
std::vector<uint8_t> encodePng(const Image& image);

} // namespace engine
