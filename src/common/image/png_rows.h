// A PNG's image data cut into one independent piece per row, so that any thread or rank can
// encode any row and the file comes out the same bytes whoever encoded which row.
//
// PNG compresses its filtered rows as one zlib stream. Here each row (its filter byte and its
// filtered codes) is deflated on its own, ended by a sync flush so that it ends on a byte, and
// uses no byte of any other row: neither as the filter's input (only None and Sub, which look
// within the row) nor as deflate's history. The pieces, concatenated top to bottom between a
// zlib header and trailer (PngRowStream), are a valid zlib stream. The cost is the history
// across rows: files about 8% larger than one stream at the same level (docs/results.md,
// "PNG rows as independent pieces").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/base/math.h"
#include "common/image/image.h"
#include "common/tile/tile.h"  // EncodedRow

namespace fastrt {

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

// Encodes rows into pieces, reusing one zlib state; one encoder per thread.
class PngRowEncoder {
  public:
    PngRowEncoder(int width, DisplayEncoding encoding = DisplayEncoding::Srgb,
                  PngOptions options = {});
    ~PngRowEncoder();
    PngRowEncoder(const PngRowEncoder&) = delete;
    PngRowEncoder& operator=(const PngRowEncoder&) = delete;

    // `width` linear pixels as 8-bit codes (to_display8), filtered and deflated: appends the
    // piece's bytes to `out` and returns what the stream needs to know of it.
    EncodedRow encode(const Vec3* pixels, std::vector<std::uint8_t>& out);

  private:
    struct Zlib;  // zlib's state, kept out of this header
    int width_;
    DisplayEncoding encoding_;
    PngOptions options_;
    std::vector<std::uint8_t> raw_;  // filter byte and codes of one row
    Zlib* zlib_ = nullptr;           // owned
};

// The zlib stream of a PNG's IDAT chunks, assembled from row pieces in order.
class PngRowStream {
  public:
    explicit PngRowStream(const PngOptions& options);

    // The two header bytes, before the first piece.
    const std::uint8_t* header() const { return header_; }
    static constexpr std::size_t kHeaderBytes = 2;

    // Notes the next row's piece; its bytes go to the file unchanged.
    void add(const EncodedRow& row, std::size_t raw_bytes);

    // What ends the stream after the last piece: an empty final block and the Adler-32 of
    // every row's raw bytes.
    std::vector<std::uint8_t> trailer() const;

  private:
    std::uint8_t header_[kHeaderBytes];
    std::uint32_t adler_;
};

}  // namespace fastrt
