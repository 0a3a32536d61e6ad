#include "common/image/ppm_tga_read.h"

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <optional>
#include <utility>

namespace fastrt {

namespace {

bool is_space(std::uint8_t c) {
    return c == ' ' || (c >= '\t' && c <= '\r');
}

RasterRead unreadable(std::string problem) {
    RasterRead r;
    r.status = RasterStatus::Unreadable;
    r.problem = std::move(problem);
    return r;
}

// Checks the declared size against the limits, then copies the pixel bytes that follow
// `start`, zero-filling what the file lacks.
RasterRead take_pixels(const std::vector<std::uint8_t>& bytes, std::size_t start,
                       std::int64_t width, std::int64_t height, std::int64_t max_texels,
                       std::uint64_t max_fill_bytes) {
    if (width < 1 || height < 1) {
        return unreadable("declares a size of " + std::to_string(width) + " x " +
                          std::to_string(height) + " pixels");
    }
    if (width * height > max_texels) {
        return unreadable("declares " + std::to_string(width * height) +
                          " pixels, more than the limit of " + std::to_string(max_texels));
    }
    const auto want = static_cast<std::uint64_t>(3 * width * height);
    const std::uint64_t have = bytes.size() > start ? bytes.size() - start : 0;
    const std::uint64_t copied = std::min(want, have);
    if (want - copied > max_fill_bytes) {
        return unreadable("holds " + std::to_string(copied) + " of its " + std::to_string(want) +
                          " bytes of pixel data");
    }
    RasterRead r;
    r.raster.width = static_cast<int>(width);
    r.raster.height = static_cast<int>(height);
    r.raster.rgb.assign(static_cast<std::size_t>(want), 0);
    std::copy_n(bytes.begin() + static_cast<std::ptrdiff_t>(start), copied, r.raster.rgb.begin());
    if (copied < want) {
        r.status = RasterStatus::Truncated;
        r.problem = "ends after " + std::to_string(copied) + " of its " + std::to_string(want) +
                    " bytes of pixel data (the rest is black, as in Tachyon)";
    } else {
        r.status = RasterStatus::Ok;
    }
    return r;
}

// The PPM header's tokens: whitespace-separated, a '#' starting a comment to the end of its
// line.
class HeaderTokens {
  public:
    explicit HeaderTokens(const std::vector<std::uint8_t>& bytes) : bytes_(bytes) {}

    // The next token's text, or nothing at the end of the bytes.
    std::optional<std::string> next() {
        for (;;) {
            while (at_ < bytes_.size() && is_space(bytes_[at_])) ++at_;
            if (at_ >= bytes_.size()) return std::nullopt;
            if (bytes_[at_] != '#') break;
            while (at_ < bytes_.size() && bytes_[at_] != '\n') ++at_;
        }
        std::string token;
        while (at_ < bytes_.size() && !is_space(bytes_[at_]) && token.size() < 32) {
            token.push_back(static_cast<char>(bytes_[at_++]));
        }
        return token;
    }

    // The next token that starts with a decimal number (Tachyon's reader passes over the
    // others), or nothing at the end of the bytes.
    std::optional<std::int64_t> number() {
        while (const std::optional<std::string> token = next()) {
            std::size_t i = 0;
            bool negative = false;
            if (i < token->size() && ((*token)[i] == '-' || (*token)[i] == '+')) {
                negative = (*token)[i] == '-';
                ++i;
            }
            std::int64_t value = 0;
            std::size_t digits = 0;
            for (; i < token->size() && (*token)[i] >= '0' && (*token)[i] <= '9'; ++i, ++digits) {
                value = std::min<std::int64_t>(value * 10 + ((*token)[i] - '0'), 1LL << 40);
            }
            if (digits > 0) return negative ? -value : value;
        }
        return std::nullopt;
    }

    std::size_t offset() const { return at_; }

