// Tile geometry: grids cover the image exactly once, and resuming finds exactly what is missing.
#include "common/tile/tile.h"

#include <gtest/gtest.h>

#include "master/tile_scheduler.h"

namespace fastrt {
namespace {

std::vector<int> coverage(int w, int h, const std::vector<Tile>& tiles) {
    std::vector<int> count(static_cast<std::size_t>(w) * h, 0);
    for (const Tile& t : tiles) {
        for (int y = t.y0; y < t.y0 + t.height; ++y) {
            for (int x = t.x0; x < t.x0 + t.width; ++x)
                ++count[static_cast<std::size_t>(y) * w + x];
        }
    }
    return count;
}

TEST(TileGeometry, GridsCoverEveryPixelOnce) {
    for (auto [w, h, rows, cols] : {std::array<int, 4>{37, 23, 5, 8},
                                    {37, 23, 1, 1},
                                    {37, 23, 30, 40},
                                    {1, 1, 3, 3},
                                    {64, 10, 4, 0}}) {
        const std::vector<Tile> tiles = make_tiles(w, h, rows, cols);
        for (int c : coverage(w, h, tiles))
            ASSERT_EQ(c, 1) << w << "x" << h << " " << rows << "x" << cols;
        for (const Tile& t : tiles) {
            EXPECT_LE(t.height, rows);
            if (cols > 0) {
                EXPECT_LE(t.width, cols);
            }
        }
    }
    EXPECT_EQ(make_tiles(40, 20, 5, 0).size(), make_row_tiles(40, 20, 5).size());
}

TEST(TileGeometry, MissingTilesCoverEverythingNotDone) {
    const int w = 50, h = 30;
    // Done: some tiles of another geometry, as a checkpoint from another run would hold.
    std::vector<Tile> all = make_tiles(w, h, 7, 12);
    std::vector<Tile> done;
    for (std::size_t i = 0; i < all.size(); i += 3) done.push_back(all[i]);
    const std::vector<Tile> todo = tiles_for_missing(w, h, 4, 9, done);
    const std::vector<int> d = coverage(w, h, done);
    const std::vector<int> t = coverage(w, h, todo);
    for (std::size_t i = 0; i < d.size(); ++i) {
        ASSERT_TRUE(d[i] > 0 || t[i] == 1) << "pixel " << i << " is neither done nor to do";
        ASSERT_LE(t[i], 1);
    }
    // Every tile to do has work in it.
    for (const Tile& tile : todo) {
        bool missing = false;
        for (int y = tile.y0; y < tile.y0 + tile.height; ++y) {
            for (int x = tile.x0; x < tile.x0 + tile.width; ++x) missing |= d[y * w + x] == 0;
        }
        EXPECT_TRUE(missing);
    }
    EXPECT_TRUE(tiles_for_missing(w, h, 4, 9, all).empty());
    EXPECT_EQ(tiles_for_missing(w, h, 4, 9, {}).size(), make_tiles(w, h, 4, 9).size());
}

TEST(TileGeometry, DefaultShapeIsBandsUntilTheyGetThin) {
    // Few workers: full-width bands of default_tile_rows.
    const TileShape few = default_tile_shape(800, 600, 1);
    EXPECT_EQ(few.cols, 0);
    EXPECT_EQ(few.rows, default_tile_rows(800, 600, 1));
    // 255 workers on 3840x2160: bands would be 1 row; 16-row tiles of even width instead,
    // about 16 per worker.
    const TileShape many = default_tile_shape(3840, 2160, 255);
    EXPECT_EQ(many.rows, 16);
    ASSERT_GT(many.cols, 0);
    // Even widths: the last tile of a band is no sliver.
    const int last = 3840 - (3840 - 1) / many.cols * many.cols;
    EXPECT_GE(last, many.cols * 9 / 10) << many.cols;
    const std::size_t tiles = make_tiles(3840, 2160, many.rows, many.cols).size();
    EXPECT_GE(tiles, 16u * 255u * 9 / 10);
    EXPECT_LE(tiles, 16u * 255u * 2);
    // Narrow images stay in bands.
    EXPECT_EQ(default_tile_shape(48, 2160, 1000).cols, 0);
    EXPECT_EQ(default_tile_shape(1, 1, 1).rows, 1);
}

}  // namespace
}  // namespace fastrt
