// Where finished tiles go on the master: the whole film, or something that consumes them as
// they arrive (fastrt's streamed PNG: common/image/row_assembler.h feeding a PngStreamWriter).
#pragma once

#include "common/tile/tile.h"

namespace fastrt {

class TileSink {
  public:
    virtual ~TileSink() = default;

    // Takes a finished tile (each tile once; the tiles of a frame cover it exactly).
    virtual void add_tile(const TileResult& result) = 0;
};

}  // namespace fastrt
