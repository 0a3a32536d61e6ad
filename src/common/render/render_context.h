// Everything needed to turn image-plane points into colours for one scene and one set of
// settings, built once and shared read-only by all render threads.
#pragma once

#include <memory>

#include "common/render/accel.h"
#include "common/render/adaptive_sampler.h"
#include "common/render/camera_model.h"
#include "common/render/integrator.h"
#include "common/render/scene_plan.h"
#include "common/scene/render_settings.h"
#include "common/scene/scene.h"

namespace fastrt {

class RenderContext {
  public:
    // Takes the scene and the effective settings (the scene's own, already overridden by the
    // command line). The scene's image size is the size rendered. The context keeps the
    // scene in camera-relative coordinates (the camera at the origin): `scene()` is that copy.
    RenderContext(Scene scene, const RenderSettings& settings);

    const Scene& scene() const { return scene_; }
    const RenderSettings& settings() const { return settings_; }
    const ScenePlan& plan() const { return plan_; }
    const AdaptiveSampler& sampler() const { return *sampler_; }
    int width() const { return scene_.width; }
    int height() const { return scene_.height; }

  private:
    Scene scene_;
    RenderSettings settings_;
    ScenePlan plan_;
    std::unique_ptr<Accel> accel_;
    std::unique_ptr<CameraModel> camera_;
    std::unique_ptr<Integrator> integrator_;
    std::unique_ptr<AdaptiveSampler> sampler_;
};

}  // namespace fastrt
