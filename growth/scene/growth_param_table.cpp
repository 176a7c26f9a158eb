#include "growth_param_table.h"

#include <iterator>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace scene {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Bounds that are closed at both ends unless said otherwise.
constexpr Bounds closed(double lo, double hi) { return {lo, hi}; }
constexpr Bounds openLow(double lo, double hi) { return {lo, hi, true, false}; }
constexpr Bounds openHigh(double lo, double hi) { return {lo, hi, false, true}; }

using GP = GrowthParams;
using VP = growth::VolumeParams;

// The accessors of a row: a member of GrowthParams (`at`) or of one of its groups (`in`), and the
// member of growth::VolumeParams it becomes (`to`, `toIn`).
template <auto M>
ParamRef at(GrowthParams& g)
{
    return &(g.*M);
}
template <auto G, auto M>
ParamRef in(GrowthParams& g)
{
    return &((g.*G).*M);
}
template <auto M>
GrowthParamRef to(growth::VolumeParams& p)
{
    return &(p.*M);
}
template <auto G, auto M>
GrowthParamRef toIn(growth::VolumeParams& p)
{
    return &((p.*G).*M);
}

// The rows, in the order files list them. Bit i of ParamField is row i. The ranges are the loader's;
// the bud counts stop at 4095 because the grower spaces trunk children 4096 apart per stack volume
// (growth/grower.cpp, kChildIndexStride), and that spacing fixes every tree's seeds.
const GrowthParam kRows[] = {
    {"", "firstBuds", "branches", closed(0, 4095), closed(0, 40), true,
     at<&GP::firstBuds>, to<&VP::firstBuds>,
     "branches the trunk puts out inside this volume, drawn per trunk from [min, max]"},
    {"", "secondBuds", "branches", closed(0, 1000), closed(0, 20), true,
     at<&GP::secondBuds>, to<&VP::secondBuds>,
     "children of each first-level branch, drawn per branch from [min, max]"},
    {"branchAngle", "bottom", "degrees", closed(0, 180), closed(0, 180), false,
     in<&GP::branchAngle, &BranchAngle::bottom>, to<&VP::branchAngleBottom>,
     "angle of a child from its parent at the volume's bottom"},
    {"branchAngle", "top", "degrees", closed(0, 180), closed(0, 180), false,
     in<&GP::branchAngle, &BranchAngle::top>, to<&VP::branchAngleTop>,
     "angle of a child from its parent at the volume's top (interpolated along the axis)"},
    {"branchAngle", "jitter", "degrees", closed(0, 90), closed(0, 90), false,
     in<&GP::branchAngle, &BranchAngle::jitter>, to<&VP::branchAngleJitter>,
     "uniform +- jitter of the branch angle"},
    {"", "phyllotaxis", "degrees", closed(0, 360), closed(0, 360), false,
     at<&GP::phyllotaxis>, to<&VP::phyllotaxis>,
     "azimuth between consecutive children"},
    {"", "azimuthJitter", "degrees", closed(0, 180), closed(0, 180), false,
     at<&GP::azimuthJitter>, to<&VP::azimuthJitter>,
     "uniform +- jitter of each phyllotaxis step"},
    {"", "crownStart", "fraction", openHigh(0, 1), closed(0, 0.95), false,
     at<&GP::crownStart>, to<&VP::crownStart>,
     "fraction of the lowest volume below which the trunk is bare"},
    {"", "gravitropism", "per metre", closed(-1, 1), closed(-1, 1), false,
     at<&GP::gravitropism>, to<&VP::gravitropism>,
     "bends shoots up (> 0) or makes them droop (< 0)"},
    {"", "phototropism", "per metre", closed(0, 1), closed(0, 1), false,
     at<&GP::phototropism>, to<&VP::phototropism>,
     "bends shoots toward the light"},
    {"", "lengthRatio", "ratio", openLow(0, 2), closed(0.05, 1.5), false,
     at<&GP::lengthRatio>, to<&VP::lengthRatio>,
     "length of a child relative to its parent"},
    {"", "maxLevel", "level", closed(1, 4), closed(1, 4), false,
     at<&GP::maxLevel>, to<&VP::maxLevel>,
     "branch level below the trunk that has no children"},
    {"forces", "slope", "weight", closed(0, 10), closed(0, 3), false,
     in<&GP::forces, &Forces::slope>, to<&VP::slopeForce>,
     "k_s: pull along the volume's slope (Kim 2013, Eq. 1)"},
    {"forces", "tilt", "weight", closed(0, 10), closed(0, 3), false,
     in<&GP::forces, &Forces::tilt>, to<&VP::tiltForce>,
     "k_theta: pull along the volume's tilt"},
    {"forces", "offset", "weight", closed(0, 10), closed(0, 3), false,
     in<&GP::forces, &Forces::offset>, to<&VP::offsetForce>,
     "k_g: pull along the volume's offset from the one below"},
    {"forces", "inclination", "weight", closed(0, 10), closed(0, 3), false,
     in<&GP::forces, &Forces::inclination>, to<&VP::inclinationForce>,
     "k_i: pull along the drawn lines' inclination"},
    {"forces", "a0", "weight", openLow(0, 100), closed(0.1, 10), false,
     in<&GP::forces, &Forces::a0>, to<&VP::forceA0>,
     "a0 of the force weight 1 / (a0 + a1 * order)"},
    {"forces", "a1", "weight", closed(0, 100), closed(0, 10), false,
     in<&GP::forces, &Forces::a1>, to<&VP::forceA1>,
     "a1 of the force weight 1 / (a0 + a1 * order)"},
    {"leaves", "perBranch", "leaves", closed(0, 256), closed(0, 64), false,
     in<&GP::leaves, &Leaves::perBranch>, toIn<&VP::leaves, &growth::LeafParams::perBranch>,
     "leaves on each terminal branch"},
    {"leaves", "size", "metres", openLow(0, 5), closed(0.02, 1), false,
     in<&GP::leaves, &Leaves::size>, toIn<&VP::leaves, &growth::LeafParams::size>,
     "leaf length"},
    {"leaves", "color", "linear RGB", closed(0, 1), closed(0, 1), false,
     in<&GP::leaves, &Leaves::color>, toIn<&VP::leaves, &growth::LeafParams::color>,
     "leaf colour"},
    {"leaves", "colorJitter", "fraction", closed(0, 1), closed(0, 1), false,
     in<&GP::leaves, &Leaves::colorJitter>, toIn<&VP::leaves, &growth::LeafParams::colorJitter>,
     "relative brightness jitter of each leaf"},
    {"leaves", "perNode", "leaves", closed(1, 8), closed(1, 8), false,
     in<&GP::leaves, &Leaves::perNode>, toIn<&VP::leaves, &growth::LeafParams::perNode>,
     "leaves at each leaf node: 1 alternate or spiral, 2 opposite, more a whorl or needle spray"},
    {"leaves", "divergence", "degrees", closed(0, 360), closed(0, 360), false,
     in<&GP::leaves, &Leaves::divergence>, toIn<&VP::leaves, &growth::LeafParams::divergence>,
     "azimuth from one leaf node to the next (137.5 spiral, 180 alternate, 90 decussate)"},
    {"form", "pipeExponent", "exponent", closed(1.5, 3.5), closed(1.5, 3.5), false,
     in<&GP::form, &Form::pipeExponent>, toIn<&VP::form, &growth::FormParams::pipeExponent>,
     "Leonardo's rule: a parent's radius^e is the sum of its children's"},
    {"form", "twigRadius", "metres", openLow(0, 0.05), closed(0.001, 0.02), false,
     in<&GP::form, &Form::twigRadius>, toIn<&VP::form, &growth::FormParams::twigRadius>,
     "bark radius at a shoot's tip"},
    {"form", "flare", "fraction", closed(0, 3), closed(0, 2), false,
     in<&GP::form, &Form::flare>, toIn<&VP::form, &growth::FormParams::flare>,
     "root flare (the lowest volume's): extra radius of the trunk's foot"},
    {"form", "whorl", "branches", closed(0, 12), closed(0, 8), false,
     in<&GP::form, &Form::whorl>, toIn<&VP::form, &growth::FormParams::whorl>,
     "trunk branches per whorl; 0 or 1: one at a time"},
    {"form", "droop", "per metre", closed(0, 2), closed(0, 1), false,
     in<&GP::form, &Form::droop>, toIn<&VP::form, &growth::FormParams::droop>,
     "how far the lower branches sag toward their tips"},
};
static_assert(std::size(kRows) == kGrowthParamCount, "one ParamField bit per row");

