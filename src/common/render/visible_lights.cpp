#include "common/render/visible_lights.h"

#include "common/render/clipping.h"
#include "common/render/sphere_intersection.h"

namespace fastrt {

VisibleLights::VisibleLights(const std::vector<Light>& lights,
                             const std::vector<ClipGroup>& clip_groups) {
    for (const Light& l : lights) {
        if (l.visible && l.type == LightType::Sphere && l.radius > 0.0f) {
            const ClipGroup* group =
                l.clip_group == kNoClipGroup ? nullptr : &clip_groups[l.clip_group];
            balls_.push_back({l.position, l.radius, l.color, group});
        }
    }
}

bool VisibleLights::nearest(const Ray& ray, float t_max, Vec3& colour) const {
    double best = static_cast<double>(t_max);
    bool found = false;
    const glm::dvec3 origin(ray.origin);
    const glm::dvec3 dir(ray.dir);
    for (const Ball& b : balls_) {
        // Secondary rays start offset from their surface already, so t > 0 suffices.
        double t = intersect_sphere(origin, dir, glm::dvec3(b.center), double(b.radius), 0.0, best);
        // A clipped near side leaves the far one, as for the scene's spheres.
        if (t > 0.0 && b.group != nullptr && clipped_by(*b.group, origin + t * dir)) {
            t = intersect_sphere(origin, dir, glm::dvec3(b.center), double(b.radius), t, best);
            if (t > 0.0 && clipped_by(*b.group, origin + t * dir)) t = -1.0;
        }
        if (t > 0.0) {
            best = t;
            colour = b.colour;
            found = true;
        }
    }
    return found;
}

}  // namespace fastrt
