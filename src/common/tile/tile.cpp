#include "common/tile/tile.h"

#include <algorithm>
#include <cmath>

namespace fastrt {

std::vector<Tile> make_row_tiles(int width, int height, int rows) {
    std::vector<Tile> tiles;
    const int band = std::max(1, rows);
    for (int y = 0; y < height; y += band) {
        tiles.push_back(Tile{0, y, width, std::min(band, height - y)});
    }
    return tiles;
}

std::vector<std::uint8_t> rows_covered(int height, const std::vector<Tile>& tiles) {
    std::vector<std::uint8_t> covered(static_cast<std::size_t>(std::max(0, height)), 0);
    for (const Tile& t : tiles) {
        const int begin = std::max(0, t.y0);
        const int end = static_cast<int>(
            std::min<long long>(height, static_cast<long long>(t.y0) + std::max(0, t.height)));
        for (int y = begin; y < end; ++y) covered[static_cast<std::size_t>(y)] = 1;
    }
    return covered;
}

std::vector<Tile> tiles_for_missing_rows(int width, int height, int rows,
                                         const std::vector<Tile>& done) {
    std::vector<Tile> full_width;
    for (const Tile& t : done) {
        if (t.x0 <= 0 && static_cast<long long>(t.x0) + t.width >= width) full_width.push_back(t);
    }
    const std::vector<std::uint8_t> covered = rows_covered(height, full_width);
    const int band = std::max(1, rows);
    std::vector<Tile> tiles;
    int y = 0;
    while (y < height) {
        if (covered[static_cast<std::size_t>(y)]) {
            ++y;
            continue;
        }
        // A run of missing rows, cut into bands.
        int end = y;
        while (end < height && !covered[static_cast<std::size_t>(end)] && end - y < band) ++end;
        tiles.push_back(Tile{0, y, width, end - y});
        y = end;
    }
    return tiles;
}

std::vector<Tile> make_tiles(int width, int height, int rows, int cols) {
    std::vector<Tile> bands = make_row_tiles(width, height, rows);
    if (cols <= 0 || cols >= width) return bands;
    std::vector<Tile> tiles;
    for (const Tile& b : bands) {
        for (int x = 0; x < width; x += cols) {
            tiles.push_back(Tile{x, b.y0, std::min(cols, width - x), b.height});
        }
    }
    return tiles;
}

std::vector<Tile> tiles_for_missing(int width, int height, int rows, int cols,
                                    const std::vector<Tile>& done) {
    if (cols <= 0 || cols >= width) return tiles_for_missing_rows(width, height, rows, done);
    std::vector<std::uint8_t> covered(static_cast<std::size_t>(width) * height, 0);
    for (const Tile& t : done) {
        const int x1 = std::min(width, t.x0 + t.width);
        const int y1 = std::min(height, t.y0 + t.height);
        for (int y = std::max(0, t.y0); y < y1; ++y) {
            for (int x = std::max(0, t.x0); x < x1; ++x) {
                covered[static_cast<std::size_t>(y) * width + x] = 1;
            }
        }
    }
    std::vector<Tile> todo;
    for (const Tile& t : make_tiles(width, height, rows, cols)) {
        bool whole = true;
        for (int y = t.y0; y < t.y0 + t.height && whole; ++y) {
            for (int x = t.x0; x < t.x0 + t.width && whole; ++x) {
                whole = covered[static_cast<std::size_t>(y) * width + x] != 0;
            }
        }
        if (!whole) todo.push_back(t);
    }
    return todo;
}

long long first_non_finite_pixel(const TileResult& r) {
    for (std::size_t i = 0; i < r.pixels.size(); ++i) {
        const Vec3 p = r.pixels[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            return static_cast<long long>(i);
        }
    }
    return -1;
}

std::string pixel_place(const TileResult& r, long long index) {
    const int x = r.tile.x0 + static_cast<int>(index % r.tile.width);
    const int y = r.tile.y0 + static_cast<int>(index / r.tile.width);
    return "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
}

}  // namespace fastrt
