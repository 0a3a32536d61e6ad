#include "worker/tile_png_encoder.h"

#include <stdexcept>
#include <string>

namespace fastrt {

TilePngEncoder::TilePngEncoder(int image_width, int image_height, TileRenderer& threads)
    : width_(image_width), height_(image_height), threads_(threads) {}

void TilePngEncoder::encode(TileResult& result) {
    const Tile& t = result.tile;
    if (t.x0 != 0 || t.width != width_ || result.pixels.size() != t.pixel_count() ||
        !covers_whole_png_pieces(t.y0, t.height, height_) || t.y0 + t.height > height_) {
        throw std::logic_error("TilePngEncoder: tile (" + std::to_string(t.x0) + ", " +
                               std::to_string(t.y0) + ") " + std::to_string(t.width) + "x" +
                               std::to_string(t.height) + " is not whole PNG pieces of the image");
    }
    if (const long long bad = first_non_finite_pixel(result); bad >= 0) {
        throw std::logic_error("rendered pixel " + pixel_place(result, bad) + " is not finite");
    }
    const int pieces = (t.height + kPngPieceRows - 1) / kPngPieceRows;
    piece_bytes_.resize(static_cast<std::size_t>(pieces));
    result.png_pieces.assign(static_cast<std::size_t>(pieces), PngPiece{});
    threads_.parallel_for(pieces, [&](int p) {
        std::unique_ptr<PngPieceEncoder>& encoder = encoders_.local();
        if (!encoder) encoder = std::make_unique<PngPieceEncoder>(width_);
        std::vector<std::uint8_t>& bytes = piece_bytes_[static_cast<std::size_t>(p)];
        bytes.clear();
        const int y0 = p * kPngPieceRows;
        const int rows = png_piece_rows(t.y0 + y0, height_);
        for (int y = y0; y < y0 + rows; ++y) {
            encoder->add_row(result.pixels.data() + static_cast<std::size_t>(y) * t.width, bytes);
        }
        result.png_pieces[static_cast<std::size_t>(p)] = encoder->end_piece(bytes);
    });
    result.png_bytes.clear();
    for (const std::vector<std::uint8_t>& bytes : piece_bytes_) {
        result.png_bytes.insert(result.png_bytes.end(), bytes.begin(), bytes.end());
    }
    std::vector<Vec3>().swap(result.pixels);
    std::vector<std::uint8_t>().swap(result.refined);
}

}  // namespace fastrt
