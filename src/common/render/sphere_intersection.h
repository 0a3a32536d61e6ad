// Ray-sphere intersection that stays accurate for huge and tiny radii and for spheres far
// from the ray origin. The textbook b^2 - 4ac loses every digit when the sphere is large or
// far (b^2 and 4ac agree to many places); instead the discriminant is r^2 - |l|^2, with l the
// vector from the centre to the ray's closest approach, the near-root pair is formed without
// cancellation (q = b + sign(b) sqrt(disc), t = c / q and q). All of it in double precision,
// which leaves |f|^2 - r^2 itself accurate enough. (After Haines, Guenter and others,
// "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems, 2019.)
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace fastrt {

// The smallest t in (t_min, t_max) with |origin + t dir - centre| = radius, or -1 when none.
// t is in units of `dir` (origin + t * dir is the hit).
inline double intersect_sphere(const glm::dvec3& origin, const glm::dvec3& dir,
                               const glm::dvec3& centre, double radius, double t_min,
                               double t_max) {
    // Callers pass unit directions (to float precision); dividing by |dir|^2 keeps t exact for
    // any length without a square root.
    const double inv_len2 = 1.0 / glm::dot(dir, dir);
    const glm::dvec3 f = origin - centre;
    const double b = -glm::dot(f, dir) * inv_len2;  // t of the closest approach
    const glm::dvec3 l = f + b * dir;               // centre to the closest approach
    const double r2 = radius * radius;
    const double disc = (r2 - glm::dot(l, l)) * inv_len2;
    if (disc < 0.0) return -1.0;
    // |f|^2 - r^2 in double: its absolute error (~1e-16 |f|^2) stays far below the value for
    // any origin off the surface by more than the ray offset, even at radius 1e6.
    const double c = (glm::dot(f, f) - r2) * inv_len2;
    const double q = b + std::copysign(std::sqrt(disc), b);
    double t0 = q != 0.0 ? c / q : 0.0;
    double t1 = q;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_min && t0 < t_max) return t0;
    if (t1 > t_min && t1 < t_max) return t1;
    return -1.0;
}

}  // namespace fastrt
