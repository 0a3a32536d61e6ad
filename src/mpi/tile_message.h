// The Tag::Result message (mpi/protocol.h) as bytes: ResultHeader, then each part of the
// tile's result in the order of for_each_result_part. The only code that packs or unpacks it,
// for the worker and the master loops alike; plain bytes, no MPI.
#pragma once

#include <climits>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "common/tile/tile.h"
#include "mpi/protocol.h"

namespace fastrt::mpi {

// A message that cannot be a result: too short, or not the size its header's tile implies.
class TileMessageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct TileMessage {
    std::int32_t tile_id = -1;
    TileResult result;
    double render_seconds = 0.0;
};

// The parts that follow the header, in the order they travel; each holds one element per
// pixel of the tile. Packing, unpacking and the size check all walk this one list.
template <typename Result, typename Visit>
void for_each_result_part(Result& result, Visit&& visit) {
    static_assert(sizeof(Vec3) == 3 * sizeof(float), "pixels travel as packed float RGB");
    visit(result.pixels);
    visit(result.refined);
}

// Bytes per pixel over all parts.
std::size_t result_bytes_per_pixel();

// The size of the message for `tile`'s result as FloatPixels, header included: more than its
// PngPieces form (at most about 3 bytes a pixel, a row's filter byte and a few bytes a piece).
std::size_t tile_message_bytes(const Tile& tile);

// A result travels as one message, and MPI counts are int.
inline constexpr std::size_t kMaxTileMessageBytes = INT_MAX;

// One buffer, one message per tile: PngPieces when result.png_pieces is not empty, else
// FloatPixels. Throws TileMessageError when a part does not hold one element per pixel (one
// PngPiece per kPngPieceRows rows, their bytes in png_bytes) of result.tile.
std::vector<std::uint8_t> pack_tile_message(std::int32_t tile_id, const TileResult& result,
                                            double render_seconds);

// Throws TileMessageError when `size` bytes are not a whole result for the tile in their
// header: a corrupt or foreign message must not write outside the film.
TileMessage unpack_tile_message(const std::uint8_t* data, std::size_t size);

}  // namespace fastrt::mpi
