// A binary coverage raster for orthographic silhouettes (docs/growth_model.md, "Crown fill"): a grid of
// square pixels over a 2D rectangle, each pixel covered when its centre lies inside a filled triangle.
// Point sampling at pixel centres, so a triangle's pixel count converges to its area / pixel^2 and a
// pixel is never half covered.
#pragma once

#include <glm/vec2.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace growth {

class CoverageRaster {
public:
    // Pixels of side `pixel` metres covering [min, max] (at least one pixel each way). The grid starts
    // at `min`: pixel (x, y) has its centre at min + (x + 0.5, y + 0.5) * pixel.
    CoverageRaster(glm::vec2 min, glm::vec2 max, float pixel);

    // Covers every pixel whose centre lies inside or on the edge of triangle abc (either winding).
    // A degenerate triangle covers nothing.
    void fillTriangle(glm::vec2 a, glm::vec2 b, glm::vec2 c);

    int width() const { return width_; }
    int height() const { return height_; }
    float pixel() const { return pixel_; }
    glm::vec2 center(int x, int y) const;
    bool covered(int x, int y) const { return bits_[size_t(y) * size_t(width_) + size_t(x)] != 0; }
    size_t coveredCount() const;

private:
    glm::vec2 min_;
    float pixel_;
    int width_;
    int height_;
    std::vector<uint8_t> bits_;
};

} // namespace growth
