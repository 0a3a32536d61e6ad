// A refined pixel's value blends its jittered samples with the mean of its 4 corner rays
// (RenderSettings::aa_corner_weight): the share the corners get, that weight 0 is the paper's
// refinement exactly, and that the blend lowers the error where edges dominate.
#include <gtest/gtest.h>

#include <cmath>

#include "common/image/image_metrics.h"
#include "common/render/render_context.h"
#include "test_render.h"
#include "test_scenes.h"

namespace fastrt {
namespace {

using testing::make_empty_scene;
using testing::make_material;
using testing::make_point_light;
using testing::render;
using testing::Render;

// Rows of small spheres on a plane under one point light: most refined pixels hold a sphere's
// silhouette or a hard shadow's edge, as in Tachyon's balls.dat.
Scene make_small_spheres_scene(int width, int height) {
    Scene s =
        make_empty_scene(width, height, Vec3(0.0f, 2.5f, -4.0f), Vec3(0.0f, 0.2f, 0.0f), 40.0f);
    s.background = Vec3(0.08f, 0.36f, 0.75f);
    s.materials = {make_material("ground", Vec3(0.8f, 0.6f, 0.3f)),
                   make_material("ball", Vec3(0.5f), 0.5f)};
    s.lights.push_back(make_point_light(Vec3(2.0f, 5.0f, -2.0f), Vec3(0.9f)));
    s.planes.push_back(Plane{DVec3(0.0f), Vec3(0.0f, 1.0f, 0.0f), 0});
    for (int i = 0; i < 8; ++i) {
        for (int j = 0; j < 5; ++j) {
            const DVec3 c(-1.4f + 0.4f * static_cast<float>(i), 0.15f,
                          -0.8f + 0.4f * static_cast<float>(j));
            s.spheres.push_back(Sphere{c, 0.15f, 1});
        }
    }
    return s;
}

TEST(CornerWeight, ShareFollowsTheStratifiedErrorLaw) {
    EXPECT_EQ(AdaptiveSampler::corner_share(1, 0.0f), 0.0f);
    EXPECT_EQ(AdaptiveSampler::corner_share(9, 0.0f), 0.0f);
    // Weight w against n samples: w^1.5 / (n^1.5 + w^1.5).
    EXPECT_NEAR(AdaptiveSampler::corner_share(1, 2.0f), 2.828427f / 3.828427f, 1e-6f);
    EXPECT_NEAR(AdaptiveSampler::corner_share(9, 2.0f), 2.828427f / 29.828427f, 1e-6f);
    EXPECT_NEAR(AdaptiveSampler::corner_share(4, 4.0f), 0.5f, 1e-6f);
    float previous = 1.0f;
    for (int n = 1; n <= 1024; n *= 2) {
        const float a = AdaptiveSampler::corner_share(n, 2.0f);
        EXPECT_GT(a, 0.0f) << n;
        EXPECT_LT(a, previous) << n;  // more samples of its own, less of the corners
        EXPECT_GT(AdaptiveSampler::corner_share(n, 3.0f), a) << n;
        previous = a;
    }
    EXPECT_LT(AdaptiveSampler::corner_share(1024, 2.0f), 1e-4f);
}

// Weight 0 refines exactly as the paper does: every refined pixel is its jittered samples'
// mean, to the bit. Any weight refines the same pixels with the same rays, and changes only
// the refined pixels.
TEST(CornerWeight, ZeroIsThePapersRefinementAndTheBlendCostsNoRays) {
    const Scene scene = make_small_spheres_scene(48, 36);
    RenderSettings paper;
    paper.aa_samples = 4;
    paper.aa_corner_weight = 0.0f;
    RenderSettings blended = paper;
    blended.aa_corner_weight = 2.0f;
    const Render p = render(scene, paper, 2, 7);
    const Render b = render(scene, blended, 2, 7);
    ASSERT_EQ(p.refined, b.refined);
    EXPECT_EQ(p.stats.total(), b.stats.total());
    EXPECT_GT(p.stats.refined_pixels, 100u);

    const RenderContext context(scene, paper);
    RayStats stats;
    std::size_t differing = 0;
    for (int y = 0; y < scene.height; ++y) {
        for (int x = 0; x < scene.width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * scene.width + x;
            if (!p.refined[i]) {
                EXPECT_EQ(p.image.pixels[i], b.image.pixels[i]) << x << "," << y;
                continue;
            }
            EXPECT_EQ(p.image.pixels[i], context.sampler().jittered(x, y, true, stats))
                << x << "," << y;
            if (p.image.pixels[i] != b.image.pixels[i]) ++differing;
        }
    }
    EXPECT_GT(differing * 2, static_cast<std::size_t>(p.stats.refined_pixels));
}

// Where edges dominate, few jittered samples alone are the worst estimate of a pixel; with
// the corners blended in, the error against a converged reference falls, and it converges as
// the samples grow (the corners' share vanishes).
TEST(CornerWeight, LowersTheErrorAtEdgesAndStillConverges) {
    const Scene scene = make_small_spheres_scene(64, 48);
    RenderSettings reference_settings;
    reference_settings.adaptive_aa = false;
    reference_settings.aa_samples = 400;
    reference_settings.seed = 7;
    const Render reference = render(scene, reference_settings, 2, scene.height);
    auto error = [&](int samples, float weight) {
        RenderSettings s;
        s.aa_samples = samples;
        s.aa_corner_weight = weight;
        const Render r = render(scene, s, 2, scene.height);
        return compare_linear(r.image, reference.image).rmse;
    };
    const double paper1 = error(1, 0.0f), blended1 = error(1, 2.0f);
    const double paper4 = error(4, 0.0f), blended4 = error(4, 2.0f);
    const double paper64 = error(64, 0.0f), blended64 = error(64, 2.0f);
    RecordProperty("rmse_1", std::to_string(paper1) + " -> " + std::to_string(blended1));
    RecordProperty("rmse_4", std::to_string(paper4) + " -> " + std::to_string(blended4));
    RecordProperty("rmse_64", std::to_string(paper64) + " -> " + std::to_string(blended64));
    EXPECT_LT(blended1, 0.7 * paper1);
    EXPECT_LT(blended4, 0.95 * paper4);
    EXPECT_LT(blended64, 0.5 * blended4);
    EXPECT_LT(blended64, 1.2 * paper64);
}

}  // namespace
}  // namespace fastrt
