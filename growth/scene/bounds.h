// An interval of allowed values with each end open or closed: what the loader checks a number against,
// and what the growth-parameter table gives each parameter.
#pragma once

#include <cstdio>
#include <string>

namespace scene {

namespace detail {

// A number as the loader's messages print it.
inline std::string num(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.15g", v);
    return buf;
}

} // namespace detail

struct Bounds {
    double lo = 0;
    double hi = 0;
    bool loOpen = false;
    bool hiOpen = false;

    bool contains(double v) const { return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi); }
    // "[lo, hi]", "(lo, hi]", ... as the loader's messages print it.
    std::string text() const
    {
        // Appended piece by piece: GCC 12 warns (-Wrestrict) on "(" + std::string&& when inlined.
        std::string s(loOpen ? "(" : "[");
        s += detail::num(lo);
        s += ", ";
        s += detail::num(hi);
        s += hiOpen ? ")" : "]";
        return s;
    }
};

} // namespace scene
