#include "mpi/tile_message.h"

#include "common/image/png_pieces.h"

#include <cstring>
#include <string>

namespace fastrt::mpi {

std::size_t result_bytes_per_pixel() {
    std::size_t bytes = 0;
    TileResult probe;
    for_each_result_part(probe, [&](const auto& part) { bytes += sizeof(part[0]); });
    return bytes;
}

std::size_t tile_message_bytes(const Tile& tile) {
    return sizeof(protocol::ResultHeader) + tile.pixel_count() * result_bytes_per_pixel();
}

namespace {

// The message's fields from its header, its parts still empty.
TileMessage message_of(const protocol::ResultHeader& header) {
    TileMessage m;
    m.tile_id = header.tile_id;
    m.render_seconds = header.render_seconds;
    m.result.tile = header.tile;
    m.result.stats = header.stats;
    return m;
}

// Pieces in a tile of whole pieces (its height >= 0).
std::size_t pieces_of(const Tile& tile) {
    return (static_cast<std::size_t>(tile.height) + kPngPieceRows - 1) / kPngPieceRows;
}

std::vector<std::uint8_t> pack_png_pieces(const protocol::ResultHeader& header,
                                          const TileResult& r) {
    std::size_t bytes = 0;
    for (const PngPiece& piece : r.png_pieces) bytes += piece.bytes;
    if (r.tile.height < 0 || r.png_pieces.size() != pieces_of(r.tile) ||
        bytes != r.png_bytes.size()) {
        throw TileMessageError(std::to_string(r.png_pieces.size()) + " PNG pieces of " +
                               std::to_string(r.png_bytes.size()) + " bytes for a tile of " +
                               std::to_string(r.tile.height) + " rows");
    }
    const std::size_t rows_bytes = r.png_pieces.size() * sizeof(PngPiece);
    std::vector<std::uint8_t> buf(sizeof header + rows_bytes + bytes);
    std::memcpy(buf.data(), &header, sizeof header);
    if (rows_bytes > 0) std::memcpy(buf.data() + sizeof header, r.png_pieces.data(), rows_bytes);
    if (bytes > 0) std::memcpy(buf.data() + sizeof header + rows_bytes, r.png_bytes.data(), bytes);
    return buf;
}

// Each piece's byte count is checked against what is left, so no sum can overflow.
TileMessage unpack_png_pieces(const protocol::ResultHeader& header, const std::uint8_t* data,
                              std::size_t size) {
    const Tile& tile = header.tile;
    const std::size_t payload = size - sizeof header;
    if (tile.height < 0 || pieces_of(tile) > payload / sizeof(PngPiece)) {
        throw TileMessageError("result message of " + std::to_string(size) +
                               " bytes does not match its tile");
    }
    TileMessage m = message_of(header);
    m.result.png_pieces.resize(pieces_of(tile));
    const std::size_t rows_bytes = m.result.png_pieces.size() * sizeof(PngPiece);
    if (rows_bytes > 0) std::memcpy(m.result.png_pieces.data(), data + sizeof header, rows_bytes);
    std::size_t left = payload - rows_bytes;
    for (const PngPiece& piece : m.result.png_pieces) {
        if (piece.bytes == 0 || piece.bytes > left) {
            throw TileMessageError("result message of " + std::to_string(size) +
                                   " bytes does not hold its PNG pieces");
        }
        left -= piece.bytes;
    }
    if (left != 0) {
        throw TileMessageError("result message of " + std::to_string(size) +
                               " bytes has bytes after its PNG pieces");
    }
    const std::uint8_t* bytes = data + sizeof header + rows_bytes;
    m.result.png_bytes.assign(bytes, bytes + (payload - rows_bytes));
    return m;
}

}  // namespace

std::vector<std::uint8_t> pack_tile_message(std::int32_t tile_id, const TileResult& r,
                                            double render_seconds) {
    protocol::ResultHeader header;
    header.tile_id = tile_id;
    header.tile = r.tile;
    header.stats = r.stats;
    header.render_seconds = render_seconds;
    if (!r.png_pieces.empty()) {
        header.form = protocol::ResultForm::PngPieces;
        return pack_png_pieces(header, r);
    }
    const std::size_t n = r.tile.pixel_count();
    for_each_result_part(r, [&](const auto& part) {
        if (part.size() != n) {
            throw TileMessageError("result part of " + std::to_string(part.size()) +
                                   " elements for a tile of " + std::to_string(n) + " pixels");
        }
    });
    std::vector<std::uint8_t> buf(tile_message_bytes(r.tile));
    std::memcpy(buf.data(), &header, sizeof header);
    std::size_t at = sizeof header;
    for_each_result_part(r, [&](const auto& part) {
        const std::size_t bytes = part.size() * sizeof(part[0]);
        if (bytes > 0) std::memcpy(buf.data() + at, part.data(), bytes);
        at += bytes;
    });
    return buf;
}

TileMessage unpack_tile_message(const std::uint8_t* data, std::size_t size) {
    protocol::ResultHeader header;
    if (size < sizeof header) throw TileMessageError("short result message");
    std::memcpy(&header, data, sizeof header);
    if (header.form == protocol::ResultForm::PngPieces)
        return unpack_png_pieces(header, data, size);
    if (header.form != protocol::ResultForm::FloatPixels) {
        throw TileMessageError("result message of an unknown form");
    }
    const Tile& tile = header.tile;
    const std::size_t per_pixel = result_bytes_per_pixel();
    const std::size_t payload = size - sizeof header;
    // Checked by division, so that a corrupt tile size cannot overflow the expected length.
    if (tile.width < 0 || tile.height < 0 || payload % per_pixel != 0 ||
        payload / per_pixel != tile.pixel_count()) {
        throw TileMessageError("result message of " + std::to_string(size) +
                               " bytes does not match its tile");
    }
    TileMessage m = message_of(header);
    const std::size_t n = tile.pixel_count();
    std::size_t at = sizeof header;
    for_each_result_part(m.result, [&](auto& part) {
        part.resize(n);
        const std::size_t bytes = n * sizeof(part[0]);
        if (bytes > 0) std::memcpy(part.data(), data + at, bytes);
        at += bytes;
    });
    return m;
}

}  // namespace fastrt::mpi