  private:
    const std::vector<std::uint8_t>& bytes_;
    std::size_t at_ = 0;
};

}  // namespace

ImageFileKind image_file_kind(const std::string& name) {
    auto has = [&](const char* ext) { return name.find(ext) != std::string::npos; };
    if (has(".ppm")) return ImageFileKind::Ppm;
    if (has(".tga")) return ImageFileKind::Tga;
    for (const char* ext : {".jpg", ".png", ".gif", ".tiff", ".rgb", ".xpm"}) {
        if (has(ext)) return ImageFileKind::Other;
    }
    return ImageFileKind::Ppm;
}

RasterRead decode_ppm(const std::vector<std::uint8_t>& bytes, std::int64_t max_texels,
                      std::uint64_t max_fill_bytes) {
    HeaderTokens header(bytes);
    const std::optional<std::string> magic = header.next();
    if (!magic || *magic != "P6") {
        return unreadable("is not a binary PPM (P6), the only PPM Tachyon reads");
    }
    const std::optional<std::int64_t> width = header.number();
    const std::optional<std::int64_t> height = header.number();
    const std::optional<std::int64_t> maxval = header.number();
    if (!width || !height || !maxval) return unreadable("ends inside its PPM header");
    // One whitespace byte ends the header. Tachyon reads the samples as bytes whatever the
    // maxval says.
    if (header.offset() >= bytes.size()) return unreadable("ends inside its PPM header");
    return take_pixels(bytes, header.offset() + 1, *width, *height, max_texels, max_fill_bytes);
}

RasterRead decode_tga(const std::vector<std::uint8_t>& bytes, std::int64_t max_texels,
                      std::uint64_t max_fill_bytes) {
    constexpr std::size_t kHeaderBytes = 18;
    if (bytes.size() < kHeaderBytes) return unreadable("ends inside its TGA header");
    const int type = bytes[2];
    const int bits = bytes[16];
    if (type != 2 || bits != 24) {
        return unreadable("is a TGA of type " + std::to_string(type) + " with " +
                          std::to_string(bits) +
                          " bits a pixel; Tachyon reads uncompressed 24-bit ones (type 2) only");
    }
    const std::int64_t width = bytes[12] | (bytes[13] << 8);
    const std::int64_t height = bytes[14] | (bytes[15] << 8);
    const std::size_t id_length = bytes[0];
    RasterRead r =
        take_pixels(bytes, kHeaderBytes + id_length, width, height, max_texels, max_fill_bytes);
    if (r.status == RasterStatus::Unreadable) return r;
    std::vector<std::uint8_t>& rgb = r.raster.rgb;
    // Tachyon flips only a descriptor of exactly 0x20 (top-left origin), keeping bottom-up rows.
    if (bytes[17] == 0x20) {
        const std::size_t row = 3 * static_cast<std::size_t>(width);
        for (std::int64_t y = 0; y < height / 2; ++y) {
            std::swap_ranges(rgb.begin() + static_cast<std::ptrdiff_t>(row * y),
                             rgb.begin() + static_cast<std::ptrdiff_t>(row * (y + 1)),
                             rgb.begin() + static_cast<std::ptrdiff_t>(row * (height - 1 - y)));
        }
    }
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) std::swap(rgb[i], rgb[i + 2]);  // BGR
    return r;
}

RasterRead read_ppm_tga(const std::string& path, const std::string& name, std::int64_t max_texels,
                        std::uint64_t max_fill_bytes) {
    const ImageFileKind kind = image_file_kind(name);
    if (kind == ImageFileKind::Other) {
        return unreadable("is not a PPM or TGA file, the image formats fastrt reads");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) return unreadable("cannot be opened");
    // No image within the limits needs more than its pixels and a header.
    constexpr std::uint64_t kHeaderSlack = 1 << 16;
    const std::uint64_t cap = 3 * static_cast<std::uint64_t>(max_texels) + kHeaderSlack;
    std::vector<std::uint8_t> bytes;
    char buffer[1 << 16];
    while (bytes.size() < cap && in.read(buffer, sizeof buffer).gcount() > 0) {
        const auto got = static_cast<std::size_t>(in.gcount());
        bytes.insert(bytes.end(), buffer, buffer + got);
        if (!in) break;
    }
    if (in.bad()) return unreadable("cannot be read");
    return kind == ImageFileKind::Tga ? decode_tga(bytes, max_texels, max_fill_bytes)
                                      : decode_ppm(bytes, max_texels, max_fill_bytes);
}

}  // namespace fastrt
