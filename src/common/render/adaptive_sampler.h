// Per-pixel sampling decisions of the paper, as pure functions of (pixel, sample, settings):
// corner rays on the shared pixel-corner grid, the refinement test, and jittered samples.
// The tile renderer decides which to call and where the threads go.
#pragma once

#include <algorithm>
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

    // Three neighbouring corners along one image axis (before, centre, after): the stencil of
    // one second difference. A pixel has 8, one per corner and axis (CornerRuns).
    using CornerRun = std::array<const Corner*, 3>;
    using CornerRuns = std::array<CornerRun, 8>;

    // The runs of pixel (px, py) of a width x height image, from `at(cx, cy)`, which returns
    // the corner at those image coordinates. A run is centred on its corner, or moved one
    // corner inwards at the image border; with no three corners along an axis (an image one
    // pixel wide or high) the run is all null. The corners read lie in columns px-1 to px+2
    // and rows py-1 to py+2, and depend on the pixel alone, never on the tile.
    template <typename CornerAt>
    static CornerRuns corner_runs(int px, int py, int width, int height, const CornerAt& at) {
        CornerRuns runs{};
        int k = 0;
        for (int dy = 0; dy < 2; ++dy) {
            for (int dx = 0; dx < 2; ++dx) {
                const int cx = px + dx;
                const int cy = py + dy;
                if (width >= 2) {
                    const int m = std::clamp(cx, 1, width - 1);
                    runs[k] = {&at(m - 1, cy), &at(m, cy), &at(m + 1, cy)};
                }
                if (height >= 2) {
                    const int m = std::clamp(cy, 1, height - 1);
                    runs[k + 1] = {&at(cx, m - 1), &at(cx, m), &at(cx, m + 1)};
                }
                k += 2;
            }
        }
        return runs;
    }

    // True when, in some channel, some run's second difference (before - 2 centre + after, in
    // contrast units) exceeds threshold + noise_sigmas x that difference's own noise, or some
    // run is null. Where every run is straight, the corners fit a plane or a smooth
    // (bilinear) gradient of their neighbours: the mean of a pixel's corners then misses its
    // true mean by about a twelfth of the second difference, so refining it buys nothing,
    // however large the corners' contrast. Edges, silhouettes and highlights bend the runs
    // that cross them by about their full step, and still refine.
    static bool is_curved(const CornerRuns& runs, float threshold, float noise_sigmas);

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
