#include "shape_ratio.h"

#include <algorithm>
#include <cmath>

namespace sketch {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct ShapeRow {
    CrownShape shape;
    const char* name;
    double (*ratio)(double r);
};

// The formulas as Weber and Penn give them (Arbaro and Blender Sapling differ for some shapes).
constexpr ShapeRow kShapes[kCrownShapeCount] = {
    {CrownShape::Conical, "conical", [](double r) { return 0.2 + 0.8 * r; }},
    {CrownShape::Spherical, "spherical", [](double r) { return 0.2 + 0.8 * std::sin(kPi * r); }},
    {CrownShape::Hemispherical, "hemispherical", [](double r) { return 0.2 + 0.8 * std::sin(0.5 * kPi * r); }},
    {CrownShape::Cylindrical, "cylindrical", [](double) { return 1.0; }},
    {CrownShape::TaperedCylindrical, "taperedCylindrical", [](double r) { return 0.5 + 0.5 * r; }},
    {CrownShape::Flame, "flame", [](double r) { return r <= 0.7 ? r / 0.7 : (1 - r) / 0.3; }},
    {CrownShape::InverseConical, "inverseConical", [](double r) { return 1 - 0.8 * r; }},
    {CrownShape::TendFlame, "tendFlame",
     [](double r) { return r <= 0.7 ? 0.5 + 0.5 * r / 0.7 : 0.5 + 0.5 * (1 - r) / 0.3; }},
};

} // namespace

double shapeRatio(CrownShape shape, double r)
{
    return kShapes[int(shape)].ratio(std::clamp(r, 0.0, 1.0));
}

const char* shapeName(CrownShape shape) { return kShapes[int(shape)].name; }

std::optional<CrownShape> shapeFromName(std::string_view name)
{
    for (const ShapeRow& row : kShapes)
        if (name == row.name)
            return row.shape;
    return std::nullopt;
}

CrownShape nextShape(CrownShape shape) { return CrownShape((int(shape) + 1) % kCrownShapeCount); }

} // namespace sketch
