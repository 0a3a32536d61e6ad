// Values of command-line options, read strictly: a number means what it says in decimal or is
// refused, never reinterpreted (C's octal "0100" = 64, a seed "-1" wrapped to 2^64-1, "nan"
// that turns a test off), and an empty file name is an error rather than "the default".
//
// Accepted: an integer is decimal digits with an optional leading '-' (there only to be
// refused by the range with its value shown); leading zeros are decimal ("0100" is 100). A
// real is the same with an optional fraction (".5" and "5." too) and an optional exponent
// ("1e-3"). Refused: '+', spaces, hex, "nan", "inf", a fraction or an exponent in an integer,
// anything after the number. Every failure throws std::invalid_argument with the reason, the
// option's value quoted with quote_text(); the caller puts the option's name in front.
#pragma once

#include <cstdint>
#include <string_view>

#include "common/scene/value_bounds.h"

namespace fastrt {

// An integer option in `bounds` (whose lower end is >= 0) and at most `max` (the field type's
// largest value). Messages: `expected a decimal integer, got "0x40"`, `must be in [1, 65536],
// got 0`, `too large (at most 18446744073709551615), got 18446744073709551616`.
std::uint64_t read_integer_option(std::string_view text, const Bounds& bounds, std::uint64_t max);

// A real option: finite, in `bounds`, and at most `max_magnitude` in size (FLT_MAX for a float
// field, so that it cannot become infinity). Messages: `expected a decimal number, got "nan"`,
// `must be >= 0, got -1`, `must be finite, got 1e400`, `too large for single precision, got
// 1e39`.
double read_real_option(std::string_view text, const Bounds& bounds, double max_magnitude);

// A file name option: refused when empty ("" would otherwise mean the default, or the current
// folder). Message: `empty file name`.
void check_file_name_option(std::string_view text);

}  // namespace fastrt
