// How to sample and how deep to trace. Defaults here are the documented defaults; the scene's
// "sampling" block and then the command line override them.
#pragma once

#include <cstdint>

namespace fastrt {

struct RenderSettings {
    bool adaptive_aa = true;       // corner grid + refinement; off = aa_samples per pixel
    bool adaptive_shadows = true;  // probe shadow rays first; off = shadow_samples always
    bool hard_shadows = false;     // area lights act as points at their centre (Tachyon's look)
    int aa_samples = 9;            // jittered samples per refined (or naive) pixel
    float aa_threshold = 0.01f;    // max corner contrast (sRGB-encoded, per channel) unrefined
    int shadow_samples = 9;        // random points on an area light when sampled
    int shadow_probes = 5;         // visibility probes of the adaptive test: 4, 5 or 9
    int max_depth = 5;             // reflection/refraction bounces after the camera ray
    std::uint64_t seed = 1;        // keys the counter-based random numbers
};

}  // namespace fastrt
