#include "common/render/visible_lights.h"

#include "common/render/sphere_intersection.h"

namespace fastrt {

VisibleLights::VisibleLights(const std::vector<Light>& lights) {
    for (const Light& l : lights) {
        if (l.visible && l.type == LightType::Sphere && l.radius > 0.0f) {
            balls_.push_back({l.position, l.radius, l.color});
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
        const double t =
            intersect_sphere(origin, dir, glm::dvec3(b.center), double(b.radius), 0.0, best);
        if (t > 0.0) {
            best = t;
            colour = b.colour;
            found = true;
        }
    }
    return found;
}

}  // namespace fastrt
