// Traces single rays through one scene with the integrator, outside the tile renderer: the
// radiance the shading predicts for a ray whose hit is known.
#pragma once

#include <memory>

#include "common/render/accel.h"
#include "common/render/integrator.h"
#include "common/render/scene_plan.h"

namespace fastrt::testing {

class Probe {
  public:
    explicit Probe(const Scene& scene, const RenderSettings& settings = RenderSettings{})
        : scene_(scene),
          settings_(settings),
          accel_(std::make_unique<Accel>(scene_)),
          plan_(make_scene_plan(scene_, settings_)),
          integrator_(scene_, *accel_, plan_, settings_) {}

    Vec3 trace(Vec3 origin, Vec3 target, PathKey key = PathKey{}) {
        return trace_dir(origin, glm::normalize(target - origin), key);
    }
    Vec3 trace_dir(Vec3 origin, Vec3 dir, PathKey key = PathKey{}) {
        return integrator_.radiance(Ray{origin, dir}, key, stats);
    }
    // The floor point (x, 0, z), seen from above and in front (below anything at y >= 0.6).
    Vec3 floor(float x, float z = 0.0f) { return trace(Vec3(x, 0.5f, z - 5.0f), Vec3(x, 0.0f, z)); }
    const ScenePlan& plan() const { return plan_; }
    const Accel& accel() const { return *accel_; }

    RayStats stats;

  private:
    Scene scene_;
    RenderSettings settings_;
    std::unique_ptr<Accel> accel_;
    ScenePlan plan_;
    Integrator integrator_;
};

}  // namespace fastrt::testing
