// The renderer end to end on small scenes built in code: determinism across threads and tile
// sizes, ray-count formulas, the scene plan, and convergence of adaptive and naive sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "common/image/film.h"
#include "common/image/image_metrics.h"
#include "common/render/light_sampling.h"
#include "common/render/render_context.h"
#include "test_render.h"
#include "test_scenes.h"
#include "worker/tile_renderer.h"

namespace fastrt {
namespace {

using testing::bit_identical;
using testing::make_material;
using testing::make_plane_only_scene;
using testing::make_rect_light;
using testing::make_soft_shadow_scene;
using testing::render;
using testing::Render;

RenderSettings naive(int spp, int shadow_samples) {
    RenderSettings s;
    s.adaptive_aa = false;
    s.adaptive_shadows = false;
    s.aa_samples = spp;
    s.shadow_samples = shadow_samples;
    return s;
}

TEST(Renderer, BitIdenticalForAnyThreadCountAndTileSize) {
    const Scene scene = make_soft_shadow_scene();
    for (const RenderSettings& settings : {RenderSettings{}, naive(4, 4)}) {
        const Render ref = render(scene, settings, 1, scene.height);
        for (int threads : {2, 3}) {
            for (int rows : {1, 7, scene.height}) {
                const Render r = render(scene, settings, threads, rows);
                EXPECT_TRUE(bit_identical(ref.image, r.image))
                    << "threads " << threads << ", tile rows " << rows;
                EXPECT_EQ(ref.refined, r.refined);
            }
        }
    }
}

TEST(Renderer, TwoDimensionalTilesGiveTheSameBits) {
    const Scene scene = make_soft_shadow_scene();
    const Render ref = render(scene, RenderSettings{}, 1, scene.height);
    const RenderContext context(scene, RenderSettings{});
    TileRenderer renderer(context, 2);
    Film film(scene.width, scene.height);
    RayStats stats;
    for (const Tile& tile : make_tiles(scene.width, scene.height, 7, 10)) {
        const TileResult r = renderer.render(tile);
        stats += r.stats;
        film.add_tile(r);
    }
    EXPECT_TRUE(bit_identical(ref.image, film.image()));
    // The tiles' corner grids, and at most the ring around each that the curvature test reads.
    std::uint64_t corners = 0;
    std::uint64_t rings = 0;
    for (const Tile& t : make_tiles(scene.width, scene.height, 7, 10)) {
        corners += std::uint64_t(t.width + 1) * (t.height + 1);
        rings += 2u * std::uint64_t(t.width + 3) + 2u * std::uint64_t(t.height + 1);
    }
    EXPECT_GE(stats.corner, corners);
    EXPECT_LE(stats.corner, corners + rings);
}

TEST(Renderer, SeedChangesNoiseButNotMean) {
    const Scene scene = make_soft_shadow_scene();
    RenderSettings a = naive(4, 4);
    RenderSettings b = a;
    b.seed = 12345;
    const Render ra = render(scene, a, 2, scene.height);
    const Render rb = render(scene, b, 2, scene.height);
    EXPECT_FALSE(bit_identical(ra.image, rb.image));
    EXPECT_NEAR(mean_luminance(ra.image), mean_luminance(rb.image), 0.01);
}

TEST(Renderer, CornerGridCostsWPlus1TimesRPlus1PerTile) {
    const Scene scene = make_soft_shadow_scene(40, 30);
    RenderSettings settings;  // adaptive, the contrast test alone (no ring of corners to read)
    settings.aa_curvature_test = false;
    for (int rows : {30, 10, 7}) {
        const Render r = render(scene, settings, 2, rows);
        const auto tiles = make_row_tiles(40, 30, rows);
        std::uint64_t expected = 0;
        for (const Tile& t : tiles) expected += std::uint64_t(t.width + 1) * (t.height + 1);
        EXPECT_EQ(r.stats.corner, expected) << rows;
        EXPECT_EQ(r.stats.camera, 0u);
        EXPECT_EQ(r.stats.refinement, r.stats.refined_pixels * settings.aa_samples);
        std::uint64_t marked = 0;
        for (auto m : r.refined) marked += m;
        EXPECT_EQ(marked, r.stats.refined_pixels);
        EXPECT_GT(r.stats.refined_pixels, 0u);
        EXPECT_LT(r.stats.refined_pixels, 40u * 30u);
    }
}

TEST(Renderer, NaiveTracesSppRaysInEveryPixel) {
    const Scene scene = make_soft_shadow_scene(20, 10);
    const Render r = render(scene, naive(5, 3), 2, 10);
    EXPECT_EQ(r.stats.camera, 20u * 10u * 5u);
    EXPECT_EQ(r.stats.corner, 0u);
    EXPECT_EQ(r.stats.refinement, 0u);
    EXPECT_EQ(r.stats.refined_pixels, 0u);
}

TEST(Renderer, RefinementThresholdIsPerChannelRangeOfEncodedCorners) {
    const Vec3 base(0.5f);
    std::array<Vec3, 4> c{base, base, base, base};
    const std::array<Vec3, 4> quiet{};
    EXPECT_FALSE(AdaptiveSampler::needs_refinement(c, quiet, 0.01f, 2.0f));
    c[2].y += 0.011f;
    EXPECT_TRUE(AdaptiveSampler::needs_refinement(c, quiet, 0.01f, 2.0f));
    c[2].y = base.y + 0.009f;
    EXPECT_FALSE(AdaptiveSampler::needs_refinement(c, quiet, 0.01f, 2.0f));
    // Encoded values clamp: anything brighter than white is white.
    EXPECT_EQ(AdaptiveSampler::contrast_value(Vec3(5.0f)), Vec3(1.0f));
    EXPECT_NEAR(AdaptiveSampler::contrast_value(Vec3(0.5f)).x, 0.7354f, 1e-3f);
}

TEST(Renderer, PointLightsTraceExactlyOneShadowRayPerShadingPoint) {
    Scene s = make_plane_only_scene(16, 12);
    Light a;
    a.position = Vec3(1, 4, 1);
    Light b;
    b.position = Vec3(-2, 3, 0);
    Light d;
    d.type = LightType::Directional;
    d.direction = glm::normalize(Vec3(0.2f, -1.0f, 0.1f));
    s.lights = {a, b, d};
    Mesh up;  // an upward-facing quad above the plane: shaded, and it shadows the plane
    up.positions = {DVec3(-0.5f, 1, -0.5f), DVec3(0.5f, 1, -0.5f), DVec3(0.5f, 1, 0.5f),
                    DVec3(-0.5f, 1, 0.5f)};
    up.triangles = {UVec3(0, 1, 2), UVec3(0, 2, 3)};
    s.meshes.push_back(up);
    for (const RenderSettings& settings : {RenderSettings{}, naive(4, 9)}) {
        const Render r = render(s, settings, 2, 12);
        EXPECT_GT(r.stats.shading_points, 0u);
        EXPECT_EQ(r.stats.shadow, r.stats.shading_points * 3);
        EXPECT_EQ(r.stats.secondary, 0u);
    }
    const ScenePlan plan = make_scene_plan(s, RenderSettings{});
    EXPECT_FALSE(plan.soft_shadows);
    EXPECT_FALSE(plan.secondary_rays);
    EXPECT_EQ(plan.max_depth, 0);
    EXPECT_EQ(plan.point_lights, 3);
}

TEST(Renderer, UnusedMirrorMaterialSpawnsNoSecondaryRays) {
    Scene s = make_plane_only_scene(8, 8);
    s.lights.push_back(Light{});
    s.lights.back().position = Vec3(0, 3, 0);
    EXPECT_FALSE(make_scene_plan(s, RenderSettings{}).secondary_rays);  // mirror defined, unused
    EXPECT_EQ(render(s, RenderSettings{}, 1, 8).stats.secondary, 0u);
    s.planes[0].material = 1;  // now the plane is a mirror
    const ScenePlan plan = make_scene_plan(s, RenderSettings{});
    EXPECT_TRUE(plan.secondary_rays);
    EXPECT_EQ(plan.max_depth, RenderSettings{}.max_depth);
    // Every shaded point of a mirror plane spawns one reflection (which escapes to the sky).
    const Render r = render(s, RenderSettings{}, 1, 8);
    EXPECT_EQ(r.stats.secondary, r.stats.shading_points);
}

TEST(Renderer, UnoccludedAreaLightCostsOneRayPerProbeAdaptiveAndNRaysNaive) {
    Scene s = make_plane_only_scene(12, 12);
    s.lights.push_back(make_rect_light(Vec3(-1, 3, -1), Vec3(2, 0, 0), Vec3(0, 0, 2)));
    RenderSettings adaptive;
    adaptive.shadow_samples = 16;
    const Render ra = render(s, adaptive, 2, 12);
    EXPECT_EQ(ra.stats.shadow, std::uint64_t(adaptive.shadow_probes) * ra.stats.shading_points);
    for (int probes : {4, 9}) {
        RenderSettings p = adaptive;
        p.shadow_probes = probes;
        const Render rp = render(s, p, 2, 12);
        EXPECT_EQ(rp.stats.shadow, std::uint64_t(probes) * rp.stats.shading_points);
    }
    const Render rn = render(s, naive(2, 16), 2, 12);
    EXPECT_EQ(rn.stats.shadow, 16 * rn.stats.shading_points);
    const ScenePlan plan = make_scene_plan(s, adaptive);
    EXPECT_TRUE(plan.soft_shadows);
    EXPECT_TRUE(plan.adaptive_shadows);
    EXPECT_EQ(plan.area_lights, 1);
}

TEST(Renderer, PenumbraIsSampledAndUmbraIsNot) {
    const Scene s = make_soft_shadow_scene();
    RenderSettings settings;
    settings.adaptive_aa = false;
    settings.aa_samples = 1;
    settings.shadow_samples = 16;
    const Render r = render(s, settings, 2, s.height);
    // Some points need the full 16 samples (penumbra), so more than 4 rays per point on
    // average, but far fewer than 16 per point: most points are fully lit or fully shadowed.
    const double per_point = double(r.stats.shadow) / double(r.stats.shading_points);
    EXPECT_GT(per_point, 4.0);
    EXPECT_LT(per_point, 8.0);
}

TEST(Renderer, AdaptiveAndNaiveConvergeToTheSameImage) {
    const Scene scene = make_soft_shadow_scene(48, 36);
    const Render reference = render(scene, naive(64, 64), 2, scene.height);
    const Render nv = render(scene, naive(9, 9), 2, scene.height);
    const Render ad = render(scene, RenderSettings{}, 2, scene.height);
    RenderSettings ad25;
    ad25.aa_samples = 25;
    ad25.shadow_samples = 25;
    const Render ad_hi = render(scene, ad25, 2, scene.height);
    const double e_naive = compare_linear(nv.image, reference.image).rmse;
    const double e_adaptive = compare_linear(ad.image, reference.image).rmse;
    const double e_adaptive_hi = compare_linear(ad_hi.image, reference.image).rmse;
    // Naive 9/9 is unbiased: its error is noise only. Adaptive adds the bias of corner
    // interpolation in unrefined pixels, bounded by the threshold; both must stay well under
    // the visible level, and more samples must not make adaptive worse.
    EXPECT_LT(e_naive, 0.02);
    EXPECT_LT(e_adaptive, 0.03);
    EXPECT_LT(e_adaptive_hi, e_adaptive * 1.05);
    EXPECT_LT(e_adaptive, 2.0 * e_naive);
    // And far fewer rays than naive.
    EXPECT_LT(double(ad.stats.total()), 0.7 * double(nv.stats.total()));
    RecordProperty("rmse_naive_9", std::to_string(e_naive));
    RecordProperty("rmse_adaptive_9", std::to_string(e_adaptive));
}

TEST(Renderer, HeatmapPaintsRefinedPixelsRed) {
    const Scene scene = make_soft_shadow_scene(24, 18);
    const RenderContext context(scene, RenderSettings{});
    TileRenderer renderer(context, 2);
    Film film(24, 18);
    film.add_tile(renderer.render(Tile{0, 0, 24, 18}));
    const Image heat = film.refinement_heatmap();
    int red = 0;
    for (std::size_t i = 0; i < heat.pixels.size(); ++i) {
        if (film.refined()[i]) {
            EXPECT_EQ(heat.pixels[i], Vec3(1, 0, 0));
            ++red;
        } else {
            EXPECT_EQ(heat.pixels[i], film.image().pixels[i]);
        }
    }
    EXPECT_GT(red, 0);
}

TEST(Renderer, ImageIsFiniteAndNonNegative) {
    const Render r = render(make_soft_shadow_scene(), RenderSettings{}, 2, 36);
    for (const Vec3& p : r.image.pixels) {
        ASSERT_TRUE(all_finite(p));
        ASSERT_GE(std::min(p.x, std::min(p.y, p.z)), 0.0f);
    }
}

// With only ambient light, a clear sphere of index 1 bends nothing and reflects nothing
// (Fresnel is 0 at matched indices), so it must be invisible.
TEST(Renderer, IndexMatchedGlassIsInvisible) {
    Scene without = make_soft_shadow_scene(40, 30);
    without.lights.clear();
    without.meshes.clear();
    without.spheres.clear();
    without.ambient = Vec3(0.7f);
    Scene with = without;
    with.materials.push_back(make_material("clear", Vec3(0.5f), 0.0f, 1.0f));
    with.materials.back().ior = 1.0f;
    with.spheres.push_back(Sphere{DVec3(0.0f, 1.0f, 0.0f), 0.9f, 2});
    const Render a = render(without, RenderSettings{}, 2, 30);
    const Render b = render(with, RenderSettings{}, 2, 30);
    EXPECT_GT(b.stats.secondary, 0u);
    EXPECT_LT(compare_linear(b.image, a.image).rmse, 1e-3);
}

// A glass sphere with total internal reflection and a deep mirror pair: finite, and bounded.
TEST(Renderer, GlassAndFacingMirrorsStayFiniteAndBounded) {
    Scene s = make_soft_shadow_scene(32, 24);
    s.materials.push_back(make_material("glass", Vec3(0.1f), 0.0f, 1.0f));
    s.materials.back().ior = 2.4f;
    s.materials.push_back(make_material("mirror", Vec3(0.0f), 1.0f));
    s.spheres[0].material = 2;
    s.planes.push_back(Plane{DVec3(0, 0, 3), Vec3(0, 0, 1), 3});
    s.planes.push_back(Plane{DVec3(0, 0, -8), Vec3(0, 0, 1), 3});
    RenderSettings deep;
    deep.max_depth = 64;
    const Render r = render(s, deep, 2, 24);
    for (const Vec3& p : r.image.pixels) ASSERT_TRUE(all_finite(p));
    // Perfect mirrors never lose weight, so the depth bound must stop each path at 64.
    EXPECT_LE(r.stats.secondary, 64u * 2u * r.stats.primary() * 4u);
    EXPECT_GT(r.stats.secondary, r.stats.primary());
}

TEST(CameraModel, CentreRayLooksAtTargetAndEdgesAreSymmetric) {
    Camera cam;
    cam.position = Vec3(1, 2, 3);
    cam.look_at = Vec3(1, 2, 10);
    cam.fov_deg = 90.0f;
    const CameraModel model(cam, 200, 100);
    const Ray centre = model.generate(100.0f, 50.0f);
    EXPECT_NEAR(centre.dir.z, 1.0f, 1e-6f);
    EXPECT_EQ(centre.origin, Vec3(cam.position));
    // 90 degrees vertical: the top edge's ray is at 45 degrees.
    const Ray top = model.generate(100.0f, 0.0f);
    EXPECT_NEAR(top.dir.y, std::sqrt(0.5f), 1e-5f);
    EXPECT_NEAR(top.dir.z, std::sqrt(0.5f), 1e-5f);
    const Ray left = model.generate(0.0f, 50.0f);
    const Ray right = model.generate(200.0f, 50.0f);
    EXPECT_NEAR(left.dir.x, -right.dir.x, 1e-6f);
    EXPECT_GT(right.dir.x, 0.0f);  // +x is to the right when looking along +z (left-handed)
    EXPECT_NEAR(glm::length(top.dir), 1.0f, 1e-6f);
}

TEST(LightSampling, SphereLightCornersLieOnTheFacingRim) {
    Light l;
    l.type = LightType::Sphere;
    l.position = Vec3(0, 5, 0);
    l.radius = 0.5f;
    const Vec3 p(1, 0, 2);
    const Vec3 centre(l.position);
    const Vec3 axis = glm::normalize(centre - p);
    for (const Vec3& c : light_corners(l, p)) {
        EXPECT_NEAR(glm::length(c - centre), 0.5f, 1e-5f);
        EXPECT_NEAR(glm::dot(c - centre, axis), 0.0f, 1e-5f);
    }
    for (float u : {0.0f, 0.3f, 0.999f}) {
        const Vec3 q = sample_light_point(l, p, Vec2(u, 1.0f - u));
        EXPECT_LE(glm::length(q - centre), 0.5f + 1e-5f);
        EXPECT_NEAR(glm::dot(q - centre, axis), 0.0f, 1e-5f);
    }
}

TEST(Random, DeterministicUniformAndKeyed) {
    const PathKey k{SampleDomain::PixelSample, 42, 3};
    EXPECT_EQ(random_float(7, k, 5), random_float(7, k, 5));
    EXPECT_NE(random_float(7, k, 5), random_float(7, k, 6));
    EXPECT_NE(random_float(7, k, 5), random_float(8, k, 5));
    const PathKey corner{SampleDomain::PixelCorner, 42, 3};
    EXPECT_NE(random_float(7, k, 5), random_float(7, corner, 5));
    double sum = 0.0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const float u = random_float(1, PathKey{SampleDomain::PixelSample, std::uint64_t(i), 0}, 0);
        ASSERT_GE(u, 0.0f);
        ASSERT_LT(u, 1.0f);
        sum += u;
    }
    EXPECT_NEAR(sum / n, 0.5, 0.005);
}

}  // namespace
}  // namespace fastrt
