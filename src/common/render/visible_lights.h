// The balls that tachyon-nox draws where its lights are (Light::visible): seen by camera,
// mirror and transmitted rays, never by shadow or AO rays, so they live beside the Embree
// scene rather than in it, and a scene without them never builds or tests this list.
#pragma once

#include <vector>

#include "common/render/ray.h"
#include "common/scene/scene.h"

namespace fastrt {

class VisibleLights {
  public:
    // `clip_groups` (the scene's) must outlive this.
    VisibleLights(const std::vector<Light>& lights, const std::vector<ClipGroup>& clip_groups);

    bool empty() const { return balls_.empty(); }

    // The colour of the nearest light ball the ray meets before t_max, if it meets one.
    bool nearest(const Ray& ray, float t_max, Vec3& colour) const;

  private:
    struct Ball {
        DVec3 center;
        float radius;
        Vec3 colour;
        const ClipGroup* group;  // null: not clipped
    };
    std::vector<Ball> balls_;
};

}  // namespace fastrt
