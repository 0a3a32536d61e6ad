// Ray-sphere intersection that stays accurate for huge and tiny radii and for spheres far
// from the ray origin. The textbook b^2 - 4ac loses every digit when the sphere is large or
// far (b^2 and 4ac agree to many places); instead the discriminant is r^2 - |l|^2, with l the
// vector from the centre to the ray's closest approach, the near-root pair is formed without
// cancellation (q = b + sign(b) sqrt(disc), t = c / q and q), and |f|^2 - r^2 is factored as
// (|f| - r)(|f| + r). All of it in double precision. (After Haines, Guenter and others,
// "Precision Improvements for Ray/Sphere Intersection", Ray Tracing Gems, 2019.)
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace fastrt {

// The smallest t in (t_min, t_max) with |origin + t dir - centre| = radius, or -1 when none.
// `dir` need not be unit length (it is normalised here; t is in units of |dir| = 1).
inline double intersect_sphere(const glm::dvec3& origin, const glm::dvec3& dir,
                               const glm::dvec3& centre, double radius, double t_min,
                               double t_max) {
    const glm::dvec3 d = glm::normalize(dir);
    const glm::dvec3 f = origin - centre;
    const double b = -glm::dot(f, d);  // t of the closest approach
    const glm::dvec3 l = f + b * d;    // centre to the closest approach
    const double disc = radius * radius - glm::dot(l, l);
    if (disc < 0.0) return -1.0;
    const double fl = glm::length(f);
    const double c = (fl - radius) * (fl + radius);
    const double q = b + std::copysign(std::sqrt(disc), b);
    double t0 = q != 0.0 ? c / q : 0.0;
    double t1 = q;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_min && t0 < t_max) return t0;
    if (t1 > t_min && t1 < t_max) return t1;
    return -1.0;
}

}  // namespace fastrt
