// How much light reaches a point along a shadow or ambient-occlusion ray when some surfaces
// are transparent (Tachyon's shadow filter, docs/tachyon-shading.md): each crossing of a
// transparent surface scales the light by its material's transmit (filter on) or leaves it
// whole (filter off); any other surface blocks. Only scenes whose plan has
// `transparent_shadows` use it; the others keep Accel::occluded, bit for bit.
#pragma once

#include <cstdint>
#include <vector>

#include "common/render/accel.h"
#include "common/render/ray.h"
#include "common/scene/scene.h"

namespace fastrt {

// A material with transmit at or below this casts a full shadow (Tachyon: opacity >= 0.99999).
constexpr float kShadowCastingTransmit = 1e-5f;

// True when a material lets light through to shadow and AO rays.
inline bool passes_shadow_rays(const Material& m) {
    return m.transmit > kShadowCastingTransmit;
}

class ShadowTransmittance {
  public:
    ShadowTransmittance(const Scene& scene, const Accel& accel);

    // The fraction of light in [0, 1] passing along `ray` with t in (0, t_max). Walks the
    // surfaces nearest first (one Accel::intersect per segment, so whatever Accel skips, such
    // as clipped geometry, is skipped here too) and adds one to `rays` per segment traced.
    float along(const Ray& ray, float t_max, std::uint64_t& rays) const;

  private:
    const Accel& accel_;
    std::vector<float> factor_;  // per material: 0 blocks, else the scale per crossing
};

}  // namespace fastrt
