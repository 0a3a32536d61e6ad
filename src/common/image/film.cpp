#include "common/image/film.h"

#include <algorithm>

namespace fastrt {

Film::Film(int width, int height)
    : image_(width, height), refined_(static_cast<std::size_t>(width) * height, 0) {}

void Film::add_tile(const TileResult& result) {
    const Tile& t = result.tile;
    for (int y = 0; y < t.height; ++y) {
        const std::size_t src = static_cast<std::size_t>(y) * t.width;
        const std::size_t dst = static_cast<std::size_t>(t.y0 + y) * image_.width + t.x0;
        std::copy_n(result.pixels.begin() + src, t.width, image_.pixels.begin() + dst);
        std::copy_n(result.refined.begin() + src, t.width, refined_.begin() + dst);
    }
}

Image Film::refinement_heatmap() const {
    Image out = image_;
    for (std::size_t i = 0; i < out.pixels.size(); ++i) {
        if (refined_[i]) out.pixels[i] = Vec3(1.0f, 0.0f, 0.0f);
    }
    return out;
}

}  // namespace fastrt
