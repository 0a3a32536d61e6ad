// A worker's half of rank 0's streamed PNG: the rows of each finished full-width tile become
// pieces of the image's PNG (common/image/png_pieces.h) on the renderer's threads, so that rank 0
// only writes them in order. The pieces are the bytes rank 0 or fastrt would make of the
// same rows.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include "common/image/png_pieces.h"
#include "common/tile/tile.h"
#include "worker/tile_renderer.h"

namespace fastrt {

class TilePngEncoder {
  public:
    TilePngEncoder(int image_width, int image_height, TileRenderer& threads);

    // result.png_pieces and png_bytes replace its pixels and refinement mask. Throws
    // std::logic_error for a tile that is not whole pieces of the image, or holds a pixel that
    // is not finite (what rank 0 refuses in a FloatPixels result).
    void encode(TileResult& result);

  private:
    int width_;
    int height_;
    TileRenderer& threads_;
    tbb::enumerable_thread_specific<std::unique_ptr<PngPieceEncoder>> encoders_;
    std::vector<std::vector<std::uint8_t>> piece_bytes_;  // per piece of the tile
};

}  // namespace fastrt
