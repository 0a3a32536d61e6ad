// Jittered stratified sample positions in the unit square.
#pragma once

#include <cmath>

#include "common/math.h"

namespace fastrt {

// The grid of n cells closest to square: rows = the largest divisor of n not above sqrt(n),
// cols = n / rows. Every cell is used, so the samples cover the whole square (a ceil(sqrt(n))
// grid with cells left over would never sample them: 8 samples on a 3x3 grid miss a ninth).
// Prime n gives n x 1 strips.
inline int stratified_rows(int n) {
    int rows = static_cast<int>(std::sqrt(static_cast<double>(n)));
    while (rows > 1 && n % rows != 0) --rows;
    return rows < 1 ? 1 : rows;
}

// Sample `i` of `n` lies in cell (i % cols, i / cols) of the cols x rows grid above, jittered
// inside the cell by (u1, u2) in [0,1)^2. For square n (9, 16, 25) this is classic jittered
// sampling.
inline Vec2 stratified_sample(int i, int n, float u1, float u2) {
    const int rows = stratified_rows(n);
    const int cols = n / rows;
    const int cx = i % cols;
    const int cy = i / cols;
    return Vec2((static_cast<float>(cx) + u1) / static_cast<float>(cols),
                (static_cast<float>(cy) + u2) / static_cast<float>(rows));
}

}  // namespace fastrt
