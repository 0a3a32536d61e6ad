// A rectangle of pixels: the unit of work handed to a renderer (a band of scanlines when it
// spans the image width).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/base/math.h"
#include "common/tile/ray_stats.h"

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

// Bands of `rows` rows cut into tiles `cols` pixels wide (cols <= 0 or >= width: full-width
// bands), row-major from the top left.
std::vector<Tile> make_tiles(int width, int height, int rows, int cols);

// The tiles of the rows x cols grid that `done` does not wholly cover (for full-width bands,
// the exact missing rows, as tiles_for_missing_rows). A grid tile that is partly covered is
// rendered again whole: its pixels come out with the same bits.
std::vector<Tile> tiles_for_missing(int width, int height, int rows, int cols,
                                    const std::vector<Tile>& done);

// One byte per image row, 1 where some tile covers that row (tiles are clipped to the image).
std::vector<std::uint8_t> rows_covered(int height, const std::vector<Tile>& tiles);

// Scanline bands of at most `rows` rows covering exactly the rows that no tile of `done` covers,
// top to bottom: what a resumed render still has to do. `done` comes from a checkpoint and may
// use another band height; only tiles spanning the full width count as covering their rows, so
// a stray partial tile is rendered again rather than leaving a hole. With nothing done this is
// make_row_tiles(width, height, rows).
std::vector<Tile> tiles_for_missing_rows(int width, int height, int rows,
                                         const std::vector<Tile>& done);

// What rendering a tile produces: linear RGB pixels and a refinement mask, both row-major
// within the tile.
// Rows of a tile as one piece of the image's PNG (common/image/png_pieces.h).
struct PngPiece {
    std::uint32_t bytes = 0;  // the piece's deflated bytes
    std::uint32_t adler = 1;  // Adler-32 of its rows' raw (filtered, undeflated) bytes
};

struct TileResult {
    Tile tile;
    std::vector<Vec3> pixels;
    std::vector<std::uint8_t> refined;  // 1 where the pixel took refinement samples
    RayStats stats;
    // In place of pixels and refined when the renderer's side encoded the tile's rows (the
    // fastrt-mpi workers, for rank 0's streamed PNG): one per piece of kPngPieceRows rows, their
    // bytes in png_bytes.
    std::vector<PngPiece> png_pieces;
    std::vector<std::uint8_t> png_bytes;
};

// The index of the first pixel of r.pixels that is not finite, or -1; and that pixel's place
// in the image as "(x, y)". Rendering keeps every pixel finite (radiometric_limits.h): one
// that is not is a fault, refused where it would be stored or encoded, never clamped.
long long first_non_finite_pixel(const TileResult& r);
std::string pixel_place(const TileResult& r, long long index);

}  // namespace fastrt
