// The whole image being assembled from tiles, plus which pixels were refined: 13 bytes a
// pixel, held until the end. fastrt streams its PNG instead when nothing else needs the whole
// image (src/app/render_job.h, can_stream_png); fastrt-mpi always keeps the film, since its tiles
// arrive in any order.
#pragma once

#include <cstdint>
#include <vector>

#include "common/image/image.h"
#include "common/tile/tile.h"
#include "common/tile/tile_sink.h"

namespace fastrt {

class Film : public TileSink {
  public:
    Film(int width, int height);

    // Copies a finished tile into place; tiles may arrive in any order.
    void add_tile(const TileResult& result) override;

    const Image& image() const { return image_; }
    const std::vector<std::uint8_t>& refined() const { return refined_; }

    // The paper's Figure 1: the image with refined pixels painted red.
    Image refinement_heatmap() const;

  private:
    Image image_;
    std::vector<std::uint8_t> refined_;
};

}  // namespace fastrt
