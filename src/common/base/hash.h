// A fast, non-cryptographic 64-bit hash of a byte range, used for scene fingerprints and
// checkpoint checksums. It guards against accidents (torn writes, flipped bits, a changed
// setting), not against an adversary.
#pragma once

#include <cinttypes>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "common/base/random.h"

namespace fastrt {

namespace hash_detail {

// Little-endian loads, so a hash is the same on every host (checkpoints move between machines).
inline std::uint64_t load_u64_le(const unsigned char* p) {
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
    return v;
}

}  // namespace hash_detail

// The algorithm (fixed: checkpoints store its values, so changing it is a format change):
//   four lanes start at mix64(seed ^ size ^ lane constant i);
//   each 32-byte block feeds its four little-endian u64 words w0..w3 as lane_i = mix64(lane_i ^
//   w_i) (four independent chains, so the CPU overlaps their multiplies); the 0..31 remaining bytes
//   go as whole words into the next lanes in turn, and a last partial word is zero-padded; the
//   lanes fold in order, h = mix64(h ^ lane_i), and a final mix64 avalanches the result.
// The size enters at the start, so inputs that differ only by trailing zero bytes differ.
inline std::uint64_t hash_bytes(const void* data, std::size_t size, std::uint64_t seed = 0) {
    const auto* p = static_cast<const unsigned char*>(data);
    constexpr std::uint64_t kLane[4] = {0x243f6a8885a308d3ull, 0x13198a2e03707344ull,
                                        0xa4093822299f31d0ull, 0x082efa98ec4e6c89ull};
    std::uint64_t lane[4];
    for (int i = 0; i < 4; ++i) lane[i] = mix64(seed ^ static_cast<std::uint64_t>(size) ^ kLane[i]);

    std::size_t n = size;
    for (; n >= 32; n -= 32, p += 32) {
        for (int i = 0; i < 4; ++i) lane[i] = mix64(lane[i] ^ hash_detail::load_u64_le(p + 8 * i));
    }
    // n < 32 here, so at most 3 whole words; `i < 3` says so to the compiler, which otherwise
    // warns that a 5th iteration would overrun `lane` for some constant sizes.
    int i = 0;
    for (; n >= 8 && i < 3; n -= 8, p += 8, ++i) {
        lane[i] = mix64(lane[i] ^ hash_detail::load_u64_le(p));
    }
    if (n > 0) {
        unsigned char last[8] = {};
        for (std::size_t k = 0; k < n; ++k) last[k] = p[k];
        lane[i] = mix64(lane[i] ^ hash_detail::load_u64_le(last));
    }

    std::uint64_t h = seed;
    for (int k = 0; k < 4; ++k) h = mix64(h ^ lane[k]);
    return mix64(h);
}

// "0x0123456789abcdef": how messages show a hash or fingerprint.
inline std::string hex64(std::uint64_t v) {
    char text[19];
    std::snprintf(text, sizeof text, "0x%016" PRIx64, v);
    return text;
}

}  // namespace fastrt
