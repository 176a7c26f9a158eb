#include "coverage_raster.h"

#include <algorithm>
#include <cmath>

namespace growth {

CoverageRaster::CoverageRaster(glm::vec2 min, glm::vec2 max, float pixel)
    : min_(min), pixel_(pixel),
      width_(std::max(1, int(std::ceil((max.x - min.x) / pixel)))),
      height_(std::max(1, int(std::ceil((max.y - min.y) / pixel)))),
      bits_(size_t(width_) * size_t(height_), 0)
{
}

glm::vec2 CoverageRaster::center(int x, int y) const
{
    return min_ + (glm::vec2(float(x), float(y)) + 0.5f) * pixel_;
}

void CoverageRaster::fillTriangle(glm::vec2 a, glm::vec2 b, glm::vec2 c)
{
    // Edge functions in double, in pixel units, so a shared edge gives both triangles the same sign
    // test and the result does not depend on the tree's distance from the origin.
    auto toPixels = [&](glm::vec2 p) { return glm::dvec2((p - min_) / pixel_) - 0.5; };
    glm::dvec2 p0 = toPixels(a), p1 = toPixels(b), p2 = toPixels(c);
    double area = (p1.x - p0.x) * (p2.y - p0.y) - (p1.y - p0.y) * (p2.x - p0.x);
    if (!(std::fabs(area) > 1e-12))
        return;
    if (area < 0)
        std::swap(p1, p2);
    int x0 = std::max(0, int(std::ceil(std::min({p0.x, p1.x, p2.x}))));
    int x1 = std::min(width_ - 1, int(std::floor(std::max({p0.x, p1.x, p2.x}))));
    int y0 = std::max(0, int(std::ceil(std::min({p0.y, p1.y, p2.y}))));
    int y1 = std::min(height_ - 1, int(std::floor(std::max({p0.y, p1.y, p2.y}))));
    auto edge = [](glm::dvec2 u, glm::dvec2 v, double x, double y) { return (v.x - u.x) * (y - u.y) - (v.y - u.y) * (x - u.x); };
    for (int y = y0; y <= y1; ++y) {
        uint8_t* row = bits_.data() + size_t(y) * size_t(width_);
        for (int x = x0; x <= x1; ++x)
            if (edge(p0, p1, x, y) >= 0 && edge(p1, p2, x, y) >= 0 && edge(p2, p0, x, y) >= 0)
                row[x] = 1;
    }
}

size_t CoverageRaster::coveredCount() const
{
    return size_t(std::count(bits_.begin(), bits_.end(), uint8_t(1)));
}

} // namespace growth
