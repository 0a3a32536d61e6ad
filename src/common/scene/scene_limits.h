// The limits every scene source (JSON, Tachyon, the command line) checks against, so that the
// same image is accepted or refused whichever way its size is given.
#pragma once

#include <cstdint>

namespace fastrt {

// An image side, in pixels.
inline constexpr std::int64_t kMaxImageSide = 65536;
// width x height: 2^28 pixels, 3.2 GiB of float film; bounds what a small input can allocate.
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{1} << 28;

}  // namespace fastrt
