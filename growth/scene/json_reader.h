// Private to sylva_scene: typed, error-reporting reads of the strict DOM (json_strict.h) for the loaders.
//
// Every read reports its own problem (file, JSON pointer, reason) and returns false when the value is
// unusable; callers then keep their default and go on, so one pass finds every error.
#pragma once

#include "bounds.h"
#include "json_strict.h"
#include "scene.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace scene::detail {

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
    size_t errorCount() const { return errors_.size(); }

    void error(const std::string& ptr, std::string reason) { addError(errors_, {file_, ptr, std::move(reason)}); }

    void wrongType(const Json& j, const std::string& ptr, const char* expected)
    {
        error(ptr, std::string("expected ") + expected + ", got " + j.type_name());
    }

    // Checks that j is an object whose keys are all in `allowed` (each unknown key is an error).
    bool object(const Json& j, const std::string& ptr, std::initializer_list<std::string_view> allowed,
                std::span<const std::string_view> alsoAllowed = {})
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
        auto one = [&](const Json& x, const std::string& p, double& v) { return number(x, p, b, v); };
        return minMax(j, ptr, "a number", one, out);
    }

    // An integer or [min, max] with min <= max, both in [lo, hi].
    bool intRange(const Json& j, const std::string& ptr, int lo, int hi, IntRange& out)
    {
        auto one = [&](const Json& x, const std::string& p, int& v) { return integer(x, p, lo, hi, v); };
        return minMax(j, ptr, "an integer", one, out);
    }

    // An array of 1 to `most` elements: "`owner` has 1 to `most` `what`".
    bool array(const Json& j, const std::string& ptr, const char* owner, size_t most, const char* what)
    {
        if (!j.is_array()) {
            wrongType(j, ptr, (std::string("an array of ") + what).c_str());
            return false;
        }
        if (j.empty() || j.size() > most) {
            error(ptr, std::string(owner) + " has 1 to " + std::to_string(most) + " " + what + ", got " +
                           std::to_string(j.size()));
            return false;
        }
        return true;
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

    // Sets `out` when obj has key k and read(value, pointer, T&) accepts it.
    template <class T, class F>
    bool optional(const Json& obj, const std::string& ptr, std::string_view k, std::optional<T>& out, F&& read)
    {
        return field(obj, ptr, k, false, [&](const Json& v, const std::string& p) {
            T x{};
            if (!read(v, p, x))
                return false;
            out = x;
            return true;
        });
    }

    bool optU64(const Json& obj, const std::string& ptr, std::string_view k, std::optional<uint64_t>& out)
    {
        return optional(obj, ptr, k, out, [&](const Json& v, const std::string& p, uint64_t& x) { return u64(v, p, x); });
    }

    bool optNumber(const Json& obj, const std::string& ptr, std::string_view k, Bounds b, std::optional<double>& out)
    {
        return optional(obj, ptr, k, out, [&](const Json& v, const std::string& p, double& x) { return number(v, p, b, x); });
    }

    bool optNumber(const Json& obj, const std::string& ptr, std::string_view k, Bounds b, double& out)
    {
        return field(obj, ptr, k, false, [&](const Json& v, const std::string& p) { return number(v, p, b, out); });
    }

private:
    static std::string text(double v) { return num(v); }
    static std::string text(int v) { return std::to_string(v); }

    // One value (given as a bare `what`) or [min, max], each read by one(json, pointer, value).
    template <class T, class ReadOne>
    bool minMax(const Json& j, const std::string& ptr, const char* what, ReadOne&& one, MinMax<T>& out)
    {
        if (j.is_number()) {
            T v{};
            if (!one(j, ptr, v))
                return false;
            out = {v, v};
            return true;
        }
        const std::string expected = std::string(what) + " or [min, max]";
        if (!j.is_array() || j.size() != 2) {
            if (j.is_array())
                error(ptr, "expected " + expected + ", got " + std::to_string(j.size()) + " elements");
            else
                wrongType(j, ptr, expected.c_str());
            return false;
        }
        MinMax<T> r;
        bool ok = one(j[0], idx(ptr, 0), r.min);
        ok = one(j[1], idx(ptr, 1), r.max) && ok;
        if (ok && r.min > r.max) {
            error(ptr, "min " + text(r.min) + " is above max " + text(r.max));
            return false;
        }
        if (ok)
            out = r;
        return ok;
    }

    std::string file_;
    std::vector<LoadError>& errors_;
};

} // namespace scene::detail
