// The float whose IEEE bits are `bits`: for tests that name exact floats (NaN payloads, every
// float of a range).
#pragma once

#include <cstdint>
#include <cstring>

namespace fastrt::testing {

inline float float_from_bits(std::uint32_t bits) {
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

}  // namespace fastrt::testing
