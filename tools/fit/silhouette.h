// A tree's silhouette in a photo: image -> binary mask, for `sylva fit` (volume_fit.h).
//
// The mask comes from the alpha channel when the image has a meaningful one (some pixel not opaque);
// otherwise from a background segmentation for photos of a tree against sky and ground: the background
// colours are clustered from a band along the image's border, and each pixel's distance to the nearest
// background colour is thresholded by Otsu's method (a shadow cast on the ground counts as tree). The
// foreground is closed (dilated, then eroded) so that a sparse crown becomes one shape, and its largest
// 8-connected component is kept, holes filled. Deterministic; no randomness. Thread-safe (pure functions).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sylva {

// 8-bit RGBA pixels, rows top to bottom.
struct RgbaImage {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba; // width * height * 4 bytes
};

struct ImageLoadResult {
    std::optional<RgbaImage> image;
    bool hadAlpha = false; // the file had an alpha channel (2 or 4 channels)
    std::string error;     // when !image: why (missing file, not an image, ...)
};

// The largest image loadImage() decodes, checked from its header before decoding: 64 megapixels (an
// 8192 x 8192 photo; 256 MiB of pixels) and 16384 on a side.
inline constexpr int kMaxImageSide = 16384;
inline constexpr int64_t kMaxImagePixels = int64_t(64) << 20;

// PNG, JPEG and the other formats stb_image reads, through the bounded reader (a regular file of at
// most 128 MiB, growth/scene/bounded_read.h).
ImageLoadResult loadImage(const std::string& path);

enum class MaskSource : uint8_t { Alpha, Background };

struct Mask {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> on; // width * height, 1 for the tree, rows top to bottom
    MaskSource source = MaskSource::Alpha;
    double threshold = 0;    // Background: the Otsu threshold on the RGB distance (0-441); Alpha: 128
    size_t area() const;
};

struct MaskOptions {
    // Use the alpha channel when some pixel's alpha is below 255 (else segment the background).
    bool useAlpha = true;
    // Background: how many colours the border band is clustered into (k-means), and its width as a
    // fraction of the image's smaller side.
    int backgroundColors = 6;
    double borderBand = 0.03;
    // Background: the lowest threshold Otsu may choose (RGB distance), so that a nearly uniform image does
    // not turn noise into a tree.
    double minThreshold = 24;
    // Radius of the morphological closing (dilate, then erode, with a square) that joins a sparse
    // crown's leaf clusters into one silhouette, as a fraction of the image's smaller side; 0: none.
    double closingRadius = 0.012;
};

// The tree's mask: the largest 8-connected component of the foreground, holes filled. An empty mask
// (area() == 0) when nothing stands out.
Mask silhouetteMask(const RgbaImage& image, const MaskOptions& options = {});

// Keeps the largest 8-connected component of `mask` (ties: the first in row order) and fills its holes
// (background regions not connected to the image border). Used by silhouetteMask().
void keepLargestComponent(Mask& mask);

} // namespace sylva
