#include "mpi/tile_message.h"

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

std::vector<std::uint8_t> pack_tile_message(std::int32_t tile_id, const TileResult& r,
                                            double render_seconds) {
    protocol::ResultHeader header;
    header.tile_id = tile_id;
    header.tile = r.tile;
    header.stats = r.stats;
    header.render_seconds = render_seconds;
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
    const Tile& tile = header.tile;
    const std::size_t per_pixel = result_bytes_per_pixel();
    const std::size_t payload = size - sizeof header;
    // Checked by division, so that a corrupt tile size cannot overflow the expected length.
    if (tile.width < 0 || tile.height < 0 || payload % per_pixel != 0 ||
        payload / per_pixel != tile.pixel_count()) {
        throw TileMessageError("result message of " + std::to_string(size) +
                               " bytes does not match its tile");
    }
    TileMessage m;
    m.tile_id = header.tile_id;
    m.render_seconds = header.render_seconds;
    m.result.tile = tile;
    m.result.stats = header.stats;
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
