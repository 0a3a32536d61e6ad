#include "common/render_context.h"

namespace fastrt {

RenderContext::RenderContext(Scene scene, const RenderSettings& settings)
    : scene_(std::move(scene)), settings_(settings), plan_(make_scene_plan(scene_, settings_)) {
    accel_ = std::make_unique<Accel>(scene_);
    camera_ = std::make_unique<CameraModel>(scene_.camera, scene_.width, scene_.height);
    integrator_ = std::make_unique<Integrator>(scene_, *accel_, plan_, settings_);
    sampler_ = std::make_unique<AdaptiveSampler>(*integrator_, *camera_, settings_, scene_.width);
}

}  // namespace fastrt
