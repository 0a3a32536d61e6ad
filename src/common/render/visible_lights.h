// The surfaces of the lights marked visible (Light::visible): the balls that tachyon-nox draws
// where its lights are, and rect lights' parallelograms. Seen by camera, mirror and
// transmitted rays, never by shadow or AO rays, so they live beside the Embree scene rather
// than in it (a shadow ray aimed at a point of a light is never stopped by that light's own
// surface), and a scene without them never builds or tests this list.
#pragma once

#include <vector>

#include "common/render/ray.h"
#include "common/scene/scene.h"

namespace fastrt {

class VisibleLights {
  public:
    // `clip_groups` (the scene's) must outlive this.
    VisibleLights(const std::vector<Light>& lights, const std::vector<ClipGroup>& clip_groups);

    bool empty() const { return balls_.empty() && panels_.empty(); }

    // The colour of the nearest light surface the ray meets before t_max, if it meets one.
    bool nearest(const Ray& ray, float t_max, Vec3& colour) const;

  private:
    struct Ball {
        DVec3 center;
        float radius;
        Vec3 colour;
        const ClipGroup* group;  // null: not clipped
    };
    // A rect light: corner + s * edge_u + t * edge_v for s, t in [0, 1].
    struct Panel {
        DVec3 corner;
        DVec3 edge_u;
        DVec3 edge_v;
        DVec3 normal;  // cross(edge_u, edge_v), not normalised: the front side
        bool two_sided;
        Vec3 colour;
    };
    std::vector<Ball> balls_;
    std::vector<Panel> panels_;
};

}  // namespace fastrt
