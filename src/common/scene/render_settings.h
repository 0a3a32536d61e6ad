// How to sample and how deep to trace. Defaults here are the documented defaults; the scene's
// "sampling" block and then the command line override them.
#pragma once

#include <cstdint>

namespace fastrt {

// Bounds the loaders, the command line and the codec enforce.
constexpr int kMaxCornerSampleFactor = 16;
constexpr float kMaxNoiseSigmas = 16.0f;
constexpr float kMaxCornerWeight = 64.0f;

struct RenderSettings {
    bool adaptive_aa = true;       // corner grid + refinement; off = aa_samples per pixel
    bool adaptive_shadows = true;  // probe shadow rays first; off = shadow_samples always
    bool hard_shadows = false;     // area lights act as points at their centre (Tachyon's look)
    int aa_samples = 9;            // jittered samples per refined (or naive) pixel
    float aa_threshold = 0.01f;    // max corner contrast (sRGB-encoded, per channel) unrefined
    int shadow_samples = 9;        // random points on an area light when sampled
    int shadow_probes = 5;         // visibility probes of the adaptive test: 4, 5 or 9
    // Pixel corners decide refinement and are shared by 4 pixels, so their sampled estimates
    // (area lights, ambient occlusion) take this many times the samples (docs/sampling.md).
    int corner_sample_factor = 4;
    // Corner differences within this many standard deviations of the corners' own sampling
    // noise do not refine a pixel; 0 = the paper's plain contrast test.
    float aa_noise_sigmas = 2.0f;
    // A refined pixel's value also counts its 4 corner rays, together worth this many
    // stratified samples (AdaptiveSampler::corner_share); 0 = the paper's, jittered alone.
    float aa_corner_weight = 2.0f;
    int max_depth = 5;       // reflection/refraction bounces after the camera ray
    std::uint64_t seed = 1;  // keys the counter-based random numbers
};

}  // namespace fastrt
