// Jittered stratified sample positions in the unit square.
#pragma once

#include <cmath>

#include "common/math.h"

namespace fastrt {

// Sample `i` of `n` lies in cell (i % cols, i / cols) of a cols x rows grid that covers the
// square (cols = ceil(sqrt(n))), jittered inside the cell by (u1, u2) in [0,1)^2. For square n
// (9, 16, 25) this is classic jittered sampling.
inline Vec2 stratified_sample(int i, int n, float u1, float u2) {
    const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<float>(n))));
    const int rows = (n + cols - 1) / cols;
    const int cx = i % cols;
    const int cy = i / cols;
    return Vec2((static_cast<float>(cx) + u1) / static_cast<float>(cols),
                (static_cast<float>(cy) + u2) / static_cast<float>(rows));
}

}  // namespace fastrt
