// Clip groups in the ray queries (scene.h, ClipGroup): whether a surface point is removed, and
// the parts of Accel's queries that skip removed hits. The test is Tachyon's: a point is
// clipped when it lies strictly beyond any plane of its material's group. Only scenes with a
// clipped material install any of the callbacks (accel.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "common/scene/scene.h"

namespace fastrt {

inline bool clipped_by(const ClipGroup& group, const glm::dvec3& p) {
    for (const ClipPlane& plane : group.planes) {
        if (glm::dot(glm::dvec3(plane.normal), p) > double(plane.distance)) return true;
    }
    return false;
}

// The clip group of a material, or null when it clips nothing.
inline const ClipGroup* clip_group_of(const Scene& scene, std::uint32_t material) {
    const std::uint32_t g = scene.materials[material].clip_group;
    return g == kNoClipGroup ? nullptr : &scene.clip_groups[g];
}

inline bool clipped_at(const Scene& scene, std::uint32_t material, const glm::dvec3& p) {
    const ClipGroup* group = clip_group_of(scene, material);
    return group != nullptr && clipped_by(*group, p);
}

// Whether the scene clips anything at all: only then do the queries test hits.
inline bool scene_clips(const Scene& scene) {
    for (const Material& m : scene.materials) {
        if (m.clip_group != kNoClipGroup) return true;
    }
    return false;
}

// Spheres and cylinders have two roots, rings one: a clipped near root leaves the far one.
constexpr int kMaxRootsPerPrimitive = 2;

// The first hit in (t_min, t_max) that its clip group keeps, or -1.
template <class Primitive,
          double (*HitIn)(const Primitive&, const glm::dvec3&, const glm::dvec3&, double, double)>
double first_kept_t(const Primitive& p, const Scene& scene, const glm::dvec3& org,
                    const glm::dvec3& dir, double t_min, double t_max) {
    double t = HitIn(p, org, dir, t_min, t_max);
    const ClipGroup* group = clip_group_of(scene, p.material);
    if (group == nullptr) return t;
    for (int root = 0; root < kMaxRootsPerPrimitive && t >= 0.0; ++root) {
        if (!clipped_by(*group, org + t * dir)) return t;
        t = HitIn(p, org, dir, t, t_max);  // the next root, strictly farther
    }
    return -1.0;
}

// Intersection and occlusion filter of a mesh whose material is clipped: the geometry's user
// data is its ClipGroup. Rejected hits make Embree go on to the next one.
inline void clip_filter(const RTCFilterFunctionNArguments* args) {
    const auto* group = static_cast<const ClipGroup*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const glm::dvec3 org(RTCRayN_org_x(args->ray, args->N, i),
                             RTCRayN_org_y(args->ray, args->N, i),
                             RTCRayN_org_z(args->ray, args->N, i));
        const glm::dvec3 dir(RTCRayN_dir_x(args->ray, args->N, i),
                             RTCRayN_dir_y(args->ray, args->N, i),
                             RTCRayN_dir_z(args->ray, args->N, i));
        const double t = RTCRayN_tfar(args->ray, args->N, i);  // the candidate hit's distance
        if (clipped_by(*group, org + t * dir)) args->valid[i] = 0;
    }
}

}  // namespace fastrt
