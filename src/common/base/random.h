// Counter-based random numbers: every value is a pure function of its key, so a pixel's
// samples are the same whichever thread, rank or tile computes them (invariant 1,
// docs/architecture.md).
#pragma once

#include <cstdint>

namespace fastrt {

// SplitMix64's finaliser: a bijective 64-bit mix with good avalanche.
constexpr std::uint64_t mix64(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// Which family of samples a key belongs to, so that pixel-corner and pixel-interior streams
// never collide even when their indices do.
enum class SampleDomain : std::uint32_t { PixelSample = 1, PixelCorner = 2 };

// Identifies one camera path: the point on the image plane it starts from.
struct PathKey {
    SampleDomain domain = SampleDomain::PixelSample;
    std::uint64_t index = 0;   // pixel index (y * width + x) or corner index (y * (width+1) + x)
    std::uint32_t sample = 0;  // sample number within that pixel
};

// 64 random bits, and a uniform float in [0, 1), for (seed, path, dimension). `dimension` separates
// the uses inside one path (bounce depth, light, light sample, axis).
inline std::uint64_t random_bits(std::uint64_t seed, const PathKey& key, std::uint64_t dimension) {
    std::uint64_t h = mix64(seed);
    h = mix64(h ^ static_cast<std::uint64_t>(key.domain));
    h = mix64(h ^ key.index);
    h = mix64(h ^ key.sample);
    return mix64(h ^ dimension);
}

inline float random_float(std::uint64_t seed, const PathKey& key, std::uint64_t dimension) {
    // 24 high bits give every float in [0,1) a multiple of 2^-24: never rounds up to 1.
    return static_cast<float>(random_bits(seed, key, dimension) >> 40) * (1.0f / 16777216.0f);
}

// Packs the parts of a dimension; each field has room far beyond what the renderer uses.
constexpr std::uint64_t make_dimension(std::uint32_t depth, std::uint32_t light,
                                       std::uint32_t sample, std::uint32_t axis) {
    return (static_cast<std::uint64_t>(depth) << 48) | (static_cast<std::uint64_t>(light) << 32) |
           (static_cast<std::uint64_t>(sample) << 8) | axis;
}

}  // namespace fastrt
