// Jittered stratified sample positions in the unit square.
#pragma once

#include <cmath>
#include <cstdint>

#include "common/base/math.h"
#include "common/base/random.h"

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

// The centre of cell i of the grid above (fixed points: no jitter, no shuffle).
inline Vec2 stratum_centre(int i, int n) {
    const int rows = stratified_rows(n);
    const int cols = n / rows;
    return Vec2((static_cast<float>(i % cols) + 0.5f) / static_cast<float>(cols),
                (static_cast<float>(i / cols) + 0.5f) / static_cast<float>(rows));
}

// A bijection of [0, n) chosen by `key`: keyed xor, odd multiply and xorshift steps, each a
// bijection of [0, 2^bits), cycle-walked back into [0, n) (fewer than 2 steps on average).
inline std::uint32_t keyed_permutation(std::uint32_t i, std::uint32_t n, std::uint64_t key) {
    if (n <= 1) return 0;
    int bits = 1;
    while ((1u << bits) < n) ++bits;
    const std::uint32_t mask = (1u << bits) - 1u;
    const int shift = bits / 2 + 1;
    std::uint32_t x = i;
    do {
        x ^= static_cast<std::uint32_t>(key) & mask;
        x = (x * 0x9e3779b1u) & mask;
        x ^= x >> shift;
        x ^= static_cast<std::uint32_t>(key >> 32) & mask;
        x = (x * (static_cast<std::uint32_t>(key >> 16) | 1u)) & mask;
        x ^= x >> shift;
    } while (x >= n);
    return x;
}

// Sample `i` of `n`: one sample in each cell (i % cols, i / cols) of the cols x rows grid
// above, and at the same time one in each of n thin strips along either axis (multi-jittered
// sampling, Chiu, Shirley and Wang 1994, with the cell-independent shuffle of Kensler's
// "correlated" variant, 2013). Inside its cell the sample takes sub-column p(cy) of `rows` and
// sub-row q(cx) of `cols`, where p and q are permutations chosen by `shuffle`, then the jitter
// (u1, u2) in [0,1)^2 within that sub-cell. An edge at any angle then crosses fewer
// undecided strata than with plain jitter, and prime counts are still stratified in both
// axes (Latin hypercube) rather than in strips only.
inline Vec2 stratified_sample(int i, int n, float u1, float u2, std::uint64_t shuffle) {
    const int rows = stratified_rows(n);
    const int cols = n / rows;
    const int cx = i % cols;
    const int cy = i / cols;
    const auto sub_x = static_cast<float>(keyed_permutation(
        static_cast<std::uint32_t>(cy), static_cast<std::uint32_t>(rows), shuffle));
    const auto sub_y = static_cast<float>(keyed_permutation(
        static_cast<std::uint32_t>(cx), static_cast<std::uint32_t>(cols), mix64(shuffle)));
    return Vec2((static_cast<float>(cx) + (sub_x + u1) / static_cast<float>(rows)) /
                    static_cast<float>(cols),
                (static_cast<float>(cy) + (sub_y + u2) / static_cast<float>(cols)) /
                    static_cast<float>(rows));
}

}  // namespace fastrt
