// Per-pixel sampling decisions of the paper, as pure functions of (pixel, sample, settings):
// corner rays on the shared pixel-corner grid, the refinement test, and jittered samples.
// The tile renderer decides which to call and where the threads go.
#pragma once

#include <array>

#include "common/camera_model.h"
#include "common/integrator.h"
#include "common/render_settings.h"

namespace fastrt {

class AdaptiveSampler {
  public:
    AdaptiveSampler(const Integrator& integrator, const CameraModel& camera,
                    const RenderSettings& settings, int image_width);

    // Radiance through the image-plane corner (cx, cy), cx in [0, width], cy in [0, height].
    Vec3 corner(int cx, int cy, RayStats& stats) const;

    // Mean of `aa_samples` jittered stratified samples inside pixel (px, py). Counted as
    // refinement rays when `refinement`, else as camera rays.
    Vec3 jittered(int px, int py, bool refinement, RayStats& stats) const;

    // The value the refinement test compares: clamped to [0,1] and sRGB-encoded per channel,
    // so the threshold is in units of displayed intensity (0.01 ~ 2.5 levels of 8 bits).
    static Vec3 contrast_value(Vec3 linear);

    // True when, in some channel, max - min of the 4 corners' contrast values > threshold.
    static bool needs_refinement(const std::array<Vec3, 4>& corner_contrast, float threshold);

  private:
    const Integrator& integrator_;
    const CameraModel& camera_;
    RenderSettings settings_;
    int width_;
};

}  // namespace fastrt
