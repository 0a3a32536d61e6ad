// A rectangle of pixels: the unit of work handed to a renderer (a band of scanlines when it
// spans the image width).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/math.h"
#include "common/ray_stats.h"

namespace fastrt {

struct Tile {
    int x0 = 0;
    int y0 = 0;
    int width = 0;
    int height = 0;

    std::size_t pixel_count() const { return static_cast<std::size_t>(width) * height; }
};

// Scanline bands of `rows` rows covering a width x height image, top to bottom.
std::vector<Tile> make_row_tiles(int width, int height, int rows);

// What rendering a tile produces: linear RGB pixels and a refinement mask, both row-major
// within the tile.
struct TileResult {
    Tile tile;
    std::vector<Vec3> pixels;
    std::vector<std::uint8_t> refined;  // 1 where the pixel took refinement samples
    RayStats stats;
};

}  // namespace fastrt
