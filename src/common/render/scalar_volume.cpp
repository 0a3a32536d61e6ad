#include "common/render/scalar_volume.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fastrt {
namespace {

// The part [t_near, t_far] of the line through `ray` inside the box, by slabs. An axis the ray
// runs parallel to keeps the whole line when the origin lies within the slab (bounds
// included), as Tachyon's test does. False where the line misses the box or the box lies
// wholly behind the origin.
bool box_span(const ScalarVolume& v, const Ray& ray, float& t_near, float& t_far) {
    t_near = -std::numeric_limits<float>::infinity();
    t_far = std::numeric_limits<float>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (ray.dir[a] == 0.0f) {
            if (ray.origin[a] < v.min[a] || ray.origin[a] > v.max[a]) return false;
            continue;
        }
        float t1 = (v.min[a] - ray.origin[a]) / ray.dir[a];
        float t2 = (v.max[a] - ray.origin[a]) / ray.dir[a];
        if (t1 > t2) std::swap(t1, t2);
        t_near = std::max(t_near, t1);
        t_far = std::min(t_far, t2);
    }
    return t_near <= t_far && t_far >= 0.0f;
}

// Distances below this count as the ray's own origin: a fraction of the box's size and of its
// distance from the world origin (the rounding of a point on a face grows with both).
float face_tolerance(const ScalarVolume& v) {
    const Vec3 extent(v.max - v.min);
    const float reach = std::max({std::fabs(v.min.x), std::fabs(v.min.y), std::fabs(v.min.z),
                                  std::fabs(v.max.x), std::fabs(v.max.y), std::fabs(v.max.z)});
    return 1e-5f * (glm::length(extent) + reach);
}

// The voxel index along one axis of a box coordinate u in [0, 1], as Tachyon places it: index
// i covers u around i / (n - 1.5), so the first and last voxels are half as wide as the rest.
int voxel_index(float u, int n) {
    const float x = (static_cast<float>(n) - 1.5f) * u + 0.5f;
    if (!(x > 0.0f)) return 0;  // NaN and below the box
    return std::min(static_cast<int>(x), n - 1);
}

}  // namespace

bool first_volume_box(const std::vector<ScalarVolume>& volumes, const Ray& ray, float t_max,
                      VolumeBoxHit& hit) {
    bool found = false;
    for (std::uint32_t i = 0; i < volumes.size(); ++i) {
        const ScalarVolume& v = volumes[i];
        float t_near = 0.0f;
        float t_far = 0.0f;
        if (!box_span(v, ray, t_near, t_far)) continue;
        const float tolerance = face_tolerance(v);
        // From outside, the entry face; from inside (or on the entry face), the exit face.
        const float t = t_near > tolerance ? t_near : t_far;
        if (!(t > tolerance) || !(t < t_max)) continue;
        t_max = t;
        hit.t = t;
        hit.volume = i;
        found = true;
    }
    return found;
}

Vec3 scalar_ramp(float s) {
    s = glm::clamp(s, 0.0f, 1.0f);
    if (s < 0.25f) return Vec3(4.0f * s, 0.0f, 0.0f);
    if (s < 0.75f) return Vec3(1.0f, 2.0f * (s - 0.25f), 0.0f);
    return Vec3(1.0f, 1.0f, 4.0f * (s - 0.75f));
}

VolumeMarch march_scalar_volume(const ScalarVolume& v, const Ray& ray) {
    VolumeMarch out;
    if (v.values.empty()) return out;
    float t_near = 0.0f;
    float t_far = 0.0f;
    if (!box_span(v, ray, t_near, t_far)) return out;
    t_near = std::max(t_near, 0.0f);
    const Vec3 extent(v.max - v.min);
    const double dims = std::sqrt(double(v.dim_x) * v.dim_x + double(v.dim_y) * v.dim_y +
                                  double(v.dim_z) * v.dim_z);
    // One step per voxel along the box's diagonal, whatever the ray's direction.
    const double dt = glm::length(glm::dvec3(extent)) / dims;
    if (!(dt > 0.0)) return out;  // a box of no size holds nothing to see
    const float per_sample = static_cast<float>(double(v.density) / dims);
    // An axis of no thickness has one layer of voxels: its coordinate is 0.
    const Vec3 inv_extent(extent.x > 0.0f ? 1.0f / extent.x : 0.0f,
                          extent.y > 0.0f ? 1.0f / extent.y : 0.0f,
                          extent.z > 0.0f ? 1.0f / extent.z : 0.0f);
    const auto steps = static_cast<std::int64_t>(std::floor((double(t_far) - t_near) / dt));
    const std::size_t row = static_cast<std::size_t>(v.dim_x);
    const std::size_t slice = row * static_cast<std::size_t>(v.dim_y);
    float sum = 0.0f;
    for (std::int64_t k = 0; k <= steps; ++k) {
        const auto t = static_cast<float>(t_near + double(k) * dt);
        const Vec3 u = (ray.origin + t * ray.dir - Vec3(v.min)) * inv_extent;
        const std::size_t x = static_cast<std::size_t>(voxel_index(u.x, v.dim_x));
        const std::size_t y = static_cast<std::size_t>(voxel_index(u.y, v.dim_y));
        const std::size_t z = static_cast<std::size_t>(voxel_index(u.z, v.dim_z));
        const float s = static_cast<float>(v.values[z * slice + y * row + x]) / 255.0f;
        // Tachyon's accumulation: each sample adds to the opacity and, while it stays below
        // 1, its weight of the ramp to the colour; a negative density drains the opacity, which
        // stops at 0.
        const float w = per_sample * s;
        sum += w;
        if (sum < 1.0f) {
            out.color += w * scalar_ramp(s);
            sum = std::max(sum, 0.0f);
        } else {
            sum = 1.0f;
        }
    }
    out.opacity = sum;
    return out;
}

}  // namespace fastrt