float toRadiansIf(bool degrees, double v) { return degrees ? float(v * (kPi / 180.0)) : float(v); }

struct KeyLists {
    std::vector<std::string_view> top;
    std::vector<std::pair<std::string_view, std::vector<std::string_view>>> groups;
};

const KeyLists& keyLists()
{
    static const KeyLists lists = [] {
        KeyLists l;
        for (const GrowthParam& row : kRows) {
            std::string_view top = row.group.empty() ? row.key : row.group;
            if (l.top.empty() || l.top.back() != top)
                l.top.push_back(top);
            if (row.group.empty())
                continue;
            if (l.groups.empty() || l.groups.back().first != row.group)
                l.groups.push_back({row.group, {}});
            l.groups.back().second.push_back(row.key);
        }
        return l;
    }();
    return lists;
}

} // namespace

std::string GrowthParam::pointer() const
{
    std::string p;
    if (!group.empty())
        p.append("/").append(group);
    return p.append("/").append(key);
}

uint32_t GrowthParam::bit() const { return 1u << uint32_t(this - kRows); }

ConstParamRef GrowthParam::get(const GrowthParams& g) const
{
    // The one accessor serves reads too; nothing is written through it here.
    return std::visit([](auto* p) -> ConstParamRef { return p; }, member(const_cast<GrowthParams&>(g)));
}

