// The largest value each radiometric factor of a scene may take (docs/scene-format.md, "Value
// limits"). A pixel is a product of such factors along a ray tree, so each one is bounded such
// that no product can reach float overflow; the static_assert below is the proof, factor by
// factor, for the worst case the loaders accept.
#pragma once

#include <cfloat>
#include <cstddef>

#include "common/scene/render_settings.h"

namespace fastrt {

// A surface's colours: diffuse, ambient and specular reflectance, and a mesh's vertex colours
// (which multiply diffuse and ambient). Physical values are at most 1.
inline constexpr double kMaxReflectance = 10;
// What emits or lights: a light's colour times intensity, the ambient light, the ambient
// occlusion colour, the background and its gradient colours, the fog colour, a material's
// emission.
inline constexpr double kMaxRadiance = 1e6;
// Ambient occlusion's factor on direct light.
inline constexpr double kMaxRescaleDirect = 10;
// A material's outline strength (Tachyon's OUTLINE; VMD's Goodsell material uses 4). The
// outline factor on diffuse light lies in [1 - outline, 1], so its size is at most
// kMaxOutline - 1 where that exceeds 1.
inline constexpr double kMaxOutline = 4;
inline constexpr double kMaxOutlineGain = kMaxOutline - 1 > 1 ? kMaxOutline - 1 : 1;
// Lights in one scene (direct light is their sum at every shading point).
inline constexpr std::size_t kMaxLights = 1024;
// The attenuation 1 / (c + l*d + q*d^2) is at most this (the denominator is taken as at least
// its inverse), so a light that touches a surface stays finite.
inline constexpr float kMaxAttenuationGain = 1e3f;

namespace radiometric_bound {
// Worst case of one shading point's local colour: ambient (ambient light x ambient reflectance x
// vertex colour, plus AO colour x diffuse x vertex colour) and direct light (lights x light x
// attenuation x (diffuse x vertex colour + specular) x rescale); spot, cosine and highlight
// factors are at most 1; plus the material's emission.
// The outline factor scales the diffuse parts (AO and direct).
inline constexpr double kLocal =
    kMaxRadiance + (1 + kMaxOutlineGain) * kMaxRadiance * kMaxReflectance * kMaxReflectance +
    static_cast<double>(kMaxLights) * kMaxRadiance * kMaxAttenuationGain *
        (kMaxOutlineGain * kMaxReflectance * kMaxReflectance + kMaxReflectance) * kMaxRescaleDirect;
// A node passes at most reflect + transmit <= 2 of its weight to its children, so the nodes at
// depth k weigh at most 2^k in all: 2^(max_depth + 1) over the tree. Misses return at most
// kMaxRadiance, below kLocal.
inline constexpr double kTreeWeight = static_cast<double>(std::uint64_t{1} << 63) * 4.0;
static_assert(kBounceLimit == 64, "kTreeWeight is 2^(kBounceLimit + 1)");
// A pixel sums up to kSampleCountLimit samples before it divides; a factor 2 covers rounding.
inline constexpr double kPixel = kLocal * kTreeWeight * kSampleCountLimit * 2;
static_assert(kPixel < FLT_MAX, "the radiometric limits allow a pixel to overflow");
}  // namespace radiometric_bound

}  // namespace fastrt
