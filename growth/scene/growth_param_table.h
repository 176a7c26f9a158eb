// The growth parameters of a volume (scene::GrowthParams), one row each: the one place that says what
// each parameter is called in a file, its unit, the values it may take, what it means and which member
// of GrowthParams (and of growth::VolumeParams) it sets. The loader, the saver, edit commands and their
// JSON form, expansion and the window's sliders all walk this table, so a new parameter is one row
// here, its member in GrowthParams (scene.h, whose initializer is its default) and its use in the
// grower. docs/walkthroughs/add_growth_parameter.md walks through it; docs/growth_model.md explains
// the parameters themselves.
#pragma once

#include "bounds.h"
#include "scene.h"

#include "growth/volume.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>

namespace scene {

// Which growth parameters a SetVolumeParams command sets: bit i is row i of growthParams() (the
// table's test checks that each row names its own bit).
enum class ParamField : uint32_t {
    FirstBuds = 1u << 0,
    SecondBuds = 1u << 1,
    BranchAngleBottom = 1u << 2,
    BranchAngleTop = 1u << 3,
    BranchAngleJitter = 1u << 4,
    Phyllotaxis = 1u << 5,
    AzimuthJitter = 1u << 6,
    CrownStart = 1u << 7,
    Gravitropism = 1u << 8,
    Phototropism = 1u << 9,
    LengthRatio = 1u << 10,
    MaxLevel = 1u << 11,
    ForceSlope = 1u << 12,
    ForceTilt = 1u << 13,
    ForceOffset = 1u << 14,
    ForceInclination = 1u << 15,
    ForceA0 = 1u << 16,
    ForceA1 = 1u << 17,
    LeavesPerBranch = 1u << 18,
    LeavesSize = 1u << 19,
    LeavesColor = 1u << 20,
    LeavesColorJitter = 1u << 21,
    LeavesPerNode = 1u << 22,
    LeavesDivergence = 1u << 23,
    FormPipeExponent = 1u << 24,
    FormTwigRadius = 1u << 25,
    FormFlare = 1u << 26,
    FormWhorl = 1u << 27,
    FormDroop = 1u << 28,
};
inline constexpr size_t kGrowthParamCount = 29;
inline constexpr uint32_t kAllParamFields = (1u << kGrowthParamCount) - 1;

constexpr uint32_t operator|(ParamField a, ParamField b) { return uint32_t(a) | uint32_t(b); }
constexpr uint32_t operator|(uint32_t a, ParamField b) { return a | uint32_t(b); }

// The member a row sets; its type is the row's kind. Range: a [min, max] drawn per tree in a species'
// volume template, a single number in an explicit volume (min == max).
using ParamRef = std::variant<double*, int*, IntRange*, Range*, Vec3*>;
using ConstParamRef = std::variant<const double*, const int*, const IntRange*, const Range*, const Vec3*>;

// The member of growth::VolumeParams a row becomes (degrees become radians, doubles floats).
using GrowthParamRef = std::variant<float*, int*, growth::IntRange*, glm::vec3*>;

struct GrowthParam {
    std::string_view group;       // "" at the top of the parameters, else the object holding the key
    std::string_view key;         // e.g. "bottom" in "branchAngle"
    std::string_view unit;        // "degrees" (converted to radians for the grower), "metres", ...
    Bounds bounds;                // what the loader accepts, for every number of the row (both ends of a
                                  // range, each component of a Vec3)
    Bounds typical;               // the sub-range the window's sliders offer
    bool withinBudget = false;    // max must not exceed the scene's branch budget
    ParamRef (*member)(GrowthParams&);
    GrowthParamRef (*grower)(growth::VolumeParams&);
    std::string_view description; // one line, for the window and the docs

    std::string pointer() const;  // the JSON pointer below a volume: "/branchAngle/bottom"
    uint32_t bit() const;         // its ParamField bit
    ConstParamRef get(const GrowthParams& g) const;
    ConstParamRef defaultValue() const; // the member's initializer in scene.h
    bool same(const GrowthParams& a, const GrowthParams& b) const;
    void copy(GrowthParams& to, const GrowthParams& from) const;
    // Writes this row of `from` into `to`, as the grower takes it (a Range: its min).
    void toGrowth(const GrowthParams& from, growth::VolumeParams& to) const;
};

// Every row, in file order (the order the saver writes and the loader reports).
std::span<const GrowthParam> growthParams();

// The row at a pointer below a volume ("/forces/a0"), or nullptr.
const GrowthParam* findGrowthParam(std::string_view pointer);

// The top-level keys (a row's key or group, each once) and the keys of one group, in table order.
std::span<const std::string_view> growthKeys();
std::span<const std::string_view> growthGroupKeys(std::string_view group);

} // namespace scene
