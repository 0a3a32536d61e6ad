// Turns finished tiles into complete image rows, handed on in order from the top: what lets
// fastrt encode its PNG while it renders instead of holding the whole film.
//
// Memory: it holds only the rows from the first unfinished one down to the lowest row received
// so far. fastrt renders its tiles top to bottom, so full-width bands pass straight through
// (uncopied) and the tiles of a --tile-cols band wait, one band at a time, until the band's
// last tile arrives.
// fastrt-mpi's master hands tiles out top to bottom and they come back as ranks finish, a few
// tiles out of order: it holds those ahead of the first gap. Only a tile that stays out long
// (a straggler near the top) makes it hold more, at most the rest of the image.
#pragma once

#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <vector>

#include "common/base/math.h"
#include "common/tile/tile_sink.h"

namespace fastrt {

class RowAssembler : public TileSink {
  public:
    // `width` linear pixels of the next row; rows come top to bottom, each exactly once.
    using RowFn = std::function<void(const Vec3* row)>;

    RowAssembler(int width, int height, RowFn emit);

    // Copies the tile's pixels into their rows and hands on every row that is now complete.
    // Throws std::logic_error for a tile outside the image, on a row already handed on, or one
    // that would put more pixels in a row than it has (a tile given twice).
    void add_tile(const TileResult& result) override;

    int rows_done() const { return next_row_; }                // rows handed on
    std::size_t rows_held() const { return pending_.size(); }  // rows waiting for tiles

    // Hands on every row not yet handed on: the waiting ones as they are (black where no tile
    // arrived) and black ones below them. That is the image the film holds when a render is
    // interrupted, so its preview is the same either way.
    void flush_partial();

  private:
    struct PendingRow {
        std::vector<Vec3> pixels;
        int filled = 0;  // pixels received
    };

    int width_;
    int height_;
    RowFn emit_;
    int next_row_ = 0;                // the first row not yet handed on
    std::deque<PendingRow> pending_;  // rows next_row_, next_row_ + 1, ...
};

// The same for tiles whose rows came as PNG pieces (TileResult::png_pieces, common/image/
// png_pieces.h): full-width tiles of whole pieces, held whole from the first missing row down,
// and handed on piece by piece in order. fastrt-mpi's master uses it when its workers encode.
class PngPieceAssembler : public TileSink {
  public:
    // The next piece, `piece.bytes` bytes at `bytes`.
    using PieceFn = std::function<void(const PngPiece& piece, const std::uint8_t* bytes)>;

    PngPieceAssembler(int width, int height, PieceFn emit);

    // Throws std::logic_error for a tile that is not full width or not whole pieces, whose
    // png_pieces do not match its rows or bytes, outside the image, or on rows already handed
    // on or held.
    void add_tile(const TileResult& result) override;

    int rows_done() const { return next_row_; }
    std::size_t tiles_held() const { return pending_.size(); }

    // Hands on every row not yet handed on: the waiting tiles' pieces, and `blank()` for each
    // row that no tile brought (an interrupted render's preview).
    void flush_partial(const std::function<void()>& blank);

  private:
    void emit_tile(const TileResult& result);

    int width_;
    int height_;
    PieceFn emit_;
    int next_row_ = 0;
    std::map<int, TileResult> pending_;  // by first row, all below next_row_
};

}  // namespace fastrt
