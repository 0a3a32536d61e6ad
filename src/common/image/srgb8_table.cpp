#include "common/image/srgb8_table.h"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace fastrt {
namespace {

// The curve's linear segment ends here (IEC 61966-2-1); below it the formula is one multiply.
constexpr float kLinearEnd = 0.0031308f;

float curve(float linear) {
    if (!(linear > 0.0f)) return 0.0f;  // also NaN
    if (linear >= 1.0f) return 1.0f;
    if (linear <= kLinearEnd) return 12.92f * linear;
    return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

std::uint32_t bits_of(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}

float float_of(std::uint32_t b) {
    float f;
    std::memcpy(&f, &b, sizeof f);
    return f;
}

// Ranges of 2^16 consecutive floats (same exponent, same top 7 mantissa bits) from the one
// holding kLinearEnd (bits 0x3b4d2e1c) up to 1.0 (0x3f800000); checked when the table is made.
constexpr int kRangeShift = 16;
constexpr std::uint32_t kFirstRange = 0x3b4d;
constexpr std::uint32_t kEndRange = 0x3f80;

struct Range {
    std::uint8_t code = 0;  // at the range's first float above kLinearEnd
    std::array<float, 2> steps{std::numeric_limits<float>::infinity(),
                               std::numeric_limits<float>::infinity()};  // code + 1, + 2 from
};

// The first float in [lo, hi] whose code is above `code` (hi + 1 ulp when none is), by
// bisection on the floats' bit patterns.
std::uint32_t first_above(std::uint32_t lo, std::uint32_t hi, std::uint8_t code) {
    std::uint32_t a = lo, b = hi + 1;
    while (a < b) {
        const std::uint32_t mid = a + (b - a) / 2;
        if (srgb8_by_formula(float_of(mid)) > code) {
            b = mid;
        } else {
            a = mid + 1;
        }
    }
    return a;
}

struct Table {
    std::vector<Range> ranges = std::vector<Range>(kEndRange - kFirstRange);

    Table() {
        if (bits_of(kLinearEnd) >> kRangeShift != kFirstRange ||
            bits_of(1.0f) >> kRangeShift != kEndRange) {
            throw std::logic_error("srgb8 table: floats are not IEEE 754 binary32");
        }
        for (std::uint32_t r = kFirstRange; r < kEndRange; ++r) {
            Range& range = ranges[r - kFirstRange];
            std::uint32_t lo = r << kRangeShift;
            const std::uint32_t hi = lo + (1u << kRangeShift) - 1;
            if (float_of(lo) <= kLinearEnd) lo = bits_of(kLinearEnd) + 1;
            range.code = srgb8_by_formula(float_of(lo));
            std::uint8_t code = range.code;
            std::uint32_t from = lo;
            for (float& step : range.steps) {
                from = first_above(from, hi, code);
                if (from > hi) break;
                step = float_of(from);
                if (srgb8_by_formula(step) != code + 1) {
                    throw std::logic_error("srgb8 table: the code skips one inside a range");
                }
                ++code;
            }
            if (from <= hi && first_above(from, hi, code) <= hi) {
                throw std::logic_error("srgb8 table: more than two steps inside one range");
            }
        }
    }
};

}  // namespace

std::uint8_t srgb8_by_formula(float linear) {
    if (!std::isfinite(linear)) return 0;
    const float code = curve(linear) * 255.0f;  // in [0, 255]
    return static_cast<std::uint8_t>(code + 0.5f);
}

std::uint8_t srgb8_by_table(float linear) {
    if (!(linear > kLinearEnd) || !(linear < 1.0f)) return srgb8_by_formula(linear);
    static const Table table;
    const Range& range = table.ranges[(bits_of(linear) >> kRangeShift) - kFirstRange];
    return static_cast<std::uint8_t>(range.code + (linear >= range.steps[0]) +
                                     (linear >= range.steps[1]));
}

}  // namespace fastrt
