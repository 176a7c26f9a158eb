#include "growth/scene/tile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

namespace scene {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The inner edge `k` of `cells` along a side of `size` centred on 0; the outer ones are infinite.
double edge(double size, uint32_t k, uint32_t cells)
{
    if (k == 0)
        return -kInfinity;
    if (k == cells)
        return kInfinity;
    return -size / 2 + size * double(k) / double(cells);
}

bool parseUnsigned(std::string_view s, uint64_t& out)
{
    if (s.empty() || s.size() > 12)
        return false;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && end == s.data() + s.size();
}

std::vector<std::string_view> split(std::string_view s, char separator)
{
    std::vector<std::string_view> parts;
    size_t start = 0;
    for (size_t i = 0; i <= s.size(); ++i) {
        if (i == s.size() || s[i] == separator) {
            parts.push_back(s.substr(start, i - start));
            start = i + 1;
        }
    }
    return parts;
}

std::optional<TileChoice> parseIndex(std::string_view index, std::string_view count, std::string& error)
{
    uint64_t i = 0, n = 0;
    if (!parseUnsigned(index, i) || !parseUnsigned(count, n) || n == 0 || n > kMaxTiles) {
        error = "expected I/N with whole numbers 0 <= I < N <= " + std::to_string(kMaxTiles);
        return std::nullopt;
    }
    if (i >= n) {
        error = "tile " + std::to_string(i) + " of " + std::to_string(n) + ": tiles are numbered 0 to " +
                std::to_string(n - 1);
        return std::nullopt;
    }
    return TileChoice{uint32_t(i), uint32_t(n), {}};
}

std::optional<TileChoice> parseRect(const std::vector<std::string_view>& parts, std::string& error)
{
    double v[4];
    for (int k = 0; k < 4; ++k) {
        auto [end, ec] = std::from_chars(parts[k].data(), parts[k].data() + parts[k].size(), v[k]);
        if (parts[k].empty() || ec != std::errc() || end != parts[k].data() + parts[k].size() || !std::isfinite(v[k])) {
            error = "expected X0,Z0,X1,Z1 as four finite numbers of metres";
            return std::nullopt;
        }
    }
    const TileRect rect{v[0], v[1], v[2], v[3]};
    if (rect.empty()) {
        error = "the rectangle X0,Z0,X1,Z1 needs X0 < X1 and Z0 < Z1";
        return std::nullopt;
    }
    return TileChoice{0, 0, rect};
}

} // namespace

TileGrid tileGrid(const Terrain& terrain, uint32_t count)
{
    // The divisor pair whose cells' aspect ratio on the terrain is nearest 1.
    TileGrid best{count, 1};
    double bestSkew = kInfinity;
    const double sizeX = terrain.size[0], sizeZ = terrain.size[1];
    for (uint32_t columns = 1; columns <= count; ++columns) {
        if (count % columns != 0)
            continue;
        const uint32_t rows = count / columns;
        const double skew = std::abs(std::log((sizeX / columns) / (sizeZ / rows)));
        if (skew < bestSkew) {
            bestSkew = skew;
            best = {columns, rows};
        }
    }
    return best;
}

TileRect gridTile(const Terrain& terrain, uint32_t index, uint32_t count)
{
    const TileGrid g = tileGrid(terrain, count);
    const uint32_t column = index % g.columns, row = index / g.columns;
    return {edge(terrain.size[0], column, g.columns), edge(terrain.size[1], row, g.rows),
            edge(terrain.size[0], column + 1, g.columns), edge(terrain.size[1], row + 1, g.rows)};
}

TileRect clipToTerrain(const TileRect& tile, const Terrain& terrain)
{
    const double hx = terrain.size[0] / 2, hz = terrain.size[1] / 2;
    return {std::max(tile.x0, -hx), std::max(tile.z0, -hz), std::min(tile.x1, hx), std::min(tile.z1, hz)};
}

TileRect resolveTile(const TileChoice& choice, const Terrain& terrain)
{
    return choice.count > 0 ? gridTile(terrain, choice.index, choice.count) : choice.rect;
}

std::optional<TileChoice> parseTile(const std::string& text, std::string& error)
{
    if (text.find('/') != std::string::npos) {
        std::vector<std::string_view> parts = split(text, '/');
        if (parts.size() == 2)
            return parseIndex(parts[0], parts[1], error);
    } else if (std::vector<std::string_view> parts = split(text, ','); parts.size() == 4) {
        return parseRect(parts, error);
    }
    error = "expected I/N (tile I of N) or X0,Z0,X1,Z1 (a rectangle in metres)";
    return std::nullopt;
}

} // namespace scene
