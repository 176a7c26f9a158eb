// Private to sylva_scene: typed, error-reporting reads of the strict DOM (json_strict.h) for the loaders.
//
// Every read reports its own problem (file, JSON pointer, reason) and returns false when the value is
// unusable; callers then keep their default and go on, so one pass finds every error.
#pragma once

#include "json_strict.h"
#include "scene.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace scene::detail {

inline std::string num(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.15g", v);
    return buf;
}

struct Bounds {
    double lo;
    double hi;
    bool loOpen = false;
    bool hiOpen = false;

    bool contains(double v) const
    {
        return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
    std::string text() const
    {
        // Appended piece by piece: GCC 12 warns (-Wrestrict) on "(" + std::string&& when inlined.
        std::string s(loOpen ? "(" : "[");
        s += num(lo);
        s += ", ";
        s += num(hi);
        s += hiOpen ? ")" : "]";
        return s;
    }
};

inline constexpr double kLocalExtent = 1000;    // tree-local coordinates, metres
inline constexpr double kWorldExtent = 1000000; // world coordinates, metres

inline constexpr Bounds kUnit = {0, 1};
inline constexpr Bounds kLocal = {-kLocalExtent, kLocalExtent};
inline constexpr Bounds kWorld = {-kWorldExtent, kWorldExtent};
inline constexpr Bounds kWidth = {0, 200};

inline std::string key(const std::string& ptr, std::string_view k) { return ptr + "/" + escapePointer(k); }
inline std::string idx(const std::string& ptr, size_t i) { return ptr + "/" + std::to_string(i); }

class Reader {
public:
    Reader(std::string file, std::vector<LoadError>& errors) : file_(std::move(file)), errors_(errors) {}

    const std::string& file() const { return file_; }

    void error(const std::string& ptr, std::string reason) { errors_.push_back({file_, ptr, std::move(reason)}); }

    void wrongType(const Json& j, const std::string& ptr, const char* expected)
    {
        error(ptr, std::string("expected ") + expected + ", got " + j.type_name());
    }

    // Checks that j is an object whose keys are all in `allowed` (each unknown key is an error).
    bool object(const Json& j, const std::string& ptr, std::initializer_list<std::string_view> allowed,
                std::initializer_list<std::string_view> alsoAllowed = {})
    {
        if (!j.is_object()) {
            wrongType(j, ptr, "an object");
            return false;
        }
        for (const auto& [k, v] : j.items()) {
            bool known = false;
            for (std::string_view a : allowed)
                known = known || a == k;
            for (std::string_view a : alsoAllowed)
                known = known || a == k;
            if (!known)
                error(key(ptr, k), "unknown key \"" + k + "\"");
        }
        return true;
    }

    bool number(const Json& j, const std::string& ptr, Bounds b, double& out)
    {
        if (!j.is_number()) {
            wrongType(j, ptr, "a number");
            return false;
        }
        double v = j.get<double>();
        if (!std::isfinite(v) || !b.contains(v)) {
            error(ptr, "must be in " + b.text() + ", got " + num(v));
            return false;
        }
        out = v;
        return true;
    }

    bool integer(const Json& j, const std::string& ptr, int64_t lo, int64_t hi, int64_t& out)
    {
        if (!j.is_number_integer()) {
            if (j.is_number())
                error(ptr, "must be an integer, got " + num(j.get<double>()));
            else
                wrongType(j, ptr, "an integer");
            return false;
        }
        bool big = j.is_number_unsigned() && j.get<uint64_t>() > uint64_t(std::numeric_limits<int64_t>::max());
        int64_t v = big ? std::numeric_limits<int64_t>::max() : j.get<int64_t>();
        if (big || v < lo || v > hi) {
            error(ptr, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                           (j.is_number_unsigned() ? std::to_string(j.get<uint64_t>()) : std::to_string(v)));
            return false;
        }
        out = v;
        return true;
    }

    bool integer(const Json& j, const std::string& ptr, int lo, int hi, int& out)
    {
        int64_t v = 0;
        if (!integer(j, ptr, int64_t(lo), int64_t(hi), v))
            return false;
        out = int(v);
        return true;
    }

