// A PNG's image data cut into independent pieces of kPngPieceRows rows, so that any thread or
// rank can encode any piece and the file comes out the same bytes whoever encoded which.
//
// PNG compresses its filtered rows as one zlib stream. Here the rows are cut at every
// kPngPieceRows-th row of the image (rows 0-15, 16-31, ...), and each piece (its rows' filter
// bytes and filtered codes) is deflated on its own, ended by a sync flush so that it ends on a
// byte, and uses no byte of any other piece: neither as the filter's input (only None and Sub,
// which look within the row) nor as deflate's history. The pieces, concatenated top to bottom
// between a zlib header and trailer (PngPieceStream), are a valid zlib stream. Their cost is the
// history lost at each cut: files 0-4% larger than one stream at the same level
// (docs/results.md, "Peak memory and PNG writing").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/base/math.h"
#include "common/image/image.h"
#include "common/tile/tile.h"  // PngPiece

namespace fastrt {

// Rows per piece: the pieces start at multiples of it (the last may be shorter). fastrt-mpi's
// default bands are 32 rows at multiples of 32 (master/tile_scheduler.h), whole pieces each.
inline constexpr int kPngPieceRows = 16;

// Rows of the piece that starts at image row `y0` of an image `height` rows high.
inline int png_piece_rows(int y0, int height) {
    return height - y0 < kPngPieceRows ? height - y0 : kPngPieceRows;
}

// True when the rows [y0, y0 + rows) of an image `height` high are whole pieces.
inline bool covers_whole_png_pieces(int y0, int rows, int height) {
    return y0 % kPngPieceRows == 0 && (rows % kPngPieceRows == 0 || y0 + rows == height);
}

// How a PNG is compressed: the zlib level and the row filter. The image's pixels do not depend
// on them, only the file's size and the time to write it.
enum class PngFilters : std::uint8_t {
    None,  // no filtering
    Sub,   // each byte less the byte three to its left (the pixel before it)
};
// The defaults, zlib level 4 with the Sub filter, trade a little size for much less CPU than
// libpng's own (level 6, adaptive filters); the measurements are in docs/results.md ("Peak
// memory and PNG writing").
struct PngOptions {
    int compression_level = 4;  // zlib, 0 (store) to 9 (smallest)
    PngFilters filters = PngFilters::Sub;
};

// Throws std::invalid_argument for a level outside 0..9.
void check_png_options(const PngOptions& options);

// Encodes pieces row by row, reusing one zlib state; one encoder per thread.
class PngPieceEncoder {
  public:
    PngPieceEncoder(int width, DisplayEncoding encoding = DisplayEncoding::Srgb,
                    PngOptions options = {});
    ~PngPieceEncoder();
    PngPieceEncoder(const PngPieceEncoder&) = delete;
    PngPieceEncoder& operator=(const PngPieceEncoder&) = delete;

    // The piece's next row: `width` linear pixels as 8-bit codes (to_display8), filtered and
    // deflated; what deflate has ready is appended to `out`.
    void add_row(const Vec3* pixels, std::vector<std::uint8_t>& out);
    // Ends the piece (its last bytes to `out`) and starts the next; what the stream needs to
    // know of it. Throws std::logic_error for a piece of no rows.
    PngPiece end_piece(std::vector<std::uint8_t>& out);

    int rows_in_piece() const { return rows_; }
    std::size_t raw_row_bytes() const { return raw_.size(); }  // filter byte and codes

  private:
    void deflate_into(std::vector<std::uint8_t>& out, int flush);

    struct Zlib;  // zlib's state, kept out of this header
    int width_;
    DisplayEncoding encoding_;
    PngOptions options_;
    std::vector<std::uint8_t> raw_;  // filter byte and codes of one row
    Zlib* zlib_ = nullptr;           // owned
    int rows_ = 0;                   // rows in the piece so far
    std::uint32_t adler_ = 1;        // of the piece's raw bytes so far
    std::uint32_t bytes_ = 0;        // deflated bytes of the piece so far
};

// The zlib stream of a PNG's IDAT chunks, assembled from pieces in order.
class PngPieceStream {
  public:
    explicit PngPieceStream(const PngOptions& options);

    // The two header bytes, before the first piece.
    const std::uint8_t* header() const { return header_; }
    static constexpr std::size_t kHeaderBytes = 2;

    // Notes the next piece, of `raw_bytes` raw bytes; its bytes go to the file unchanged.
    void add(const PngPiece& piece, std::size_t raw_bytes);

    // What ends the stream after the last piece: an empty final block and the Adler-32 of
    // every piece's raw bytes.
    std::vector<std::uint8_t> trailer() const;

  private:
    std::uint8_t header_[kHeaderBytes];
    std::uint32_t adler_;
};

}  // namespace fastrt
