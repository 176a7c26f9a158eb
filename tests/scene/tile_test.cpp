// Tiles (growth/scene/tile.h): the grid tiles of any count partition the plane, the grid's cells are as
// near square as the count allows, and --tile's text is parsed or refused with a reason.
#include "growth/scene/tile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

scene::Terrain terrainOf(double sizeX, double sizeZ)
{
    scene::Terrain t;
    t.size = {sizeX, sizeZ};
    return t;
}

TEST(Tile, GridTilesHoldEveryPointExactlyOnce)
{
    const scene::Terrain terrain = terrainOf(120, 80);
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> coordinate(-90, 90); // on the terrain and beyond it
    for (uint32_t count : {1u, 2u, 3u, 4u, 6u, 7u, 12u, 16u, 97u}) {
        std::vector<scene::TileRect> tiles;
        for (uint32_t i = 0; i < count; ++i)
            tiles.push_back(scene::gridTile(terrain, i, count));
        auto holders = [&](double x, double z) {
            int n = 0;
            for (const scene::TileRect& t : tiles)
                n += t.contains(x, z);
            return n;
        };
        for (int k = 0; k < 2000; ++k)
            EXPECT_EQ(holders(coordinate(random), coordinate(random)), 1) << count << " tiles";
        // Points on the inner edges and corners, and the terrain's own corners.
        for (const scene::TileRect& t : tiles) {
            for (double x : {t.x0, t.x1})
                for (double z : {t.z0, t.z1})
                    if (std::isfinite(x) && std::isfinite(z)) {
                        EXPECT_EQ(holders(x, z), 1) << count << " tiles, (" << x << ", " << z << ")";
                    }
        }
        EXPECT_EQ(holders(-60, -40), 1);
        EXPECT_EQ(holders(60, 40), 1);
    }
}

TEST(Tile, GridCellsAreAsNearSquareAsTheCountAllows)
{
    const scene::TileGrid wide = scene::tileGrid(terrainOf(200, 100), 8);
    EXPECT_EQ(wide.columns, 4u);
    EXPECT_EQ(wide.rows, 2u);
    const scene::TileGrid square = scene::tileGrid(terrainOf(100, 100), 16);
    EXPECT_EQ(square.columns, 4u);
    EXPECT_EQ(square.rows, 4u);
    const scene::TileGrid prime = scene::tileGrid(terrainOf(100, 100), 7); // strips
    EXPECT_EQ(prime.columns * prime.rows, 7u);
    // Tile 5 of 16 on a square terrain: column 1, row 1, its inner edges at quarters.
    const scene::TileRect t = scene::gridTile(terrainOf(100, 100), 5, 16);
    EXPECT_EQ(t, (scene::TileRect{-25, -25, 0, 0}));
    const scene::TileRect corner = scene::gridTile(terrainOf(100, 100), 0, 16);
    EXPECT_TRUE(std::isinf(corner.x0) && corner.x0 < 0 && corner.x1 == -25);
    EXPECT_EQ(scene::clipToTerrain(corner, terrainOf(100, 100)), (scene::TileRect{-50, -50, -25, -25}));
}

TEST(Tile, ParsesIndexOfCountAndRectangles)
{
    std::string error;
    std::optional<scene::TileChoice> index = scene::parseTile("3/16", error);
    ASSERT_TRUE(index) << error;
    EXPECT_EQ(index->index, 3u);
    EXPECT_EQ(index->count, 16u);
    std::optional<scene::TileChoice> rect = scene::parseTile("-50,-25.5,0,1e2", error);
    ASSERT_TRUE(rect) << error;
    EXPECT_EQ(rect->count, 0u);
    EXPECT_EQ(rect->rect, (scene::TileRect{-50, -25.5, 0, 100}));
    EXPECT_EQ(scene::resolveTile(*rect, terrainOf(10, 10)), rect->rect);
}

TEST(Tile, RefusesMalformedTilesWithAReason)
{
    const std::pair<const char*, const char*> cases[] = {
        {"16/16", "tile 16 of 16: tiles are numbered 0 to 15"},
        {"0/0", "expected I/N with whole numbers 0 <= I < N <= 1048576"},
        {"1/2000000", "expected I/N with whole numbers 0 <= I < N <= 1048576"},
        {"-1/4", "expected I/N with whole numbers 0 <= I < N <= 1048576"},
        {"1/4/2", "expected I/N (tile I of N) or X0,Z0,X1,Z1 (a rectangle in metres)"},
        {"a/b", "expected I/N with whole numbers 0 <= I < N <= 1048576"},
        {"0,0,10", "expected I/N (tile I of N) or X0,Z0,X1,Z1 (a rectangle in metres)"},
        {"0,0,nan,10", "expected X0,Z0,X1,Z1 as four finite numbers of metres"},
        {"0,0,inf,10", "expected X0,Z0,X1,Z1 as four finite numbers of metres"},
        {"0,0,1e999,10", "expected X0,Z0,X1,Z1 as four finite numbers of metres"},
        {"5,0,5,10", "the rectangle X0,Z0,X1,Z1 needs X0 < X1 and Z0 < Z1"},
        {"0,10,5,0", "the rectangle X0,Z0,X1,Z1 needs X0 < X1 and Z0 < Z1"},
        {"", "expected I/N (tile I of N) or X0,Z0,X1,Z1 (a rectangle in metres)"},
    };
    for (const auto& [text, reason] : cases) {
        std::string error;
        EXPECT_FALSE(scene::parseTile(text, error)) << text;
        EXPECT_EQ(error, reason) << text;
    }
}

} // namespace
