// Points on area lights as seen from a shading point: the probes the adaptive shadow test
// aims at, and uniformly distributed sample points.
#pragma once

#include <array>

#include "common/math.h"
#include "common/scene.h"

namespace fastrt {

// Rect: the parallelogram's 4 corners. Sphere: the sphere's silhouette as seen from `p` is
// approximated by the disk through its centre facing `p`; its corners are 4 points on the
// rim along an orthonormal basis of that disk.
std::array<Vec3, 4> light_corners(const Light& light, Vec3 p);

// The adaptive shadow test's probe points: `count` = 4 (the corners), 5 (corners and centre)
// or 9 (rect: a 3x3 grid over the parallelogram; sphere: 8 rim points and the centre).
// Writes them to `out` and returns how many it wrote.
int light_probes(const Light& light, Vec3 p, int count, std::array<Vec3, 9>& out);

// A point on the light for `u` in [0,1)^2: uniform over the parallelogram, or uniform over
// the sphere's facing disk (concentric mapping, so strata stay compact).
Vec3 sample_light_point(const Light& light, Vec3 p, Vec2 u);

}  // namespace fastrt