    bool u64(const Json& j, const std::string& ptr, uint64_t& out)
    {
        if (!j.is_number_unsigned()) {
            if (j.is_number_integer())
                error(ptr, "must be a non-negative integer, got " + std::to_string(j.get<int64_t>()));
            else if (j.is_number())
                error(ptr, "must be an integer in [0, 2^64 - 1], got " + num(j.get<double>()));
            else
                wrongType(j, ptr, "an unsigned integer");
            return false;
        }
        out = j.get<uint64_t>();
        return true;
    }

    bool u32(const Json& j, const std::string& ptr, uint32_t& out)
    {
        int64_t v = 0;
        if (!integer(j, ptr, int64_t(0), int64_t(std::numeric_limits<uint32_t>::max()), v))
            return false;
        out = uint32_t(v);
        return true;
    }

    bool string(const Json& j, const std::string& ptr, std::string& out)
    {
        if (!j.is_string()) {
            wrongType(j, ptr, "a string");
            return false;
        }
        out = j.get<std::string>();
        return true;
    }

    template <size_t N>
    bool vec(const Json& j, const std::string& ptr, Bounds b, std::array<double, N>& out)
    {
        if (!j.is_array() || j.size() != N) {
            if (j.is_array())
                error(ptr, "expected an array of " + std::to_string(N) + " numbers, got " + std::to_string(j.size()) +
                               " elements");
            else
                wrongType(j, ptr, N == 2 ? "an array of 2 numbers" : "an array of 3 numbers");
            return false;
        }
        std::array<double, N> v{};
        bool ok = true;
        for (size_t i = 0; i < N; ++i)
            ok = number(j[i], idx(ptr, i), b, v[i]) && ok;
        if (ok)
            out = v;
        return ok;
    }

    // A number or [min, max] with min <= max.
    bool range(const Json& j, const std::string& ptr, Bounds b, Range& out)
    {
        if (j.is_number()) {
            double v = 0;
            if (!number(j, ptr, b, v))
                return false;
            out = {v, v};
            return true;
        }
        if (!j.is_array() || j.size() != 2) {
            if (j.is_array())
                error(ptr, "expected a number or [min, max], got " + std::to_string(j.size()) + " elements");
            else
                wrongType(j, ptr, "a number or [min, max]");
            return false;
        }
        Range r;
        bool ok = number(j[0], idx(ptr, 0), b, r.min);
        ok = number(j[1], idx(ptr, 1), b, r.max) && ok;
        if (ok && r.min > r.max) {
            error(ptr, "min " + num(r.min) + " is above max " + num(r.max));
            return false;
        }
        if (ok)
            out = r;
        return ok;
    }

    bool intRange(const Json& j, const std::string& ptr, int lo, int hi, IntRange& out)
    {
        if (j.is_number()) {
            int v = 0;
            if (!integer(j, ptr, lo, hi, v))
                return false;
            out = {v, v};
            return true;
        }
        if (!j.is_array() || j.size() != 2) {
            if (j.is_array())
                error(ptr, "expected an integer or [min, max], got " + std::to_string(j.size()) + " elements");
            else
                wrongType(j, ptr, "an integer or [min, max]");
            return false;
        }
        IntRange r;
        bool ok = integer(j[0], idx(ptr, 0), lo, hi, r.min);
        ok = integer(j[1], idx(ptr, 1), lo, hi, r.max) && ok;
        if (ok && r.min > r.max) {
            error(ptr, "min " + std::to_string(r.min) + " is above max " + std::to_string(r.max));
            return false;
        }
        if (ok)
            out = r;
        return ok;
    }

    // Calls read(value, pointer) when obj has key k; reports "required" when it has not and must.
    template <class F>
    bool field(const Json& obj, const std::string& ptr, std::string_view k, bool required, F&& read)
    {
        auto it = obj.find(std::string(k));
        if (it == obj.end()) {
            if (required)
                error(key(ptr, k), "required");
            return !required;
        }
        return read(*it, key(ptr, k));
    }

    bool optNumber(const Json& obj, const std::string& ptr, std::string_view k, Bounds b, double& out)
    {
        return field(obj, ptr, k, false, [&](const Json& v, const std::string& p) { return number(v, p, b, out); });
    }

private:
    std::string file_;
    std::vector<LoadError>& errors_;
};

} // namespace scene::detail
