// Tachyon's per-hit shading modifiers that VMD's materials use (docs/tachyon-shading.md): the
// outline factor on diffuse light and Raster3D's angle-dependent opacity. Both depend on the
// cosine between the shading normal and the incoming ray only, so either sign works.
#pragma once

#include <cmath>

#include "common/base/math.h"

namespace fastrt {

// Factor on the diffuse light: 1 face-on, falling to 1 - outline at the silhouette; a wider
// outline (outline_width towards 1) darkens more of the surface.
inline float outline_factor(float outline, float outline_width, float cos_view) {
    const float sin2 = glm::max(0.0f, 1.0f - cos_view * cos_view);
    const float edge = 1.0f - std::pow(sin2, (1.0f - outline_width) * 32.0f);
    return (1.0f - outline) + edge * outline;
}

// Raster3D's opacity for a surface of nominal `opacity`: close to it face-on for opaque
// surfaces, much clearer face-on for clear ones, and fully opaque at the silhouette.
inline float raster3d_opacity(float opacity, float cos_view) {
    const float c = 1.0f + std::cos(kPi * (1.0f - opacity) * cos_view);
    return 0.25f * c * c;
}

}  // namespace fastrt
