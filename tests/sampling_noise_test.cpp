// Sampling noise and what the adaptive sampler does with it: stratified grids that cover the
// whole square for any count, the variance the integrator reports for its sampled estimates,
// the extra samples pixel corners take, and the noise-aware refinement test.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "common/image/image_metrics.h"
#include "common/render/render_context.h"
#include "common/render/stratified.h"
#include "test_render.h"
#include "test_scenes.h"

namespace fastrt {
namespace {

using testing::make_plane_only_scene;
using testing::make_rect_light;
using testing::make_soft_shadow_scene;
using testing::render;
using testing::Render;

TEST(Stratified, EveryCountUsesEveryCellOfItsGrid) {
    for (int n = 1; n <= 100; ++n) {
        const int rows = stratified_rows(n);
        const int cols = n / rows;
        ASSERT_EQ(rows * cols, n) << n;
        EXPECT_LE(rows, cols) << n;
        std::set<std::pair<int, int>> cells;
        double mean = 0.0;
        for (int i = 0; i < n; ++i) {
            const Vec2 p = stratum_centre(i, n);
            cells.insert({static_cast<int>(p.x * cols), static_cast<int>(p.y * rows)});
            mean += p.x + 2.0 * p.y;
        }
        // The cell midpoints integrate a linear function exactly only when the cells tile
        // the square: x + 2y has mean 1.5 over it.
        EXPECT_EQ(cells.size(), static_cast<std::size_t>(n)) << n;
        EXPECT_NEAR(mean / n, 1.5, 1e-5) << n;
    }
    EXPECT_EQ(stratified_rows(9), 3);
    EXPECT_EQ(stratified_rows(8), 2);  // 4 x 2, not 8 of a 3 x 3 grid
    EXPECT_EQ(stratified_rows(36), 6);
    EXPECT_EQ(stratified_rows(7), 1);  // prime: strips
}

TEST(Stratified, KeyedPermutationIsABijection) {
    for (std::uint32_t n = 1; n <= 300; ++n) {
        for (std::uint64_t key : {0ull, 1ull, 0x9e3779b97f4a7c15ull, ~0ull}) {
            std::set<std::uint32_t> seen;
            for (std::uint32_t i = 0; i < n; ++i) {
                const std::uint32_t p = keyed_permutation(i, n, key);
                ASSERT_LT(p, n);
                seen.insert(p);
            }
            EXPECT_EQ(seen.size(), n) << n << " " << key;
        }
    }
    // Different keys give different orders.
    std::set<std::vector<std::uint32_t>> orders;
    for (std::uint64_t key = 0; key < 50; ++key) {
        std::vector<std::uint32_t> order;
        for (std::uint32_t i = 0; i < 9; ++i) order.push_back(keyed_permutation(i, 9, mix64(key)));
        orders.insert(order);
    }
    EXPECT_GT(orders.size(), 25u);
}

// Multi-jittered: for any count and shuffle, one sample per grid cell and one per thin strip
// of width 1/n along each axis, whatever the jitter.
TEST(Stratified, SamplesAreStratifiedInCellsAndInStripsAlongBothAxes) {
    for (int n = 1; n <= 100; ++n) {
        for (std::uint64_t shuffle : {0ull, 12345ull, 0xdeadbeefcafef00dull}) {
            for (float u : {0.001f, 0.5f, 0.999f}) {  // off the strip edges: no rounding doubt
                const int rows = stratified_rows(n);
                const int cols = n / rows;
                std::set<std::pair<int, int>> cells;
                std::set<int> strips_x;
                std::set<int> strips_y;
                for (int i = 0; i < n; ++i) {
                    const Vec2 p = stratified_sample(i, n, u, u, shuffle);
                    ASSERT_GE(p.x, 0.0f);
                    ASSERT_LT(p.x, 1.0f);
                    ASSERT_GE(p.y, 0.0f);
                    ASSERT_LT(p.y, 1.0f);
                    cells.insert({static_cast<int>(p.x * cols), static_cast<int>(p.y * rows)});
                    strips_x.insert(static_cast<int>(p.x * n));
                    strips_y.insert(static_cast<int>(p.y * n));
                }
                EXPECT_EQ(cells.size(), static_cast<std::size_t>(n)) << n;
                EXPECT_EQ(strips_x.size(), static_cast<std::size_t>(n)) << n;
                EXPECT_EQ(strips_y.size(), static_cast<std::size_t>(n)) << n;
            }
        }
    }
}

RenderSettings with_seed(RenderSettings s, std::uint64_t seed) {
    s.seed = seed;
    return s;
}

// Every corner of the soft-shadow scene, for two seeds: a corner whose value changes with the
// seed reports noise. The one exception is a light that straddles the surface's horizon with
// every sample of one seed behind it (no sample, no estimate of the spread): its light arrives
// at a grazing angle, and the change stays below two 8-bit levels.
TEST(SamplingNoise, CornersReportNoiseWhereTheSeedMatters) {
    const Scene scene = make_soft_shadow_scene(24, 18);
    for (bool adaptive_shadows : {true, false}) {
        RenderSettings s;
        s.adaptive_shadows = adaptive_shadows;
        const RenderContext a(scene, with_seed(s, 1));
        const RenderContext b(scene, with_seed(s, 2));
        int noisy = 0;
        int quiet = 0;
        int unreported = 0;
        RayStats stats;
        for (int y = 0; y <= scene.height; ++y) {
            for (int x = 0; x <= scene.width; ++x) {
                const AdaptiveSampler::Corner ca = a.sampler().corner(x, y, stats);
                const AdaptiveSampler::Corner cb = b.sampler().corner(x, y, stats);
                const float change = max_component(glm::abs(ca.contrast - cb.contrast));
                if (max_component(ca.noise) > 0.0f) {
                    ++noisy;
                    continue;
                }
                ++quiet;
                if (change > 0.0f) {
                    ++unreported;
                    EXPECT_LT(change, 2.0f / 255.0f) << x << "," << y;
                }
            }
        }
        EXPECT_GT(noisy, 0);
        EXPECT_LE(unreported, 2);
        // With adaptive shadows, lit and fully shadowed points are noise-free.
        if (adaptive_shadows) {
            EXPECT_GT(quiet, noisy);
            EXPECT_EQ(unreported, 0);
        }
    }
}

// The reported noise is an honest (conservative) standard deviation: at the noisiest corner
// of a penumbra, the spread of its value over 200 seeds is no larger than reported.
TEST(SamplingNoise, ReportedNoiseBoundsTheSpreadOverSeeds) {
    const Scene scene = make_soft_shadow_scene(24, 18);
    const RenderSettings s;
    int bx = 0;
    int by = 0;
    float best = 0.0f;
    {
        const RenderContext c(scene, s);
        RayStats stats;
        for (int y = 0; y <= scene.height; ++y) {
            for (int x = 0; x <= scene.width; ++x) {
                const float n = c.sampler().corner(x, y, stats).noise.x;
                if (n > best) {
                    best = n;
                    bx = x;
                    by = y;
                }
            }
        }
    }
    ASSERT_GT(best, 0.0f);
    double sum = 0.0;
    double sum_sq = 0.0;
    double reported = 0.0;
    const int seeds = 200;
    for (int seed = 1; seed <= seeds; ++seed) {
        const RenderContext c(scene, with_seed(s, static_cast<std::uint64_t>(seed)));
        RayStats stats;
        const AdaptiveSampler::Corner corner = c.sampler().corner(bx, by, stats);
        sum += corner.contrast.x;
        sum_sq += double(corner.contrast.x) * corner.contrast.x;
        reported += corner.noise.x;
    }
    const double mean = sum / seeds;
    const double spread = std::sqrt(std::max(0.0, sum_sq / seeds - mean * mean));
    reported /= seeds;
    RecordProperty("spread", std::to_string(spread));
    RecordProperty("reported", std::to_string(reported));
    EXPECT_GT(spread, 0.0);
    EXPECT_LE(spread, 1.1 * reported);
    // Conservative, not absurd: stratification makes the true spread smaller than the
    // independent-sample estimate, but not by an order of magnitude.
    EXPECT_GT(spread, 0.2 * reported);
}

// Corners take corner_sample_factor times the light samples: on a plane under a rect light,
// with sampled shadows and no refinement, every corner traces exactly n x factor rays.
TEST(SamplingNoise, CornersTakeFactorTimesTheLightSamples) {
    Scene s = make_plane_only_scene(10, 8);
    s.lights.push_back(make_rect_light(Vec3(-1, 3, -1), Vec3(2, 0, 0), Vec3(0, 0, 2)));
    for (int factor : {1, 4}) {
        RenderSettings settings;
        settings.adaptive_shadows = false;
        settings.aa_threshold = 1.0f;  // never refine
        settings.shadow_samples = 9;
        settings.corner_sample_factor = factor;
        const Render r = render(s, settings, 2, s.height);
        EXPECT_EQ(r.stats.refined_pixels, 0u);
        EXPECT_EQ(r.stats.corner, 11u * 9u);
        EXPECT_EQ(r.stats.shadow, r.stats.corner * 9u * static_cast<unsigned>(factor));
    }
}

TEST(SamplingNoise, RefinementTestAllowsForTheCornersNoise) {
    std::array<Vec3, 4> c{Vec3(0.5f), Vec3(0.5f), Vec3(0.5f), Vec3(0.5f)};
    std::array<Vec3, 4> noise{};
    noise[1] = Vec3(0.0f, 0.02f, 0.0f);  // the noisiest corner sets the allowance
    c[2].y += 0.049f;                    // within 0.01 + 2 x 0.02
    EXPECT_FALSE(AdaptiveSampler::needs_refinement(c, noise, 0.01f, 2.0f));
    c[2].y = 0.5f + 0.051f;
    EXPECT_TRUE(AdaptiveSampler::needs_refinement(c, noise, 0.01f, 2.0f));
    EXPECT_TRUE(AdaptiveSampler::needs_refinement(c, noise, 0.01f, 0.0f));  // the plain test
    // The allowance is per channel: noise in green does not excuse a step in red.
    c[2] = Vec3(0.5f + 0.02f, 0.5f, 0.5f);
    EXPECT_TRUE(AdaptiveSampler::needs_refinement(c, noise, 0.01f, 2.0f));
    // No noise, no allowance, whatever the sigmas.
    EXPECT_EQ(AdaptiveSampler::contrast_noise(Vec3(0.3f), Vec3(0.0f)), Vec3(0.0f));
    EXPECT_GT(AdaptiveSampler::contrast_noise(Vec3(0.3f), Vec3(1e-4f)).x, 0.0f);
}

// A plane seen from above, half shadowed by a wall's edge under a wide light: most of the
// image is one smooth penumbra.
Scene make_penumbra_scene(int width, int height) {
    Scene s = make_plane_only_scene(width, height);
    Mesh wall;  // a horizontal sheet over x < 0, between the light and the plane
    wall.positions = {DVec3(-20, 2, -20), DVec3(0, 2, -20), DVec3(0, 2, 20), DVec3(-20, 2, 20)};
    wall.triangles = {UVec3(0, 1, 2), UVec3(0, 2, 3)};
    s.meshes.push_back(wall);
    s.lights.push_back(make_rect_light(Vec3(-1, 4, -1), Vec3(2, 0, 0), Vec3(0, 0, 2)));
    return s;
}

// Against a converged reference on a scene that is nearly all penumbra, the noise-aware
// defaults refine far fewer pixels than the paper's plain test, for less error.
TEST(SamplingNoise, NoiseAwareRefinementRefinesLessForNoMoreError) {
    const Scene scene = make_penumbra_scene(40, 30);
    RenderSettings reference_settings;
    reference_settings.adaptive_aa = false;
    reference_settings.adaptive_shadows = false;
    reference_settings.aa_samples = 16;
    reference_settings.shadow_samples = 256;
    reference_settings.seed = 99;
    const Render reference = render(scene, reference_settings, 2, scene.height);
    RenderSettings plain;
    plain.corner_sample_factor = 1;
    plain.aa_noise_sigmas = 0.0f;
    const Render p = render(scene, plain, 2, scene.height);
    const Render d = render(scene, RenderSettings{}, 2, scene.height);
    RenderSettings naive;
    naive.adaptive_aa = false;
    naive.adaptive_shadows = false;
    const Render n = render(scene, naive, 2, scene.height);
    const double e_plain = compare_linear(p.image, reference.image).rmse;
    const double e_default = compare_linear(d.image, reference.image).rmse;
    const double e_naive = compare_linear(n.image, reference.image).rmse;
    RecordProperty("rmse_plain", std::to_string(e_plain));
    RecordProperty("rmse_noise_aware", std::to_string(e_default));
    RecordProperty("refined_plain", std::to_string(p.stats.refined_pixels));
    RecordProperty("refined_noise_aware", std::to_string(d.stats.refined_pixels));
    EXPECT_LT(d.stats.refined_pixels * 2, p.stats.refined_pixels);
    EXPECT_LT(d.stats.total(), p.stats.total());
    EXPECT_LE(e_default, 1.05 * e_plain);
    // Measured: plain 0.0057, defaults 0.0038 (0.0029 without the corner blend, which adds a
    // little bias at the 30 straight edges this tiny image refines), naive 9/9 0.0042.
    EXPECT_LE(e_default, e_naive);
}

}  // namespace
}  // namespace fastrt
