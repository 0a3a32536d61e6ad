#include "worker/tile_png_encoder.h"

#include <stdexcept>
#include <string>

namespace fastrt {

TilePngEncoder::TilePngEncoder(int image_width, TileRenderer& threads)
    : width_(image_width), threads_(threads) {}

void TilePngEncoder::encode(TileResult& result) {
    const Tile& t = result.tile;
    if (t.x0 != 0 || t.width != width_ || result.pixels.size() != t.pixel_count()) {
        throw std::logic_error("TilePngEncoder: tile of " + std::to_string(t.width) +
                               " pixels at x " + std::to_string(t.x0) + " is not a full row of " +
                               std::to_string(width_));
    }
    if (const long long bad = first_non_finite_pixel(result); bad >= 0) {
        throw std::logic_error("rendered pixel " + pixel_place(result, bad) + " is not finite");
    }
    row_bytes_.resize(static_cast<std::size_t>(t.height));
    result.png_rows.assign(static_cast<std::size_t>(t.height), EncodedRow{});
    threads_.parallel_for(t.height, [&](int y) {
        std::unique_ptr<PngRowEncoder>& encoder = encoders_.local();
        if (!encoder) encoder = std::make_unique<PngRowEncoder>(width_);
        std::vector<std::uint8_t>& bytes = row_bytes_[static_cast<std::size_t>(y)];
        bytes.clear();
        result.png_rows[static_cast<std::size_t>(y)] =
            encoder->encode(result.pixels.data() + static_cast<std::size_t>(y) * t.width, bytes);
    });
    result.png_bytes.clear();
    for (int y = 0; y < t.height; ++y) {
        const std::vector<std::uint8_t>& bytes = row_bytes_[static_cast<std::size_t>(y)];
        result.png_bytes.insert(result.png_bytes.end(), bytes.begin(), bytes.end());
    }
    std::vector<Vec3>().swap(result.pixels);
    std::vector<std::uint8_t>().swap(result.refined);
}

}  // namespace fastrt
