// The coordinate range the renderer handles (docs/scene-format.md, "Value limits"). Embree
// builds and traverses its BVH in single precision: a ground sphere around the camera renders
// up to radius 9e17 and vanishes without an error at 1e18 (bounds 2e18 across). Every position
// and size a scene gives (after its transform) is kept within kMaxCoordinate of the world
// origin, so camera-relative coordinates (RenderContext) stay within 3e17, a factor 6 short of
// the failure. Positions are double in the scene model, but the BVH is still float.
#pragma once

#include <cmath>

#include "common/base/math.h"
#include "common/scene/value_bounds.h"

namespace fastrt {

inline constexpr double kMaxCoordinate = 1e17;
// Planes and infinite cylinders, which have no bounds, are hit only within this of the camera
// on each axis (Accel), so that every ray spawned from a hit starts inside Embree's range
// (1.844e18; beyond it Embree aborts).
inline constexpr double kMaxHitCoordinate = 1e18;

// A coordinate of a position, or a component of an edge or axis vector.
inline Bounds coordinate_bounds() {
    return Bounds::closed(-kMaxCoordinate, kMaxCoordinate);
}
// A radius or other length.
inline Bounds size_bounds() {
    return Bounds::closed(0, kMaxCoordinate);
}
inline bool within_coordinate_range(DVec3 p) {
    return std::fabs(p.x) <= kMaxCoordinate && std::fabs(p.y) <= kMaxCoordinate &&
           std::fabs(p.z) <= kMaxCoordinate;
}

}  // namespace fastrt
