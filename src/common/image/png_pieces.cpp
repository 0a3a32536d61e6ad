#include "common/image/png_pieces.h"

#include <zlib.h>

#include <new>
#include <stdexcept>
#include <string>

#include "common/image/image_io.h"

namespace fastrt {

void check_png_options(const PngOptions& options) {
    if (options.compression_level < 0 || options.compression_level > 9) {
        throw std::invalid_argument("PNG compression level " +
                                    std::to_string(options.compression_level) + " is not in 0..9");
    }
}

struct PngPieceEncoder::Zlib {
    z_stream stream{};
};

PngPieceEncoder::PngPieceEncoder(int width, DisplayEncoding encoding, PngOptions options)
    : width_(width), encoding_(encoding), options_(options) {
    check_png_options(options);
    if (width <= 0) throw std::invalid_argument("PngPieceEncoder: width " + std::to_string(width));
    raw_.resize(1 + 3 * static_cast<std::size_t>(width));
    zlib_ = new Zlib;
    // Raw deflate (negative window bits): the zlib header and trailer are PngPieceStream's.
    // Z_FILTERED suits filtered rows, as libpng chooses it for them.
    const int strategy = options.filters == PngFilters::None ? Z_DEFAULT_STRATEGY : Z_FILTERED;
    if (deflateInit2(&zlib_->stream, options.compression_level, Z_DEFLATED, -15, 8, strategy) !=
        Z_OK) {
        delete zlib_;
        throw std::bad_alloc();
    }
    adler_ = static_cast<std::uint32_t>(adler32(0L, Z_NULL, 0));
}

PngPieceEncoder::~PngPieceEncoder() {
    deflateEnd(&zlib_->stream);
    delete zlib_;
}

void PngPieceEncoder::deflate_into(std::vector<std::uint8_t>& out, int flush) {
    z_stream& z = zlib_->stream;
    // Grows `out` until deflate has taken all its input and, for a flush, has room left over
    // (zlib's sign that the flush is complete).
    for (;;) {
        const std::size_t start = out.size();
        // A flush may bring out a whole piece that deflate held back.
        const std::size_t room = flush == Z_NO_FLUSH ? deflateBound(&z, z.avail_in) + 64 : 1 << 16;
        out.resize(start + room);
        z.next_out = out.data() + start;
        z.avail_out = static_cast<uInt>(room);
        const int status = deflate(&z, flush);
        const std::size_t written = room - z.avail_out;
        out.resize(start + written);
        bytes_ += static_cast<std::uint32_t>(written);
        if (status != Z_OK && status != Z_BUF_ERROR) {
            throw std::logic_error("PngPieceEncoder: deflate failed");
        }
        if (z.avail_in == 0 && z.avail_out != 0) return;
    }
}

void PngPieceEncoder::add_row(const Vec3* pixels, std::vector<std::uint8_t>& out) {
    std::uint8_t* raw = raw_.data();
    std::uint8_t* codes = raw + 1;
    for (int x = 0; x < width_; ++x) {
        codes[3 * x + 0] = to_display8(pixels[x].x, encoding_);
        codes[3 * x + 1] = to_display8(pixels[x].y, encoding_);
        codes[3 * x + 2] = to_display8(pixels[x].z, encoding_);
    }
    if (options_.filters == PngFilters::Sub) {
        raw[0] = 1;
        for (std::size_t i = 3 * static_cast<std::size_t>(width_); i-- > 3;) {
            codes[i] -= codes[i - 3];
        }
    } else {
        raw[0] = 0;
    }
    adler_ = static_cast<std::uint32_t>(adler32(adler_, raw, static_cast<uInt>(raw_.size())));
    z_stream& z = zlib_->stream;
    z.next_in = raw;
    z.avail_in = static_cast<uInt>(raw_.size());
    deflate_into(out, Z_NO_FLUSH);
    ++rows_;
}

PngPiece PngPieceEncoder::end_piece(std::vector<std::uint8_t>& out) {
    if (rows_ == 0) throw std::logic_error("PngPieceEncoder: a piece of no rows");
    z_stream& z = zlib_->stream;
    z.next_in = nullptr;
    z.avail_in = 0;
    deflate_into(out, Z_SYNC_FLUSH);
    PngPiece piece;
    piece.bytes = bytes_;
    piece.adler = adler_;
    deflateReset(&z);
    rows_ = 0;
    bytes_ = 0;
    adler_ = static_cast<std::uint32_t>(adler32(0L, Z_NULL, 0));
    return piece;
}

PngPieceStream::PngPieceStream(const PngOptions& options)
    : adler_(static_cast<std::uint32_t>(adler32(0L, Z_NULL, 0))) {
    check_png_options(options);
    // RFC 1950: deflate with a 32 KiB window, the level class zlib itself would write, and
    // the check bits that make the 16-bit header a multiple of 31.
    const int level = options.compression_level;
    const unsigned level_class = level < 2 ? 0 : level < 6 ? 1 : level == 6 ? 2 : 3;
    const unsigned cmf = 0x78;
    unsigned flg = level_class << 6;
    flg += 31 - (cmf * 256 + flg) % 31;
    header_[0] = static_cast<std::uint8_t>(cmf);
    header_[1] = static_cast<std::uint8_t>(flg);
}

void PngPieceStream::add(const PngPiece& piece, std::size_t raw_bytes) {
    adler_ = static_cast<std::uint32_t>(
        adler32_combine(adler_, piece.adler, static_cast<z_off_t>(raw_bytes)));
}

std::vector<std::uint8_t> PngPieceStream::trailer() const {
    // 0x03 0x00: a final block with fixed codes that holds only its end code.
    return {0x03,
            0x00,
            static_cast<std::uint8_t>(adler_ >> 24),
            static_cast<std::uint8_t>(adler_ >> 16),
            static_cast<std::uint8_t>(adler_ >> 8),
            static_cast<std::uint8_t>(adler_)};
}

}  // namespace fastrt
