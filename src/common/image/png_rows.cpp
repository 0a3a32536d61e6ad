#include "common/image/png_rows.h"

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

struct PngRowEncoder::Zlib {
    z_stream stream{};
};

PngRowEncoder::PngRowEncoder(int width, DisplayEncoding encoding, PngOptions options)
    : width_(width), encoding_(encoding), options_(options) {
    check_png_options(options);
    if (width <= 0) throw std::invalid_argument("PngRowEncoder: width " + std::to_string(width));
    raw_.resize(1 + 3 * static_cast<std::size_t>(width));
    zlib_ = new Zlib;
    // Raw deflate (negative window bits): the zlib header and trailer are PngRowStream's.
    // Z_FILTERED suits filtered rows, as libpng chooses it for them.
    const int strategy = options.filters == PngFilters::None ? Z_DEFAULT_STRATEGY : Z_FILTERED;
    if (deflateInit2(&zlib_->stream, options.compression_level, Z_DEFLATED, -15, 8, strategy) !=
        Z_OK) {
        delete zlib_;
        throw std::bad_alloc();
    }
}

PngRowEncoder::~PngRowEncoder() {
    deflateEnd(&zlib_->stream);
    delete zlib_;
}

EncodedRow PngRowEncoder::encode(const Vec3* pixels, std::vector<std::uint8_t>& out) {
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

    z_stream& z = zlib_->stream;
    deflateReset(&z);
    const std::size_t start = out.size();
    // A sync flush adds at most a few bytes to the bound of a finished stream.
    out.resize(start + deflateBound(&z, static_cast<uLong>(raw_.size())) + 16);
    z.next_in = raw;
    z.avail_in = static_cast<uInt>(raw_.size());
    z.next_out = out.data() + start;
    z.avail_out = static_cast<uInt>(out.size() - start);
    const int status = deflate(&z, Z_SYNC_FLUSH);
    if (status != Z_OK || z.avail_in != 0 || z.avail_out == 0) {
        throw std::logic_error("PngRowEncoder: deflate did not take the whole row");
    }
    const std::size_t bytes = out.size() - start - z.avail_out;
    out.resize(start + bytes);
    EncodedRow row;
    row.bytes = static_cast<std::uint32_t>(bytes);
    row.adler = static_cast<std::uint32_t>(
        adler32(adler32(0L, Z_NULL, 0), raw, static_cast<uInt>(raw_.size())));
    return row;
}

PngRowStream::PngRowStream(const PngOptions& options)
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

void PngRowStream::add(const EncodedRow& row, std::size_t raw_bytes) {
    adler_ = static_cast<std::uint32_t>(
        adler32_combine(adler_, row.adler, static_cast<z_off_t>(raw_bytes)));
}

std::vector<std::uint8_t> PngRowStream::trailer() const {
    // 0x03 0x00: a final block with fixed codes that holds only its end code.
    return {0x03,
            0x00,
            static_cast<std::uint8_t>(adler_ >> 24),
            static_cast<std::uint8_t>(adler_ >> 16),
            static_cast<std::uint8_t>(adler_ >> 8),
            static_cast<std::uint8_t>(adler_)};
}

}  // namespace fastrt
