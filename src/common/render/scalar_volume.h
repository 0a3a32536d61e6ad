// Tachyon's SCALARVOL as fastrt renders it (scene.h's ScalarVolume, docs/tachyon-shading.md):
// where a ray meets a volume's box, and what the grid adds along the ray. Pure functions of the
// scene's data: no state, no randomness (invariant 1).
#pragma once

#include <cstdint>
#include <vector>

#include "common/base/math.h"
#include "common/render/ray.h"
#include "common/scene/scene.h"

namespace fastrt {

// The nearest place along a ray where it meets a volume's box, entering it or (from inside)
// leaving it, as Tachyon's box object is met.
struct VolumeBoxHit {
    float t = 0.0f;
    std::uint32_t volume = 0;  // index into scene.scalar_volumes
};

// The nearest box face of `volumes` that `ray` meets at a distance in (epsilon, t_max), epsilon
// a small fraction of the box's size and distance (so a ray continued from a face does not meet
// that face again). False where it meets none.
bool first_volume_box(const std::vector<ScalarVolume>& volumes, const Ray& ray, float t_max,
                      VolumeBoxHit& hit);

// What the grid adds along a ray: the emitted colour and the opacity in [0, 1] the samples
// built up (the rest, 1 - opacity, lets through what lies behind).
struct VolumeMarch {
    Vec3 color{0.0f};
    float opacity = 0.0f;
};

// The march along `ray` through the part of the box in front of its origin, whatever other
// geometry lies inside (as Tachyon's volume texture): samples at steps of |box| / |dims| from
// where the ray enters the box (or its origin, inside it), each at its nearest voxel. A volume
// without values gives nothing here (the integrator shows its flat colour).
VolumeMarch march_scalar_volume(const ScalarVolume& volume, const Ray& ray);

// Tachyon's colour of a sample s in [0, 1]: black to red (s < 1/4), to yellow (s < 3/4), to
// white (s = 1).
Vec3 scalar_ramp(float s);

}  // namespace fastrt
