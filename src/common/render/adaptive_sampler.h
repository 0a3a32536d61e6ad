// Per-pixel sampling decisions of the paper, as pure functions of (pixel, sample, settings):
// corner rays on the shared pixel-corner grid, the refinement test, and jittered samples.
// The tile renderer decides which to call and where the threads go.
#pragma once

#include <array>

#include "common/render/camera_model.h"
#include "common/render/integrator.h"
#include "common/scene/render_settings.h"

namespace fastrt {

class AdaptiveSampler {
  public:
    AdaptiveSampler(const Integrator& integrator, const CameraModel& camera,
                    const RenderSettings& settings, int image_width);

    // Radiance through the image-plane corner (cx, cy), cx in [0, width], cy in [0, height],
    // and the standard deviation of its sampling noise in contrast units (contrast_noise).
    // With a lens, the mean over corner_lens_samples lens points, its noise including theirs.
    struct Corner {
        Vec3 radiance;
        Vec3 contrast;
        Vec3 noise;
    };
    Corner corner(int cx, int cy, RayStats& stats) const;

    // Mean of `aa_samples` jittered stratified samples inside pixel (px, py). Counted as
    // refinement rays when `refinement`, else as camera rays.
    Vec3 jittered(int px, int py, bool refinement, RayStats& stats) const;

    // Value of a refined pixel: its jittered samples blended with the mean of its 4 corner
    // rays, which are traced already (corner_share).
    Vec3 refined(int px, int py, Vec3 corner_mean, RayStats& stats) const;

    // The corner mean's share of a refined pixel's value, when the 4 corners together count as
    // `corner_weight` stratified samples against the pixel's `samples`: each estimate weighed
    // by the inverse of its error at an edge, which falls as count^-3/2 for stratified
    // samples. 0 when corner_weight is 0 (the paper's refinement).
    static float corner_share(int samples, float corner_weight);

    // The value the refinement test compares: clamped to [0,1] and sRGB-encoded per channel,
    // so the threshold is in units of displayed intensity (0.01 ~ 2.5 levels of 8 bits).
    static Vec3 contrast_value(Vec3 linear);

    // One standard deviation of sampling noise around `linear`, in contrast units per channel.
    static Vec3 contrast_noise(Vec3 linear, Vec3 variance);

    // True when, in some channel, max - min of the 4 corners' contrast values exceeds
    // threshold + noise_sigmas x the largest of the corners' noise in that channel: a
    // difference their own sampling noise explains is not detail that refinement would find.
    static bool needs_refinement(const std::array<Vec3, 4>& corner_contrast,
                                 const std::array<Vec3, 4>& corner_noise, float threshold,
                                 float noise_sigmas);

    // Lens points per corner with depth of field: the area-light rule (corners take
    // corner_sample_factor times a pixel's samples, here aa_samples) shared by the 4 pixels
    // that meet at a corner, and at least 2 so that their spread can be measured
    // (docs/sampling.md has the measurements).
    static int corner_lens_samples(const RenderSettings& settings);

  private:
    Vec3 through_lens(int cx, int cy, const PathKey& corner_key, RayStats& stats,
                      Vec3& variance) const;

    const Integrator& integrator_;
    const CameraModel& camera_;
    RenderSettings settings_;
    int width_;
    float corner_share_;       // corner_share of the settings, fixed for the render
    int corner_lens_samples_;  // 1 without a lens
};

}  // namespace fastrt
