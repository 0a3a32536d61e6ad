#include "common/render/adaptive_sampler.h"

#include <cmath>

#include "common/image/image_io.h"
#include "common/render/stratified.h"

namespace fastrt {
namespace {
// Dimensions of the image-plane jitter; path dimensions use the depth field, so no overlap.
constexpr std::uint64_t kPixelJitterX = 0xfff0;
constexpr std::uint64_t kPixelJitterY = 0xfff1;
constexpr std::uint64_t kPixelShuffle = 0xfff2;  // keyed by the pixel alone (sample 0)
}  // namespace

AdaptiveSampler::AdaptiveSampler(const Integrator& integrator, const CameraModel& camera,
                                 const RenderSettings& settings, int image_width)
    : integrator_(integrator),
      camera_(camera),
      settings_(settings),
      width_(image_width),
      corner_share_(corner_share(settings.aa_samples, settings.aa_corner_weight)) {}

AdaptiveSampler::Corner AdaptiveSampler::corner(int cx, int cy, RayStats& stats) const {
    const PathKey key{SampleDomain::PixelCorner,
                      static_cast<std::uint64_t>(cy) * (static_cast<std::uint64_t>(width_) + 1) +
                          static_cast<std::uint64_t>(cx),
                      0};
    ++stats.corner;
    Vec3 variance(0.0f);
    const Ray ray = camera_.generate(static_cast<float>(cx), static_cast<float>(cy));
    Corner c;
    c.radiance = integrator_.radiance(ray, key, stats, &variance);
    c.contrast = contrast_value(c.radiance);
    c.noise = contrast_noise(c.radiance, variance);
    return c;
}

Vec3 AdaptiveSampler::jittered(int px, int py, bool refinement, RayStats& stats) const {
    const int n = settings_.aa_samples;
    const std::uint64_t pixel =
        static_cast<std::uint64_t>(py) * static_cast<std::uint64_t>(width_) +
        static_cast<std::uint64_t>(px);
    const std::uint64_t shuffle =
        random_bits(settings_.seed, PathKey{SampleDomain::PixelSample, pixel, 0}, kPixelShuffle);
    Vec3 sum(0.0f);
    for (int s = 0; s < n; ++s) {
        const PathKey key{SampleDomain::PixelSample, pixel, static_cast<std::uint32_t>(s)};
        // One sample goes to the pixel's centre: the best single point for a box filter, and
        // what Tachyon does (docs/sampling.md compares it with a random point).
        const Vec2 o =
            n == 1 ? Vec2(0.5f)
                   : stratified_sample(s, n, random_float(settings_.seed, key, kPixelJitterX),
                                       random_float(settings_.seed, key, kPixelJitterY), shuffle);
        const Ray ray =
            camera_.generate(static_cast<float>(px) + o.x, static_cast<float>(py) + o.y);
        sum += integrator_.radiance(ray, key, stats);
    }
    (refinement ? stats.refinement : stats.camera) += static_cast<std::uint64_t>(n);
    return sum / static_cast<float>(n);
}

Vec3 AdaptiveSampler::refined(int px, int py, Vec3 corner_mean, RayStats& stats) const {
    const Vec3 samples = jittered(px, py, true, stats);
    if (corner_share_ == 0.0f) return samples;  // the paper's, to the bit
    return (1.0f - corner_share_) * samples + corner_share_ * corner_mean;
}

float AdaptiveSampler::corner_share(int samples, float corner_weight) {
    if (!(corner_weight > 0.0f)) return 0.0f;
    // Inverse-error weights: at an edge, the error of n stratified samples falls as n^-3/2.
    const float c = corner_weight * std::sqrt(corner_weight);
    const float n = static_cast<float>(samples);
    return c / (n * std::sqrt(n) + c);
}

Vec3 AdaptiveSampler::contrast_value(Vec3 linear) {
    return Vec3(linear_to_srgb(linear.x), linear_to_srgb(linear.y), linear_to_srgb(linear.z));
}

Vec3 AdaptiveSampler::contrast_noise(Vec3 linear, Vec3 variance) {
    if (variance == Vec3(0.0f)) return Vec3(0.0f);
    // Half the contrast span of +-1 standard deviation: the encoding's slope, without its
    // blow-up at 0.
    const Vec3 sd = glm::sqrt(variance);
    return 0.5f * (contrast_value(linear + sd) - contrast_value(glm::max(Vec3(0.0f), linear - sd)));
}

bool AdaptiveSampler::needs_refinement(const std::array<Vec3, 4>& c,
                                       const std::array<Vec3, 4>& noise, float threshold,
                                       float noise_sigmas) {
    const Vec3 lo = glm::min(glm::min(c[0], c[1]), glm::min(c[2], c[3]));
    const Vec3 hi = glm::max(glm::max(c[0], c[1]), glm::max(c[2], c[3]));
    const Vec3 n = glm::max(glm::max(noise[0], noise[1]), glm::max(noise[2], noise[3]));
    const Vec3 over = hi - lo - (Vec3(threshold) + noise_sigmas * n);
    return max_component(over) > 0.0f;
}

}  // namespace fastrt
