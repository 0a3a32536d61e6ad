// Fully lit points of an area light (the adaptive shadow test's all-probes-visible case): the
// light's response averaged over a grid of fixed points (lit_grid), the strata's centres away
// from the light and finer close to it. The strata centres alone printed the grid as bright
// spots onto a ceiling 5 cm over a lamp (issue 20).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/render/light_sampling.h"
#include "common/render/stratified.h"
#include "test_render.h"
#include "test_scenes.h"

namespace fastrt {
namespace {

using testing::make_empty_scene;
using testing::make_material;
using testing::make_rect_light;
using testing::render;

TEST(LitAreaLight, GridIsTheStrataAwayFromTheLightAndFinerCloseToIt) {
    // 1 m x 0.6 m, 2.75 m up, facing down.
    const Light lamp =
        make_rect_light(Vec3(-0.5f, 2.75f, -0.3f), Vec3(1.0f, 0.0f, 0.0f), Vec3(0.0f, 0.0f, 0.6f));
    for (int samples : {9, 8, 25}) {
        const int rows = stratified_rows(samples);
        const LitGrid far = lit_grid(lamp, Vec3(0.3f, 0.0f, 0.1f), samples);
        EXPECT_EQ(far.cols, samples / rows) << samples;
        EXPECT_EQ(far.rows, rows) << samples;
        EXPECT_FALSE(far.shifted);
    }
    // 5 cm over its middle: cells of at most 5 cm, 20 x 12 of them (or one more where the
    // float distance rounds below 5 cm).
    const LitGrid close = lit_grid(lamp, Vec3(0.0f, 2.8f, 0.0f), 9);
    EXPECT_GE(close.cols, 20);
    EXPECT_LE(close.cols, 21);
    EXPECT_GE(close.rows, 12);
    EXPECT_LE(close.rows, 13);
    EXPECT_FALSE(close.shifted);
    // Beside it in its plane, 10 cm off the edge: the distance is to the nearest edge.
    const LitGrid beside = lit_grid(lamp, Vec3(0.6f, 2.75f, 0.0f), 9);
    EXPECT_GE(beside.cols, 10);
    EXPECT_LE(beside.cols, 11);
    EXPECT_GE(beside.rows, 6);
    EXPECT_LE(beside.rows, 7);
    // On the light: the cap, shifted per shading point.
    for (Vec3 p : {Vec3(0.1f, 2.75f, 0.1f), Vec3(0.1f, 2.7501f, 0.1f)}) {
        const LitGrid touching = lit_grid(lamp, p, 9);
        EXPECT_EQ(touching.cols, kMaxLitGridSide);
        EXPECT_EQ(touching.rows, kMaxLitGridSide);
        EXPECT_TRUE(touching.shifted);
    }
    // A sphere light's points lie on the disk through its centre: from outside the sphere the
    // strata are fine enough already.
    Light ball;
    ball.type = LightType::Sphere;
    ball.position = DVec3(0.0, 3.0, 0.0);
    ball.radius = 0.5f;
    const LitGrid near_ball = lit_grid(ball, Vec3(0.0f, 2.45f, 0.0f), 9);
    EXPECT_EQ(near_ball.cols, 3);
    EXPECT_EQ(near_ball.rows, 3);
}

// Looking up at a grey ceiling (y = 2.8) with a 1 m x 0.6 m lamp 5 cm under it, shining both
// ways (the default), nothing else: every point is fully lit, so the adaptive renderer shades
// the whole image through the lit case.
Scene ceiling_over_lamp(int size) {
    Scene s = make_empty_scene(size, size, Vec3(0.0f, 0.8f, 0.0f), Vec3(0.0f, 2.8f, 0.0f), 40.0f);
    s.camera.up = Vec3(0.0f, 0.0f, 1.0f);
    s.background = Vec3(0.0f);
    s.materials = {make_material("ceiling", Vec3(0.8f))};
    s.materials[0].ambient = Vec3(0.0f);
    s.planes.push_back(Plane{DVec3(0.0, 2.8, 0.0), Vec3(0.0f, -1.0f, 0.0f), 0});
    Light lamp =
        make_rect_light(Vec3(-0.5f, 2.75f, -0.3f), Vec3(1.0f, 0.0f, 0.0f), Vec3(0.0f, 0.0f, 0.6f));
    s.lights.push_back(lamp);
    return s;
}

// The largest mean over any k x k window of a - b, in absolute value: noise averages out over
// the window, a spot of that size or more does not.
float largest_blurred_difference(const Image& a, const Image& b, int k) {
    float largest = 0.0f;
    for (int y = 0; y + k <= a.height; ++y) {
        for (int x = 0; x + k <= a.width; ++x) {
            float sum = 0.0f;
            for (int j = 0; j < k; ++j) {
                for (int i = 0; i < k; ++i) sum += a.at(x + i, y + j).x - b.at(x + i, y + j).x;
            }
            largest = std::max(largest, std::fabs(sum) / static_cast<float>(k * k));
        }
    }
    return largest;
}

float largest_value(const Image& a) {
    float largest = 0.0f;
    for (const Vec3& p : a.pixels) largest = std::max(largest, p.x);
    return largest;
}

// The default adaptive settings against a naive render of 2 x 128 light samples a pixel. The
// spots of the strata centres are 3 x 3 blobs about 10 cm across over a lamp 1 m wide (a blob
// is 4 pixels of 2.3 cm); a 4 x 4 window keeps them and averages the noise. Measured
// (2026-12-17), the largest window mean as a fraction of the peak: 19% with the 3 x 3 strata
// centres (the code before lit_grid), 3.7% with them shifted by a random offset per shading
// point (noise, and 6x the refined pixels in scenes/room.json), 0.66% with lit_grid, most of
// it the reference's own noise.
TEST(LitAreaLight, CeilingOverALampShowsNoSpots) {
    const Scene scene = ceiling_over_lamp(64);
    RenderSettings reference_settings;
    reference_settings.adaptive_aa = false;
    reference_settings.adaptive_shadows = false;
    reference_settings.aa_samples = 2;
    reference_settings.shadow_samples = 128;
    const Image reference = render(scene, reference_settings, 2, 16).image;
    const Image adaptive = render(scene, RenderSettings{}, 2, 16).image;
    const float peak = largest_value(reference);
    ASSERT_GT(peak, 0.1f);
    const float blurred = largest_blurred_difference(adaptive, reference, 4);
    EXPECT_LT(blurred, 0.02f * peak)
        << "largest 4x4 mean difference " << blurred << " of peak " << peak;
}

}  // namespace
}  // namespace fastrt
