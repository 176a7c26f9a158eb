#include "branch_axis.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace sketch {
namespace {

// The segment holding normalized arc length t, and the fraction along it.
struct Locus {
    size_t segment = 0;
    double u = 0;
};

Locus locate(const Axis& a, double t)
{
    const size_t n = a.points.size();
    if (n < 2)
        return {};
    double s = std::clamp(t, 0.0, 1.0) * a.length();
    size_t i = size_t(std::upper_bound(a.arc.begin(), a.arc.end(), s) - a.arc.begin());
    i = std::clamp<size_t>(i, 1, n - 1) - 1;
    double span = a.arc[i + 1] - a.arc[i];
    return {i, span > 0 ? std::clamp((s - a.arc[i]) / span, 0.0, 1.0) : 0.0};
}

glm::dvec3 safeNormalize(glm::dvec3 v, glm::dvec3 fallback)
{
    double l = glm::length(v);
    return l > 1e-12 ? v / l : fallback;
}

glm::dvec3 baseNormal(glm::dvec3 tangent)
{
    glm::dvec3 ref = std::fabs(tangent.y) < 0.99 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    return glm::normalize(ref - glm::dot(ref, tangent) * tangent);
}

template <class V>
std::vector<V> resampleAny(const std::vector<V>& line, int n)
{
    std::vector<V> out;
    if (line.empty())
        return out;
    std::vector<double> arc(line.size(), 0.0);
    for (size_t i = 1; i < line.size(); ++i)
        arc[i] = arc[i - 1] + glm::length(line[i] - line[i - 1]);
    out.reserve(size_t(n));
    size_t j = 0;
    for (int k = 0; k < n; ++k) {
        double s = arc.back() * double(k) / double(n - 1);
        while (j + 2 < line.size() && arc[j + 1] < s)
            ++j;
        if (line.size() == 1) {
            out.push_back(line[0]);
            continue;
        }
        double span = arc[j + 1] - arc[j];
        double u = span > 0 ? std::clamp((s - arc[j]) / span, 0.0, 1.0) : 0.0;
        out.push_back(line[j] + u * (line[j + 1] - line[j]));
    }
    out.front() = line.front();
    out.back() = line.back();
    return out;
}

} // namespace

Axis axisOf(const Outline& o)
{
    Axis a;
    const size_t n = std::min(o.left.size(), o.right.size());
    a.points.resize(n);
    a.radius.resize(n);
    a.arc.resize(n);
    for (size_t i = 0; i < n; ++i) {
        a.points[i] = 0.5 * (o.left[i] + o.right[i]);
        a.radius[i] = 0.5 * glm::length(o.left[i] - o.right[i]);
        a.arc[i] = i == 0 ? 0.0 : a.arc[i - 1] + glm::length(a.points[i] - a.points[i - 1]);
    }
    return a;
}

glm::dvec3 pointAt(const Axis& a, double t)
{
    if (a.points.size() < 2)
        return a.points.empty() ? glm::dvec3(0) : a.points[0];
    Locus l = locate(a, t);
    return a.points[l.segment] + l.u * (a.points[l.segment + 1] - a.points[l.segment]);
}

double radiusAt(const Axis& a, double t)
{
    if (a.points.size() < 2)
        return a.radius.empty() ? 0.0 : a.radius[0];
    Locus l = locate(a, t);
    return a.radius[l.segment] + l.u * (a.radius[l.segment + 1] - a.radius[l.segment]);
}

glm::dvec3 tangentAt(const Axis& a, double t)
{
    if (a.points.size() < 2)
        return {0, 1, 0};
    Locus l = locate(a, t);
    return safeNormalize(a.points[l.segment + 1] - a.points[l.segment], {0, 1, 0});
}

glm::dvec3 baseDirection(const Axis& a)
{
    if (a.points.size() < 2)
        return {0, 1, 0};
    return safeNormalize(pointAt(a, 0.2) - a.points[0], tangentAt(a, 0));
}

