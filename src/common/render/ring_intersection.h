// Ray-ring (flat annulus, two-sided) intersection in double precision. The plane's t is
// (c - o).n / d.n, computed from the difference vector so that a ring far from the origin
// keeps its digits, and the in-plane distance is measured from the hit's offset to the centre
// with its normal component removed (origin + t dir drifts off the plane with distance).
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace fastrt {

// The t in (t_min, t_max) where origin + t dir crosses the plane through `centre` with unit
// `normal` at a distance in [inner, outer] from the centre, or -1 when none. A ray parallel to
// the plane (in it or not) misses: a ring has no thickness.
inline double intersect_ring(const glm::dvec3& origin, const glm::dvec3& dir,
                             const glm::dvec3& centre, const glm::dvec3& normal, double inner,
                             double outer, double t_min, double t_max) {
    const double denom = glm::dot(dir, normal);
    if (denom == 0.0) return -1.0;
    const glm::dvec3 f = origin - centre;
    const double t = -glm::dot(f, normal) / denom;
    if (!(t > t_min && t < t_max)) return -1.0;
    glm::dvec3 q = f + t * dir;
    q -= glm::dot(q, normal) * normal;  // exactly in the plane
    const double r2 = glm::dot(q, q);
    return r2 >= inner * inner && r2 <= outer * outer ? t : -1.0;
}

// `p` moved onto the ring's plane along its normal.
inline glm::dvec3 project_onto_ring_plane(const glm::dvec3& p, const glm::dvec3& centre,
                                          const glm::dvec3& normal) {
    return p - glm::dot(p - centre, normal) * normal;
}

}  // namespace fastrt
