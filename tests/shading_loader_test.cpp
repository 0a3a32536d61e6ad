// The JSON keys of the Tachyon shading features: fog, background_gradient,
// ambient_occlusion, light attenuation and spot, and sampling.hard_shadows.
#include <gtest/gtest.h>

#include <string>

#include "common/codec/scene_codec.h"
#include "common/render/scene_plan.h"
#include "common/scene/scene_loader.h"
#include "scene_errors.h"

namespace fastrt {
namespace {

using testing::parse;
using testing::parse_error;

TEST(ShadingLoader, DefaultsLeaveEveryFeatureOff) {
    const Scene s = parse("{}");
    EXPECT_EQ(s.fog.mode, FogMode::None);
    EXPECT_EQ(s.background_gradient.mode, BackgroundMode::Solid);
    EXPECT_FALSE(s.ambient_occlusion.enabled());
    EXPECT_FALSE(s.settings.hard_shadows);
    const ScenePlan plan = make_scene_plan(s, s.settings);
    EXPECT_FALSE(plan.fog);
    EXPECT_FALSE(plan.ambient_occlusion);
}

TEST(ShadingLoader, ReadsSceneLevelBlocks) {
    const Scene s = parse(R"({
      "fog": {"mode": "exp2", "planar": true, "start": 1, "end": 30, "density": 0.25,
              "color": [0.5, 0.6, 0.7]},
      "background_gradient": {"mode": "sky_plane", "up": [0, 0, 2], "top_value": 3,
                              "bottom_value": -1, "top_color": [1, 0, 0],
                              "bottom_color": [0, 0, 1]},
      "ambient_occlusion": {"samples": 12, "color": 0.8, "rescale_direct": 0.6,
                            "max_distance": 5},
      "sampling": {"hard_shadows": true}
    })");
    EXPECT_EQ(s.fog.mode, FogMode::Exp2);
    EXPECT_TRUE(s.fog.planar);
    EXPECT_EQ(s.fog.start, 1.0f);
    EXPECT_EQ(s.fog.end, 30.0f);
    EXPECT_EQ(s.fog.density, 0.25f);
    EXPECT_EQ(s.fog.color, Vec3(0.5f, 0.6f, 0.7f));
    EXPECT_EQ(s.background_gradient.mode, BackgroundMode::SkyOrthoPlane);
    EXPECT_EQ(s.background_gradient.up, Vec3(0.0f, 0.0f, 1.0f));  // normalised
    EXPECT_EQ(s.background_gradient.top_value, 3.0f);
    EXPECT_EQ(s.background_gradient.bottom_value, -1.0f);
    EXPECT_EQ(s.background_gradient.top_color, Vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(s.ambient_occlusion.samples, 12);
    EXPECT_EQ(s.ambient_occlusion.color, Vec3(0.8f));
    EXPECT_EQ(s.ambient_occlusion.rescale_direct, 0.6f);
    EXPECT_EQ(s.ambient_occlusion.max_distance, 5.0f);
    EXPECT_TRUE(s.settings.hard_shadows);
    const ScenePlan plan = make_scene_plan(s, s.settings);
    EXPECT_TRUE(plan.fog);
    EXPECT_TRUE(plan.ambient_occlusion);
    EXPECT_EQ(plan.ao_samples, 12);
    EXPECT_NE(plan.describe().find("ambient occlusion: 12 rays"), std::string::npos);
    EXPECT_NE(plan.describe().find("fog"), std::string::npos);
    EXPECT_NE(plan.describe().find("sky-plane"), std::string::npos);
}

TEST(ShadingLoader, ReadsAttenuationAndSpot) {
    const Scene s = parse(R"({"lights": [
      {"type": "point", "position": [0, 4, 0], "attenuation": [1, 0.1, 0.01]},
      {"type": "sphere", "center": [0, 4, 0], "radius": 0.5, "direction": [0, -3, 0],
       "spot": {"falloff_start": 15, "falloff_end": 30}},
      {"type": "point", "position": [0, 4, 0], "direction": [1, 0, 0],
       "spot": {"falloff_end": 20}},
      {"type": "rect", "corner": [0, 4, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1],
       "attenuation": [0, 0, 1]}
    ]})");
    ASSERT_EQ(s.lights.size(), 4u);
    EXPECT_EQ(s.lights[0].attenuation, Vec3(1.0f, 0.1f, 0.01f));
    EXPECT_FALSE(s.lights[0].is_spot());
    EXPECT_TRUE(s.lights[1].is_spot());
    EXPECT_EQ(s.lights[1].direction, Vec3(0.0f, -1.0f, 0.0f));
    EXPECT_EQ(s.lights[1].spot_falloff_start_deg, 15.0f);
    EXPECT_EQ(s.lights[1].spot_falloff_end_deg, 30.0f);
    EXPECT_EQ(s.lights[2].spot_falloff_start_deg, 20.0f);  // start defaults to end: hard edge
    EXPECT_EQ(s.lights[3].attenuation, Vec3(0.0f, 0.0f, 1.0f));
    const ScenePlan plan = make_scene_plan(s, s.settings);
    EXPECT_EQ(plan.spot_lights, 2);
    EXPECT_EQ(plan.attenuated_lights, 2);
}

TEST(ShadingLoader, ErrorsCarryThePath) {
    EXPECT_EQ(parse_error(R"({"fog": {"mode": "linear", "start": 3, "end": 3}})"),
              "scene.json: fog.end: linear fog needs end > start (3), got 3");
    EXPECT_EQ(parse_error(R"({"fog": {"density": 1}})"),
              "scene.json: fog: missing required field \"mode\"");
    EXPECT_EQ(parse_error(R"({"fog": {"mode": "exp", "densty": 1}})"),
              "scene.json: fog.densty: unknown key; did you mean \"density\"?");
    EXPECT_EQ(parse_error(R"({"background_gradient": {"mode": "sky_sphere", "up": [0, 0, 0]}})"),
              "scene.json: background_gradient.up: must be non-zero, got [0, 0, 0]");
    EXPECT_EQ(parse_error(R"({"ambient_occlusion": {"samples": 4, "max_distance": 0}})"),
              "scene.json: ambient_occlusion.max_distance: must be > 0, got 0");
    EXPECT_EQ(parse_error(R"({"lights": [{"type": "point", "position": [0, 1, 0],
                                       "attenuation": [1, -1, 0]}]})"),
              "scene.json: lights[0].attenuation[1]: must be >= 0, got -1");
    EXPECT_EQ(parse_error(R"({"lights": [{"type": "directional", "direction": [0, -1, 0],
                                       "attenuation": [1, 0, 0]}]})"),
              "scene.json: lights[0].attenuation: unknown key (expected one of: type, direction, "
              "color, intensity)");
    EXPECT_EQ(parse_error(R"({"lights": [{"type": "point", "position": [0, 1, 0],
                                       "direction": [0, -1, 0],
                                       "spot": {"falloff_end": 200}}]})"),
              "scene.json: lights[0].spot.falloff_end: must be in [0, 180], got 200");
}

TEST(ShadingLoader, HardShadowsChangeTheCheckpointFingerprint) {
    const Scene s = parse(R"({"lights": [{"type": "sphere", "center": [0, 4, 0], "radius": 1}]})");
    RenderSettings hard = s.settings;
    hard.hard_shadows = true;
    EXPECT_NE(render_fingerprint(s, s.settings, "b"), render_fingerprint(s, hard, "b"));
}

}  // namespace
}  // namespace fastrt