Frame frameAt(const Axis& a, double t)
{
    Frame f;
    f.origin = pointAt(a, t);
    glm::dvec3 tangent = tangentAt(a, 0);
    glm::dvec3 normal = baseNormal(tangent);
    if (a.points.size() >= 2) {
        Locus l = locate(a, t);
        for (size_t i = 1; i <= l.segment; ++i) {
            glm::dvec3 next = safeNormalize(a.points[i + 1] - a.points[i], tangent);
            glm::dvec3 p = normal - glm::dot(normal, next) * next;
            normal = safeNormalize(p, baseNormal(next));
            tangent = next;
        }
    }
    f.basis = glm::dmat3(tangent, normal, glm::cross(tangent, normal));
    return f;
}

glm::dvec3 Similarity::apply(glm::dvec3 p) const
{
    return to.origin + scale * (to.basis * (glm::transpose(from.basis) * (p - from.origin)));
}

Outline transformed(const Outline& o, const Similarity& map)
{
    Outline out;
    out.left.reserve(o.left.size());
    out.right.reserve(o.right.size());
    for (glm::dvec3 p : o.left)
        out.left.push_back(map.apply(p));
    for (glm::dvec3 p : o.right)
        out.right.push_back(map.apply(p));
    return out;
}

void moveBaseTo(Outline& o, glm::dvec3 base)
{
    if (o.left.empty() || o.right.empty())
        return;
    const glm::dvec3 shift = base - 0.5 * (o.left[0] + o.right[0]);
    for (glm::dvec3& p : o.left)
        p += shift;
    for (glm::dvec3& p : o.right)
        p += shift;
}

std::vector<glm::dvec2> resample(const std::vector<glm::dvec2>& stroke, int n) { return resampleAny(stroke, n); }
std::vector<glm::dvec3> resample(const std::vector<glm::dvec3>& line, int n) { return resampleAny(line, n); }

double lengthOf(const std::vector<glm::dvec2>& stroke)
{
    double s = 0;
    for (size_t i = 1; i < stroke.size(); ++i)
        s += glm::length(stroke[i] - stroke[i - 1]);
    return s;
}

Nearest nearestOnPolyline(const std::vector<glm::dvec2>& line, glm::dvec2 p)
{
    Nearest best;
    if (line.empty())
        return best;
    if (line.size() == 1)
        return {0, glm::length(p - line[0])};
    double total = lengthOf(line), arc = 0;
    for (size_t i = 0; i + 1 < line.size(); ++i) {
        glm::dvec2 d = line[i + 1] - line[i];
        double len2 = glm::dot(d, d), len = std::sqrt(len2);
        double u = len2 > 0 ? std::clamp(glm::dot(p - line[i], d) / len2, 0.0, 1.0) : 0.0;
        double dist = glm::length(p - (line[i] + u * d));
        if (dist < best.distance)
            best = {total > 0 ? (arc + u * len) / total : 0.0, dist, i, u};
        arc += len;
    }
    return best;
}

Outline truncated(const Outline& o, double cut)
{
    const size_t k = size_t(std::floor(cut));
    const double u = cut - double(k);
    Outline out;
    out.left.assign(o.left.begin(), o.left.begin() + long(k) + 1);
    out.right.assign(o.right.begin(), o.right.begin() + long(k) + 1);
    if (u > 1e-9 && k + 1 < o.left.size()) {
        out.left.push_back(o.left[k] + u * (o.left[k + 1] - o.left[k]));
        out.right.push_back(o.right[k] + u * (o.right[k + 1] - o.right[k]));
    }
    return out;
}

double sampleAt(const Axis& a, double t)
{
    if (a.points.size() < 2)
        return 0;
    Locus l = locate(a, t);
    return double(l.segment) + l.u;
}

double arcAtSample(const Axis& a, size_t segment, double u)
{
    if (a.points.size() < 2 || a.length() <= 0)
        return 0;
    segment = std::min(segment, a.points.size() - 2);
    return (a.arc[segment] + u * (a.arc[segment + 1] - a.arc[segment])) / a.length();
}

} // namespace sketch