ConstParamRef GrowthParam::defaultValue() const
{
    static const GrowthParams defaults;
    return get(defaults);
}

bool GrowthParam::same(const GrowthParams& a, const GrowthParams& b) const
{
    return std::visit([&](auto* x) { return *x == *std::get<decltype(x)>(get(b)); }, get(a));
}

void GrowthParam::copy(GrowthParams& to, const GrowthParams& from) const
{
    std::visit([&](auto* x) { *x = *std::get<std::remove_pointer_t<decltype(x)> const*>(get(from)); }, member(to));
}

void GrowthParam::toGrowth(const GrowthParams& from, growth::VolumeParams& to) const
{
    const bool degrees = unit == "degrees";
    std::visit(
        [&](auto* src, auto* dst) {
            using S = std::remove_const_t<std::remove_pointer_t<decltype(src)>>;
            using D = std::remove_pointer_t<decltype(dst)>;
            if constexpr (std::is_same_v<S, double> && std::is_same_v<D, float>)
                *dst = toRadiansIf(degrees, *src);
            else if constexpr (std::is_same_v<S, Range> && std::is_same_v<D, float>)
                *dst = toRadiansIf(degrees, src->min);
            else if constexpr (std::is_same_v<S, int> && std::is_same_v<D, int>)
                *dst = *src;
            else if constexpr (std::is_same_v<S, IntRange> && std::is_same_v<D, growth::IntRange>)
                *dst = {src->min, src->max};
            else if constexpr (std::is_same_v<S, Vec3> && std::is_same_v<D, glm::vec3>)
                *dst = {float((*src)[0]), float((*src)[1]), float((*src)[2])};
            else
                throw std::logic_error("growth parameter " + pointer() + ": its two members do not match");
        },
        get(from), grower(to));
}

std::span<const GrowthParam> growthParams() { return kRows; }

const GrowthParam* findGrowthParam(std::string_view pointer)
{
    for (const GrowthParam& row : kRows)
        if (row.pointer() == pointer)
            return &row;
    return nullptr;
}

std::span<const std::string_view> growthKeys() { return keyLists().top; }

std::span<const std::string_view> growthGroupKeys(std::string_view group)
{
    for (const auto& [name, keys] : keyLists().groups)
        if (name == group)
            return keys;
    return {};
}

} // namespace scene
