// The 8-bit sRGB code of a linear value (common/image/image_io.h, to_srgb8) without a std::pow
// per channel: the PNG writers quantise three channels of every pixel, and on fastrt-mpi's
// master that was most of the CPU it spends while the workers render.
//
// The table holds, for each range of floats that share their exponent and top 7 mantissa bits,
// the code at the range's start and the (at most two) floats inside it where the code goes up;
// both are found with the formula itself when the table is built, so the codes are the
// formula's to the bit wherever the formula is monotone. tests/srgb8_table_test.cpp checks
// every float between the linear segment and 1 against the formula.
#pragma once

#include <cstdint>

namespace fastrt {

// The formula, as to_srgb8 computed it: clamp, the sRGB curve (std::pow), * 255, round half
// up. Non-finite values give 0.
std::uint8_t srgb8_by_formula(float linear);

// The same code from the table.
std::uint8_t srgb8_by_table(float linear);

}  // namespace fastrt
