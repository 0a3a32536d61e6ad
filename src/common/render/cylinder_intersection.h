// Ray-cylinder intersection (open shells, no caps) that stays accurate for huge and tiny radii
// and for cylinders far from the ray origin. As for spheres (sphere_intersection.h), the
// quadratic is solved in the plane perpendicular to the axis without the b^2 - 4ac
// cancellation: the discriminant is r^2 - |l|^2 with l the closest approach of the projected
// ray to the axis, the near root comes from c / q, and c = (|f| - r)(|f| + r) keeps the
// origin's distance to the surface exact to a few ULPs of |f| even at radius 1e6. Double
// precision throughout.
#pragma once

#include <cmath>
#include <limits>
#include <utility>

#include <glm/glm.hpp>

namespace fastrt {

// The smallest t in (t_min, t_max) where origin + t dir lies on the cylinder of `radius` about
// the line through `base` along the unit `axis`, with height (along `axis`, from `base`) in
// [0, length]; or -1 when none. length = +inf gives an infinite cylinder (unbounded both ways,
// negative heights included). A ray parallel to the
// axis (to within 1e-12 rad) never crosses the shell and misses.
inline double intersect_cylinder(const glm::dvec3& origin, const glm::dvec3& dir,
                                 const glm::dvec3& base, const glm::dvec3& axis, double length,
                                 double radius, double t_min, double t_max) {
    const glm::dvec3 f = origin - base;
    const double f_h = glm::dot(f, axis);
    const double d_h = glm::dot(dir, axis);
    // Everything below lives in the plane perpendicular to the axis.
    const glm::dvec3 fp = f - f_h * axis;
    const glm::dvec3 dp = dir - d_h * axis;
    const double a = glm::dot(dp, dp);
    // Rounding leaves |dp|^2 ~ 1e-32 for a ray along the axis; below this it is noise.
    if (!(a > 1e-24 * glm::dot(dir, dir))) return -1.0;
    const double inv_a = 1.0 / a;
    const double b = -glm::dot(fp, dp) * inv_a;  // t of the closest approach to the axis
    const double l = glm::length(fp + b * dp);   // axis to the closest approach
    const double disc = (radius - l) * (radius + l) * inv_a;
    if (disc < 0.0) return -1.0;
    const double fl = glm::length(fp);
    const double c = (fl - radius) * (fl + radius) * inv_a;
    const double q = b + std::copysign(std::sqrt(disc), b);
    const bool infinite = std::isinf(length);
    double t0 = q != 0.0 ? c / q : 0.0;
    double t1 = q;
    if (t0 > t1) std::swap(t0, t1);
    for (const double t : {t0, t1}) {
        if (!(t > t_min && t < t_max)) continue;
        const double h = f_h + t * d_h;
        if (infinite || (h >= 0.0 && h <= length)) return t;
    }
    return -1.0;
}

struct CylinderPoint {
    glm::dvec3 position;  // on the surface
    glm::dvec3 normal;    // unit, radial (away from the axis)
};

// Projects `p` (a hit computed as origin + t dir) back onto the cylinder about the line through
// `base` along unit `axis`: the same height, exactly `radius` from the axis. A point on the
// axis itself (radius 0) takes `fallback` as its normal.
inline CylinderPoint project_onto_cylinder(const glm::dvec3& p, const glm::dvec3& base,
                                           const glm::dvec3& axis, double radius,
                                           const glm::dvec3& fallback) {
    const glm::dvec3 v = p - base;
    const double h = glm::dot(v, axis);
    const glm::dvec3 radial = v - h * axis;
    const double len = glm::length(radial);
    const glm::dvec3 n = len > 0.0 ? radial / len : fallback;
    return {base + h * axis + radius * n, n};
}

}  // namespace fastrt
