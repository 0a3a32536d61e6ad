#include "common/render/visible_lights.h"

#include "common/render/clipping.h"
#include "common/render/sphere_intersection.h"

namespace fastrt {

VisibleLights::VisibleLights(const std::vector<Light>& lights,
                             const std::vector<ClipGroup>& clip_groups) {
    for (const Light& l : lights) {
        if (!l.has_visible_surface()) continue;
        if (l.type == LightType::Sphere) {
            const ClipGroup* group =
                l.clip_group == kNoClipGroup ? nullptr : &clip_groups[l.clip_group];
            balls_.push_back({l.position, l.radius, l.color, group});
        } else {
            const DVec3 u(l.edge_u);
            const DVec3 v(l.edge_v);
            panels_.push_back({l.corner, u, v, glm::cross(u, v), l.two_sided, l.color});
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
    for (const Panel& p : panels_) {
        const double facing = glm::dot(dir, p.normal);
        // A one-sided light is seen only from the side it lights: a ray meeting its front
        // travels against the normal.
        if (facing == 0.0 || (!p.two_sided && facing > 0.0)) continue;
        const double t = glm::dot(p.corner - origin, p.normal) / facing;
        if (!(t > 0.0 && t < best)) continue;
        // w = s * edge_u + t * edge_v in the panel's plane, so cross(w, edge_v) = s * normal
        // and cross(edge_u, w) = t * normal.
        const DVec3 w = origin + t * dir - p.corner;
        const double n2 = glm::dot(p.normal, p.normal);
        const double s = glm::dot(glm::cross(w, p.edge_v), p.normal);
        const double r = glm::dot(glm::cross(p.edge_u, w), p.normal);
        if (s < 0.0 || s > n2 || r < 0.0 || r > n2) continue;
        best = t;
        colour = p.colour;
        found = true;
    }
    return found;
}

}  // namespace fastrt
