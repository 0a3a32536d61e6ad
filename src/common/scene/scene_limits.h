// The limits every scene source (JSON, Tachyon, the command line) checks against, so that the
// same image is accepted or refused whichever way its size is given.
#pragma once

// kMaxImageSide and kMaxImagePixels live with the file-size limits, in the base layer, because
// an image read from a file (--reference) is held to the same limits.
#include "common/base/input_limits.h"
#include "common/scene/value_bounds.h"

#include <cstdint>
#include <string>

namespace fastrt {

// The range of an image side, whichever way it is given (JSON "image", Tachyon RESOLUTION,
// --width and --height): one interval, one "must be in [1, 65536], got 0".
inline Bounds image_side_bounds() {
    return Bounds::closed(1, static_cast<double>(kMaxImageSide));
}

// The message for sides each in range whose product is not: "too large, 70000x70000 =
// 4900000000 pixels (max 268435456)".
inline std::string image_area_violation(std::int64_t width, std::int64_t height) {
    return "too large, " + std::to_string(width) + "x" + std::to_string(height) + " = " +
           std::to_string(width * height) + " pixels (max " + std::to_string(kMaxImagePixels) + ")";
}

}  // namespace fastrt
