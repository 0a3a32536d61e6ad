#include "common/scene/image_files.h"

#include <utility>

#include "common/base/input_limits.h"

namespace fastrt {

TextureImageRead read_texture_image_file(const std::string& path, const std::string& name) {
    RasterRead read = read_ppm_tga(path, name, kMaxTextureTexels, kMaxImageFillBytes);
    TextureImageRead out;
    out.status = read.status;
    out.problem = std::move(read.problem);
    out.image.name = name;
    if (read.status != RasterStatus::Unreadable) {
        out.image.width = read.raster.width;
        out.image.height = read.raster.height;
        out.image.depth = 1;
        out.image.rgb = std::move(read.raster.rgb);
    }
    return out;
}

TextureImage stand_in_texture_image(const std::string& name) {
    constexpr int kSide = 4;
    TextureImage image;
    image.name = name;
    image.width = kSide;
    image.height = kSide;
    image.depth = 1;
    image.rgb.assign(3 * kSide * kSide, 255);
    return image;
}

}  // namespace fastrt
