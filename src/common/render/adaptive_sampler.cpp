#include "common/render/adaptive_sampler.h"

#include <algorithm>
#include <cmath>

#include "common/image/image_io.h"
#include "common/render/stratified.h"

namespace fastrt {
namespace {
// Dimensions of the image-plane jitter; path dimensions use the depth field, so no overlap.
constexpr std::uint64_t kPixelJitterX = 0xfff0;
constexpr std::uint64_t kPixelJitterY = 0xfff1;
constexpr std::uint64_t kPixelShuffle = 0xfff2;  // keyed by the pixel alone (sample 0)
// The lens point of a camera path (depth of field), and the pixel's or corner's lens strata.
constexpr std::uint64_t kLensX = 0xfff3;
constexpr std::uint64_t kLensY = 0xfff4;
constexpr std::uint64_t kLensShuffle = 0xfff5;
constexpr std::uint64_t kLensStrata = 0xfff6;

// Lens point `s` of `n`: multi-jittered over the lens like the pixel samples, with its strata
// dealt to the samples by a second permutation, so that a sample's image-plane stratum says
// nothing of its lens stratum.
Vec2 lens_sample(std::uint64_t seed, const PathKey& key, int s, int n, std::uint64_t strata,
                 std::uint64_t shuffle) {
    const int cell = static_cast<int>(
        keyed_permutation(static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(n), strata));
    return stratified_sample(cell, n, random_float(seed, key, kLensX),
                             random_float(seed, key, kLensY), shuffle);
}
}  // namespace

AdaptiveSampler::AdaptiveSampler(const Integrator& integrator, const CameraModel& camera,
                                 const RenderSettings& settings, int image_width)
    : integrator_(integrator),
      camera_(camera),
      settings_(settings),
      width_(image_width),
      corner_share_(corner_share(settings.aa_samples, settings.aa_corner_weight)),
      corner_lens_samples_(camera.has_lens() ? corner_lens_samples(settings) : 1) {}

int AdaptiveSampler::corner_lens_samples(const RenderSettings& settings) {
    return std::max(2, settings.corner_sample_factor * settings.aa_samples / 4);
}

AdaptiveSampler::Corner AdaptiveSampler::corner(int cx, int cy, RayStats& stats) const {
    const PathKey key{SampleDomain::PixelCorner,
                      static_cast<std::uint64_t>(cy) * (static_cast<std::uint64_t>(width_) + 1) +
                          static_cast<std::uint64_t>(cx),
                      0};
    ++stats.corner;
    Corner c;
    Vec3 variance(0.0f);
    if (corner_lens_samples_ == 1) {
        const Ray ray = camera_.generate(static_cast<float>(cx), static_cast<float>(cy));
        c.radiance = integrator_.radiance(ray, key, stats, &variance);
    } else {
        c.radiance = through_lens(cx, cy, key, stats, variance);
    }
    c.contrast = contrast_value(c.radiance);
    c.noise = contrast_noise(c.radiance, variance);
    return c;
}

Vec3 AdaptiveSampler::through_lens(int cx, int cy, const PathKey& corner_key, RayStats& stats,
                                   Vec3& variance) const {
    // One corner point seen from several lens points: their spread is the lens's share of the
    // corner's noise, which the refinement test must allow for as it does for light samples.
    const int m = corner_lens_samples_;
    const std::uint64_t strata = random_bits(settings_.seed, corner_key, kLensStrata);
    const std::uint64_t shuffle = random_bits(settings_.seed, corner_key, kLensShuffle);
    Vec3 sum(0.0f), sum_sq(0.0f), path_variance(0.0f);
    for (int k = 0; k < m; ++k) {
        PathKey key = corner_key;
        key.sample = static_cast<std::uint32_t>(k);
        const Vec2 lens = lens_sample(settings_.seed, key, k, m, strata, shuffle);
        const Ray ray = camera_.generate(static_cast<float>(cx), static_cast<float>(cy), lens);
        Vec3 v(0.0f);
        const Vec3 l = integrator_.radiance(ray, key, stats, &v);
        sum += l;
        sum_sq += l * l;
        path_variance += v;
    }
    stats.corner += static_cast<std::uint64_t>(m - 1);
    const float fm = static_cast<float>(m);
    const Vec3 mean = sum / fm;
    // The spread already holds the paths' own noise; their reported variance is a floor where
    // the few lens points happen to agree.
    const Vec3 spread = glm::max(Vec3(0.0f), sum_sq / fm - mean * mean) / (fm - 1.0f);
    variance = glm::max(spread, path_variance / (fm * fm));
    return mean;
}

Vec3 AdaptiveSampler::jittered(int px, int py, bool refinement, RayStats& stats) const {
    const int n = settings_.aa_samples;
    const std::uint64_t pixel =
        static_cast<std::uint64_t>(py) * static_cast<std::uint64_t>(width_) +
        static_cast<std::uint64_t>(px);
    const std::uint64_t shuffle =
        random_bits(settings_.seed, PathKey{SampleDomain::PixelSample, pixel, 0}, kPixelShuffle);
    const bool lens = camera_.has_lens();
    const PathKey pixel_key{SampleDomain::PixelSample, pixel, 0};
    const std::uint64_t lens_strata =
        lens ? random_bits(settings_.seed, pixel_key, kLensStrata) : 0;
    const std::uint64_t lens_shuffle =
        lens ? random_bits(settings_.seed, pixel_key, kLensShuffle) : 0;
    Vec3 sum(0.0f);
    for (int s = 0; s < n; ++s) {
        const PathKey key{SampleDomain::PixelSample, pixel, static_cast<std::uint32_t>(s)};
        // One sample goes to the pixel's centre: the best single point for a box filter, and
        // what Tachyon does (docs/sampling.md compares it with a random point).
        const Vec2 o =
            n == 1 ? Vec2(0.5f)
                   : stratified_sample(s, n, random_float(settings_.seed, key, kPixelJitterX),
                                       random_float(settings_.seed, key, kPixelJitterY), shuffle);
        const float x = static_cast<float>(px) + o.x;
        const float y = static_cast<float>(py) + o.y;
        const Ray ray =
            lens ? camera_.generate(
                       x, y, lens_sample(settings_.seed, key, s, n, lens_strata, lens_shuffle))
                 : camera_.generate(x, y);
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

bool AdaptiveSampler::is_curved(const CornerRuns& runs, float threshold, float noise_sigmas) {
    for (const CornerRun& run : runs) {
        if (run[0] == nullptr) return true;  // nothing to fit: the contrast test decides
        const Vec3 bend = glm::abs(run[0]->contrast - 2.0f * run[1]->contrast + run[2]->contrast);
        // Independent noise of the three corners, the centre's counted twice.
        const Vec3 noise =
            glm::sqrt(run[0]->noise * run[0]->noise + 4.0f * run[1]->noise * run[1]->noise +
                      run[2]->noise * run[2]->noise);
        if (max_component(bend - (Vec3(threshold) + noise_sigmas * noise)) > 0.0f) return true;
    }
    return false;
}

}  // namespace fastrt
