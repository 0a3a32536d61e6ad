#include "common/image/row_assembler.h"

#include "common/image/png_pieces.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

namespace fastrt {

RowAssembler::RowAssembler(int width, int height, RowFn emit)
    : width_(width), height_(height), emit_(std::move(emit)) {
    if (width <= 0 || height <= 0) {
        throw std::logic_error("RowAssembler: empty image " + std::to_string(width) + "x" +
                               std::to_string(height));
    }
}

void RowAssembler::add_tile(const TileResult& result) {
    const Tile& t = result.tile;
    if (t.x0 < 0 || t.y0 < 0 || t.width <= 0 || t.height <= 0 || t.x0 + t.width > width_ ||
        t.y0 + t.height > height_ || result.pixels.size() != t.pixel_count()) {
        throw std::logic_error("RowAssembler: tile (" + std::to_string(t.x0) + ", " +
                               std::to_string(t.y0) + ") " + std::to_string(t.width) + "x" +
                               std::to_string(t.height) + " does not fit the image");
    }
    if (t.y0 < next_row_) {
        throw std::logic_error("RowAssembler: tile at row " + std::to_string(t.y0) +
                               " arrived after row " + std::to_string(next_row_ - 1) +
                               " was handed on");
    }
    if (pending_.empty() && t.y0 == next_row_ && t.width == width_) {
        // The next full-width band: its rows go on straight from the tile, uncopied.
        for (int y = 0; y < t.height; ++y, ++next_row_) {
            emit_(result.pixels.data() + static_cast<std::size_t>(y) * t.width);
        }
        return;
    }
    const std::size_t needed = static_cast<std::size_t>(t.y0 + t.height - next_row_);
    while (pending_.size() < needed) {
        pending_.push_back(PendingRow{std::vector<Vec3>(static_cast<std::size_t>(width_)), 0});
    }
    for (int y = 0; y < t.height; ++y) {
        PendingRow& row = pending_[static_cast<std::size_t>(t.y0 + y - next_row_)];
        if (row.filled + t.width > width_) {
            throw std::logic_error("RowAssembler: row " + std::to_string(t.y0 + y) +
                                   " received more pixels than it has");
        }
        std::copy_n(result.pixels.begin() + static_cast<std::ptrdiff_t>(y) * t.width, t.width,
                    row.pixels.begin() + t.x0);
        row.filled += t.width;
    }
    while (!pending_.empty() && pending_.front().filled == width_) {
        emit_(pending_.front().pixels.data());
        pending_.pop_front();
        ++next_row_;
    }
}

void RowAssembler::flush_partial() {
    for (; !pending_.empty(); pending_.pop_front(), ++next_row_) {
        emit_(pending_.front().pixels.data());
    }
    const std::vector<Vec3> black(static_cast<std::size_t>(width_), Vec3(0.0f));
    for (; next_row_ < height_; ++next_row_) emit_(black.data());
}

PngPieceAssembler::PngPieceAssembler(int width, int height, PieceFn emit)
    : width_(width), height_(height), emit_(std::move(emit)) {
    if (width <= 0 || height <= 0) {
        throw std::logic_error("PngPieceAssembler: empty image " + std::to_string(width) + "x" +
                               std::to_string(height));
    }
}

void PngPieceAssembler::add_tile(const TileResult& result) {
    const Tile& t = result.tile;
    std::size_t bytes = 0;
    for (const PngPiece& row : result.png_pieces) bytes += row.bytes;
    const auto where = [&] {
        return "tile at row " + std::to_string(t.y0) + " of " + std::to_string(t.height) + " rows";
    };
    if (t.x0 != 0 || t.width != width_ || t.y0 < 0 || t.height <= 0 || t.y0 + t.height > height_ ||
        !covers_whole_png_pieces(t.y0, t.height, height_) ||
        result.png_pieces.size() !=
            static_cast<std::size_t>((t.height + kPngPieceRows - 1) / kPngPieceRows) ||
        bytes != result.png_bytes.size()) {
        throw std::logic_error("PngPieceAssembler: " + where() + " is not whole PNG pieces of " +
                               "the image");
    }
    const auto next = pending_.lower_bound(t.y0);
    const bool overlaps_next = next != pending_.end() && next->first < t.y0 + t.height;
    const bool overlaps_previous =
        next != pending_.begin() &&
        std::prev(next)->first + std::prev(next)->second.tile.height > t.y0;
    if (t.y0 < next_row_ || overlaps_next || overlaps_previous) {
        throw std::logic_error("PngPieceAssembler: " + where() + " arrived twice");
    }
    if (t.y0 != next_row_) {
        pending_.emplace(t.y0, result);
        return;
    }
    emit_tile(result);
    while (!pending_.empty() && pending_.begin()->first == next_row_) {
        emit_tile(pending_.begin()->second);
        pending_.erase(pending_.begin());
    }
}

void PngPieceAssembler::emit_tile(const TileResult& result) {
    const std::uint8_t* at = result.png_bytes.data();
    for (const PngPiece& piece : result.png_pieces) {
        emit_(piece, at);
        at += piece.bytes;
    }
    next_row_ += result.tile.height;
}

void PngPieceAssembler::flush_partial(const std::function<void()>& blank) {
    while (next_row_ < height_) {
        if (!pending_.empty() && pending_.begin()->first == next_row_) {
            emit_tile(pending_.begin()->second);
            pending_.erase(pending_.begin());
        } else {
            blank();
            ++next_row_;
        }
    }
}

}  // namespace fastrt
