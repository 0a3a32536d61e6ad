// A linear-RGB float image, row-major, row 0 at the top.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/base/math.h"

namespace fastrt {

// How linear values become the 8-bit codes of a PNG (and of the contrast the adaptive sampler
// measures). Srgb: the sRGB curve (fastrt's default). Direct: the clamped value times 255, as
// Tachyon writes its images, so a Tachyon scene looks in fastrt as it does in Tachyon.
enum class DisplayEncoding : std::uint8_t { Srgb, Direct };

struct Image {
    int width = 0;
    int height = 0;
    std::vector<Vec3> pixels;  // width * height, index y * width + x

    Image() = default;
    Image(int w, int h, Vec3 fill = Vec3(0.0f))
        : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, fill) {}

    Vec3& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
    const Vec3& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

}  // namespace fastrt
