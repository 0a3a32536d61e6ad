// The curvature test of adaptive anti-aliasing (aa_curvature_test): smooth gradients are not
// refined, edges still are, the corners it reads do not depend on the tile, and switching it
// off gives the contrast test alone, to the bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "common/image/film.h"
#include "common/image/image_metrics.h"
#include "common/render/render_context.h"
#include "test_render.h"
#include "test_scenes.h"
#include "worker/tile_renderer.h"

namespace fastrt {
namespace {

using testing::bit_identical;
using testing::make_empty_scene;
using testing::make_material;
using testing::make_point_light;
using testing::render;
using testing::Render;

using Corner = AdaptiveSampler::Corner;

// Corners in a row with the given contrast values (grey) and noise.
std::array<Corner, 3> run_of(float a, float b, float c, float noise = 0.0f) {
    std::array<Corner, 3> r{};
    const float v[3] = {a, b, c};
    for (int i = 0; i < 3; ++i) {
        r[static_cast<std::size_t>(i)].contrast = Vec3(v[i]);
        r[static_cast<std::size_t>(i)].noise = Vec3(noise);
    }
    return r;
}

// All 8 runs of a pixel the same run.
AdaptiveSampler::CornerRuns runs_of(const std::array<Corner, 3>& r) {
    AdaptiveSampler::CornerRuns runs{};
    for (auto& run : runs) run = {&r[0], &r[1], &r[2]};
    return runs;
}

TEST(CurvatureTest, StraightRunsAreSmoothBentRunsAreCurved) {
    // A steep ramp (a contrast of 0.1 a corner, ten times the threshold) is straight.
    const auto ramp = run_of(0.3f, 0.4f, 0.5f);
    EXPECT_FALSE(AdaptiveSampler::is_curved(runs_of(ramp), 0.01f, 2.0f));
    // A step of 0.1 between the centre and the next corner bends the run by the step.
    const auto step = run_of(0.3f, 0.3f, 0.4f);
    EXPECT_TRUE(AdaptiveSampler::is_curved(runs_of(step), 0.01f, 2.0f));
    // One bent run of the eight is enough.
    AdaptiveSampler::CornerRuns mixed = runs_of(ramp);
    mixed[5] = {&step[0], &step[1], &step[2]};
    EXPECT_TRUE(AdaptiveSampler::is_curved(mixed, 0.01f, 2.0f));
    // The bend is compared with the threshold: 0.009 is within it, 0.011 not.
    const auto slight = run_of(0.3f, 0.3f, 0.309f);
    EXPECT_FALSE(AdaptiveSampler::is_curved(runs_of(slight), 0.01f, 0.0f));
    const auto more = run_of(0.3f, 0.3f, 0.311f);
    EXPECT_TRUE(AdaptiveSampler::is_curved(runs_of(more), 0.01f, 0.0f));
    // A per-channel test: a bend in blue alone counts.
    auto blue = ramp;
    blue[2].contrast.z += 0.05f;
    EXPECT_TRUE(AdaptiveSampler::is_curved(runs_of(blue), 0.01f, 2.0f));
    // No run (an image one pixel wide): nothing to fit, so the contrast test decides.
    AdaptiveSampler::CornerRuns none = runs_of(ramp);
    none[2] = {nullptr, nullptr, nullptr};
    EXPECT_TRUE(AdaptiveSampler::is_curved(none, 0.01f, 2.0f));
}

TEST(CurvatureTest, AllowsForTheNoiseOfTheSecondDifference) {
    // The bend's noise is sqrt(1 + 4 + 1) = 2.45 times one corner's: 0.08 of bend is within
    // 0.01 + 2 x 2.45 x 0.02 = 0.108, and beyond 0.01 + 1 x 0.049.
    const auto noisy = run_of(0.3f, 0.3f, 0.38f, 0.02f);
    EXPECT_FALSE(AdaptiveSampler::is_curved(runs_of(noisy), 0.01f, 2.0f));
    EXPECT_TRUE(AdaptiveSampler::is_curved(runs_of(noisy), 0.01f, 1.0f));
    EXPECT_TRUE(AdaptiveSampler::is_curved(runs_of(noisy), 0.01f, 0.0f));
}

TEST(CurvatureTest, RunsAreCentredOnTheCornerAndMovedInAtTheBorder) {
    // Corner (cx, cy) encoded as cx + 100 cy, so each run names its corners.
    std::vector<Corner> grid(11 * 11);
    for (int cy = 0; cy <= 10; ++cy) {
        for (int cx = 0; cx <= 10; ++cx) grid[cy * 11 + cx].contrast = Vec3(cx + 100.0f * cy);
    }
    const auto at = [&](int cx, int cy) -> const Corner& { return grid[cy * 11 + cx]; };
    const auto name = [](const AdaptiveSampler::CornerRun& r) {
        return std::array<float, 3>{r[0]->contrast.x, r[1]->contrast.x, r[2]->contrast.x};
    };
    // Pixel (4, 6) of a 10 x 10 image: corner (4, 6) along x is (3, 4, 5) in row 6.
    const auto inner = AdaptiveSampler::corner_runs(4, 6, 10, 10, at);
    EXPECT_EQ(name(inner[0]), (std::array<float, 3>{603, 604, 605}));
    EXPECT_EQ(name(inner[1]), (std::array<float, 3>{504, 604, 704}));
    EXPECT_EQ(name(inner[7]), (std::array<float, 3>{605, 705, 805}));  // (5, 7) along y
    // Pixel (0, 9): corner (0, cy) along x moves in to (0, 1, 2); corner (cx, 10) along y to
    // rows 8, 9, 10.
    const auto border = AdaptiveSampler::corner_runs(0, 9, 10, 10, at);
    EXPECT_EQ(name(border[0]), (std::array<float, 3>{900, 901, 902}));
    EXPECT_EQ(name(border[2]), (std::array<float, 3>{900, 901, 902}));
    EXPECT_EQ(name(border[5]), (std::array<float, 3>{800, 900, 1000}));
    // An image one corner wide along y has no runs along y.
    const auto flat = AdaptiveSampler::corner_runs(3, 0, 10, 1, at);
    EXPECT_EQ(flat[1][0], nullptr);
    EXPECT_NE(flat[0][0], nullptr);
}

// A large diffuse sphere filling most of a black image, lit from the side by a point light
// (no sampling noise): a smooth shading gradient everywhere but at the silhouette and the
// terminator.
Scene make_side_lit_sphere(int width, int height) {
    Scene s = make_empty_scene(width, height, Vec3(0, 0, -4), Vec3(0, 0, 0), 40.0f);
    s.background = Vec3(0.0f);
    s.materials = {make_material("diffuse", Vec3(0.8f, 0.6f, 0.5f))};
    s.spheres.push_back(Sphere{DVec3(0.0), 1.3f, 0});
    s.lights.push_back(make_point_light(Vec3(-6, 2, -1), Vec3(1.0f)));
    s.ambient = Vec3(0.05f);
    return s;
}

// The image's own corner contrast: pixels whose corners differ by more than `step` in some
// channel (a silhouette against black here).
std::vector<std::uint8_t> strong_steps(const Scene& scene, const RenderSettings& settings,
                                       float step) {
    const RenderContext context(scene, settings);
    RayStats stats;
    const int w = scene.width;
    std::vector<Vec3> c(static_cast<std::size_t>(w + 1) * (scene.height + 1));
    for (int cy = 0; cy <= scene.height; ++cy) {
        for (int cx = 0; cx <= w; ++cx) {
            c[cy * (w + 1) + cx] = context.sampler().corner(cx, cy, stats).contrast;
        }
    }
    std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * scene.height, 0);
    for (int py = 0; py < scene.height; ++py) {
        for (int px = 0; px < w; ++px) {
            const std::size_t i = static_cast<std::size_t>(py) * (w + 1) + px;
            const Vec3 q[4] = {c[i], c[i + 1], c[i + w + 1], c[i + w + 2]};
            const Vec3 lo = glm::min(glm::min(q[0], q[1]), glm::min(q[2], q[3]));
            const Vec3 hi = glm::max(glm::max(q[0], q[1]), glm::max(q[2], q[3]));
            out[static_cast<std::size_t>(py) * w + px] = max_component(hi - lo) > step;
        }
    }
    return out;
}

TEST(CurvatureTest, SmoothSphereRefinesFarLessThanTheContrastTestForNoMoreError) {
    const Scene scene = make_side_lit_sphere(128, 96);
    RenderSettings reference_settings;
    reference_settings.adaptive_aa = false;
    reference_settings.aa_samples = 64;
    reference_settings.seed = 5;
    const Render reference = render(scene, reference_settings, 2, 16);
    RenderSettings contrast_only;
    contrast_only.aa_curvature_test = false;
    const Render before = render(scene, contrast_only, 2, 16);
    const Render after = render(scene, RenderSettings{}, 2, 16);
    const double e_before = compare_srgb8(before.image, reference.image).rmse;
    const double e_after = compare_srgb8(after.image, reference.image).rmse;
    RecordProperty("refined_contrast_test", std::to_string(before.stats.refined_pixels));
    RecordProperty("refined_curvature_test", std::to_string(after.stats.refined_pixels));
    RecordProperty("rmse8_contrast_test", std::to_string(e_before));
    RecordProperty("rmse8_curvature_test", std::to_string(e_after));
    // The gradient refines most of the sphere under the contrast test alone.
    EXPECT_GT(before.stats.refined_pixels, 128u * 96u / 5u);
    EXPECT_LT(after.stats.refined_pixels * 4, before.stats.refined_pixels);
    EXPECT_LT(after.stats.total(), before.stats.total());
    EXPECT_LE(e_after, 1.1 * e_before + 0.05);  // in 8-bit codes
    // Every pixel the curvature test kept is one the contrast test refines too.
    for (std::size_t i = 0; i < after.refined.size(); ++i) {
        if (after.refined[i]) {
            EXPECT_TRUE(before.refined[i]) << "pixel " << i;
        }
    }
}

TEST(CurvatureTest, SilhouetteStillRefines) {
    const Scene scene = make_side_lit_sphere(128, 96);
    const std::vector<std::uint8_t> edge = strong_steps(scene, RenderSettings{}, 0.2f);
    const Render after = render(scene, RenderSettings{}, 2, 16);
    std::size_t edges = 0;
    for (std::size_t i = 0; i < edge.size(); ++i) {
        if (!edge[i]) continue;
        ++edges;
        EXPECT_TRUE(after.refined[i]) << "edge pixel " << i << " not refined";
    }
    EXPECT_GT(edges, 100u);  // the lit half of the rim
}

TEST(CurvatureTest, SameBitsForEveryTileShape) {
    const Scene scene = testing::make_soft_shadow_scene(37, 23);
    const Render whole = render(scene, RenderSettings{}, 2, scene.height, 0);
    EXPECT_GT(whole.stats.refined_pixels, 0u);
    for (const auto& shape :
         {std::array<int, 2>{1, 0}, std::array<int, 2>{2, 0}, std::array<int, 2>{5, 7},
          std::array<int, 2>{1, 1}, std::array<int, 2>{3, 2}}) {
        const Render r = render(scene, RenderSettings{}, 2, shape[0], shape[1]);
        EXPECT_TRUE(bit_identical(r.image, whole.image)) << shape[0] << " x " << shape[1];
        EXPECT_EQ(r.refined, whole.refined) << shape[0] << " x " << shape[1];
    }
}

// The adaptive renderer before the curvature test, written out: each pixel's 4 corners, the
// contrast test, the refined or corner-mean value. With the test off the renderer must give
// exactly these bits.
Image contrast_test_render(const Scene& scene, const RenderSettings& settings) {
    const RenderContext context(scene, settings);
    const AdaptiveSampler& sampler = context.sampler();
    RayStats stats;
    const int w = scene.width;
    std::vector<Corner> c(static_cast<std::size_t>(w + 1) * (scene.height + 1));
    for (int cy = 0; cy <= scene.height; ++cy) {
        for (int cx = 0; cx <= w; ++cx) c[cy * (w + 1) + cx] = sampler.corner(cx, cy, stats);
    }
    Image image(w, scene.height);
    for (int py = 0; py < scene.height; ++py) {
        for (int px = 0; px < w; ++px) {
            const std::size_t i = static_cast<std::size_t>(py) * (w + 1) + px;
            const Corner* q[4] = {&c[i], &c[i + 1], &c[i + w + 1], &c[i + w + 2]};
            const Vec3 mean =
                0.25f * (q[0]->radiance + q[1]->radiance + q[2]->radiance + q[3]->radiance);
            const bool refine = AdaptiveSampler::needs_refinement(
                {q[0]->contrast, q[1]->contrast, q[2]->contrast, q[3]->contrast},
                {q[0]->noise, q[1]->noise, q[2]->noise, q[3]->noise}, settings.aa_threshold,
                settings.aa_noise_sigmas);
            image.at(px, py) = refine ? sampler.refined(px, py, mean, stats) : mean;
        }
    }
    return image;
}

TEST(CurvatureTest, OffIsTheContrastTestToTheBit) {
    const Scene scene = testing::make_soft_shadow_scene(40, 30);
    for (const float sigmas : {2.0f, 0.0f}) {
        RenderSettings off;
        off.aa_curvature_test = false;
        off.aa_noise_sigmas = sigmas;
        const Render r = render(scene, off, 2, 7);
        EXPECT_TRUE(bit_identical(r.image, contrast_test_render(scene, off))) << sigmas;
        RenderSettings on = off;
        on.aa_curvature_test = true;
        EXPECT_LT(render(scene, on, 2, 7).stats.refined_pixels, r.stats.refined_pixels);
    }
}

}  // namespace
}  // namespace fastrt
