// Rays, hits and the robust origin offset for rays spawned from surfaces.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "common/base/math.h"

namespace fastrt {

struct Ray {
    Vec3 origin{0.0f};
    Vec3 dir{0.0f, 0.0f, 1.0f};  // unit length
};

struct Hit {
    float t = std::numeric_limits<float>::infinity();
    Vec3 position{0.0f};          // on the surface (re-projected, not origin + t * dir)
    Vec3 geometric_normal{0.0f};  // unit, the surface's own orientation
    Vec3 shading_normal{0.0f};    // unit, interpolated where the mesh has normals
    std::uint32_t material = 0;
    Vec3 color{1.0f};  // interpolated vertex colour (multiplies diffuse and ambient), else 1
};

namespace detail {
inline std::int32_t float_bits(float f) {
    std::int32_t i;
    std::memcpy(&i, &f, sizeof i);
    return i;
}
inline float bits_float(std::int32_t i) {
    float f;
    std::memcpy(&f, &i, sizeof f);
    return f;
}
}  // namespace detail

// Moves `p` off the surface along `n` (pointing to the side the new ray leaves from) by a
// number of float ULPs, so the offset scales with |p| instead of being a fixed epsilon. Near
// the origin, where ULPs are tiny, a small absolute offset takes over. (After Waechter and
// Binder, "A Fast and Robust Method for Avoiding Self-Intersection", Ray Tracing Gems, 2019.)
inline Vec3 offset_ray_origin(Vec3 p, Vec3 n) {
    constexpr float kAbsoluteRegion = 1.0f / 32.0f;
    constexpr float kAbsoluteScale = 1.0f / 65536.0f;
    constexpr float kUlpScale = 256.0f;
    Vec3 out;
    for (int a = 0; a < 3; ++a) {
        const auto ulps = static_cast<std::int32_t>(kUlpScale * n[a]);
        const std::int32_t step = p[a] < 0.0f ? -ulps : ulps;
        const float moved = detail::bits_float(detail::float_bits(p[a]) + step);
        out[a] = std::fabs(p[a]) < kAbsoluteRegion ? p[a] + kAbsoluteScale * n[a] : moved;
    }
    return out;
}

// The side of a surface (its geometric normal, or the negation) that a ray along `dir` leaves
// from: the one `dir` points into. Shadow rays towards a light behind the geometric surface
// (an interpolated normal can face it) and walks through transparent surfaces both need it.
inline Vec3 side_towards(Vec3 geometric_normal, Vec3 dir) {
    return glm::dot(dir, geometric_normal) >= 0.0f ? geometric_normal : -geometric_normal;
}

}  // namespace fastrt
