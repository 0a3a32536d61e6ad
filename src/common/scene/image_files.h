// Texture images read from PPM and TGA files (Tachyon's TEXFUNC 7 to 10, JSON "images"
// entries with a "file"), and the stand-in Tachyon renders when a file cannot be read.
#pragma once

#include <cstdint>
#include <string>

#include "common/image/ppm_tga_read.h"
#include "common/scene/scene.h"

namespace fastrt {

// Pixel data a truncated image file may be missing and still be read (zero-filled, as Tachyon
// renders it); past that it counts as unreadable, so a short file cannot make fastrt allocate
// far more than it holds.
inline constexpr std::uint64_t kMaxImageFillBytes = std::uint64_t{16} << 20;

// The image file at `path` (its format chosen by `name`, as Tachyon's readimage chooses it) as
// a 2-D TextureImage called `name`; read.status says whether it is usable.
struct TextureImageRead {
    TextureImage image;
    RasterStatus status = RasterStatus::Unreadable;
    std::string problem;
};
TextureImageRead read_texture_image_file(const std::string& path, const std::string& name);

// What Tachyon renders in place of an image it cannot read ("Faking it using solid gray"):
// 4 x 4 texels of code 255, so the texture colour is exactly 1 (white).
TextureImage stand_in_texture_image(const std::string& name);

}  // namespace fastrt
