// Images built in code for the image writers' tests.
#pragma once

#include "common/image/image.h"

namespace fastrt::testing {

// Deterministic values covering below 0, [0, 1] and above 1, different per pixel and channel,
// so that a writer that clamps, swaps channels or misplaces a row changes the output.
inline Image make_pattern(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const float t = static_cast<float>((x * 7 + y * 13) % 29) / 23.0f;  // [0, 1.22]
            image.at(x, y) = Vec3(t - 0.1f, 1.0f - t, 0.5f * t + 0.01f * static_cast<float>(y));
        }
    }
    return image;
}

}  // namespace fastrt::testing
