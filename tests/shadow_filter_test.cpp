// Shadows and ambient occlusion through transparent surfaces (Tachyon's shadow filter): the
// fraction of light each crossing lets through, the filter-off mode, the adaptive shadow test
// under a uniform filter, and that scenes without transparency take the old path unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "common/codec/scene_codec.h"
#include "common/render/accel.h"
#include "common/render/integrator.h"
#include "common/render/scene_plan.h"
#include "common/render/shadow_transmittance.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "test_probe.h"
#include "test_render.h"
#include "test_scenes.h"

namespace fastrt {
namespace {

using testing::bit_identical;
using testing::make_material;
using testing::make_point_light;
using testing::Probe;
using testing::render;
using testing::Render;

// A grey diffuse floor plane (y = 0) under a point light at (0, 4, 0), no ambient light.
Scene lit_floor() {
    Scene s;
    s.width = 24;
    s.height = 18;
    s.ambient = Vec3(0.0f);
    s.background = Vec3(0.0f);
    s.materials = {make_material("floor", Vec3(0.5f))};
    s.planes.push_back(Plane{DVec3(0.0f), Vec3(0.0f, 1.0f, 0.0f), 0});
    s.lights.push_back(make_point_light(Vec3(0.0f, 4.0f, 0.0f)));
    return s;
}

std::uint32_t add_material(Scene& s, float transmit) {
    Material m = make_material("sheet", Vec3(0.3f));
    m.transmit = transmit;
    m.ior = 1.0f;
    s.materials.push_back(m);
    return static_cast<std::uint32_t>(s.materials.size() - 1);
}

// A horizontal square mesh at height y, half-size h, centred above the origin.
void add_sheet(Scene& s, float y, float h, std::uint32_t material) {
    Mesh m;
    m.positions = {DVec3(-h, y, -h), DVec3(h, y, -h), DVec3(h, y, h), DVec3(-h, y, h)};
    m.triangles = {UVec3(0, 1, 2), UVec3(0, 2, 3)};
    m.material = material;
    s.meshes.push_back(m);
}

TEST(ShadowFilter, SheetPassesItsTransmitToTheFloorBelow) {
    const float lit = Probe(lit_floor()).floor(0.0f).x;
    ASSERT_GT(lit, 0.0f);
    Scene s = lit_floor();
    add_sheet(s, 2.0f, 1.0f, add_material(s, 0.7f));
    Probe p(s);
    EXPECT_TRUE(p.plan().transparent_shadows);
    EXPECT_NE(p.plan().describe().find("transparent shadows"), std::string::npos);
    EXPECT_NEAR(p.floor(0.0f).x, 0.7f * lit, 1e-6f);
    EXPECT_EQ(p.stats.shadow, 2u);  // the sheet, then on to the light
    // Beside the sheet's shadow the floor is fully lit.
    EXPECT_FLOAT_EQ(p.floor(3.0f).x, Probe(lit_floor()).floor(3.0f).x);
}

TEST(ShadowFilter, EveryCrossingScalesTheLight) {
    Scene s = lit_floor();
    const std::uint32_t glass = add_material(s, 0.5f);
    s.spheres.push_back(Sphere{DVec3(0.0f, 2.0f, 0.0f), 0.5f, glass});  // entered and left
    add_sheet(s, 3.0f, 1.0f, glass);
    const float lit = Probe(lit_floor()).floor(0.0f).x;
    EXPECT_NEAR(Probe(s).floor(0.0f).x, 0.125f * lit, 1e-6f);
}

TEST(ShadowFilter, OpaqueSurfaceBehindATransparentOneStillBlocks) {
    Scene s = lit_floor();
    add_sheet(s, 2.0f, 1.0f, add_material(s, 0.7f));
    add_sheet(s, 3.0f, 1.0f, 0);
    EXPECT_EQ(Probe(s).floor(0.0f).x, 0.0f);
}

TEST(ShadowFilter, FilterOffLetsTransparentSurfacesCastNoShadow) {
    Scene s = lit_floor();
    s.shader_mode.shadow_filter = false;
    add_sheet(s, 2.0f, 1.0f, add_material(s, 0.3f));
    Probe p(s);
    EXPECT_TRUE(p.plan().transparent_shadows);
    EXPECT_FALSE(p.plan().shadow_filter);
    EXPECT_EQ(p.floor(0.0f).x, Probe(lit_floor()).floor(0.0f).x);
    add_sheet(s, 3.0f, 1.0f, 0);  // an opaque one still blocks
    EXPECT_EQ(Probe(s).floor(0.0f).x, 0.0f);
}

TEST(ShadowFilter, NearlyOpaqueMaterialsCastFullShadowsAsTachyons) {
    Scene s = lit_floor();
    add_sheet(s, 2.0f, 1.0f, add_material(s, 0.5f * kShadowCastingTransmit));
    Probe p(s);
    EXPECT_FALSE(p.plan().transparent_shadows);
    EXPECT_EQ(p.floor(0.0f).x, 0.0f);
}

// A scene without a transparent material takes Accel::occluded: one ray per light, and the
// image is the same whatever unused transparent materials the scene lists.
TEST(ShadowFilter, OpaqueScenesTakeTheOcclusionPathUnchanged) {
    Scene opaque = testing::make_soft_shadow_scene(24, 18);
    Scene listed = opaque;
    add_material(listed, 0.7f);  // defined, used by nothing
    EXPECT_FALSE(make_scene_plan(listed, RenderSettings{}).transparent_shadows);
    const Render a = render(opaque, RenderSettings{}, 2, 5);
    const Render b = render(listed, RenderSettings{}, 2, 5);
    EXPECT_TRUE(bit_identical(a.image, b.image));
    EXPECT_EQ(a.stats.shadow, b.stats.shadow);

    Scene hard = lit_floor();
    add_sheet(hard, 2.0f, 1.0f, 0);
    Probe p(hard);
    EXPECT_EQ(p.floor(0.0f).x, 0.0f);
    EXPECT_EQ(p.floor(3.0f).x, Probe(lit_floor()).floor(3.0f).x);
    EXPECT_EQ(p.stats.shadow, 2u);  // one occlusion ray per shading point
}

// A scene whose transparent surfaces lie nowhere near a shadow ray renders as if opaque.
TEST(ShadowFilter, TransparentSurfacesOutOfTheWayChangeNoPixel) {
    Scene base = testing::make_soft_shadow_scene(24, 18);
    Scene with = base;
    Scene opaque_twin = base;
    const std::uint32_t glass = add_material(with, 0.6f);
    add_material(opaque_twin, 0.0f);
    // Far behind the camera and away from every light: never on a shadow or camera ray.
    with.spheres.push_back(Sphere{DVec3(0.0f, -500.0f, -500.0f), 1.0f, glass});
    opaque_twin.spheres.push_back(Sphere{DVec3(0.0f, -500.0f, -500.0f), 1.0f, glass});
    RenderSettings naive;
    naive.adaptive_aa = naive.adaptive_shadows = false;
    const Render a = render(with, naive, 2, 6);
    const Render b = render(opaque_twin, naive, 2, 6);
    EXPECT_TRUE(make_scene_plan(with, naive).transparent_shadows);
    EXPECT_FALSE(make_scene_plan(opaque_twin, naive).transparent_shadows);
    EXPECT_TRUE(bit_identical(a.image, b.image));
    EXPECT_GE(a.stats.shadow, b.stats.shadow);
}

// A sphere light fully covered by one transparent sheet: the adaptive test's probes all see
// the same fraction, so it lights the point with that fraction and traces no samples; naive
// sampling agrees on the value.
TEST(ShadowFilter, AdaptiveShadowsUnderAUniformFilterTakeNoSamples) {
    Scene s = lit_floor();
    s.lights[0].type = LightType::Sphere;
    s.lights[0].radius = 0.5f;
    add_sheet(s, 2.0f, 3.0f, add_material(s, 0.6f));
    RenderSettings adaptive;
    adaptive.shadow_samples = 64;
    RenderSettings naive = adaptive;
    naive.adaptive_shadows = false;
    Scene open = s;
    open.meshes.clear();
    Probe a(s, adaptive);
    Probe n(s, naive);
    const float lit = Probe(open, naive).floor(0.3f).x;
    const float fa = a.floor(0.3f).x;
    const float fn = n.floor(0.3f).x;
    EXPECT_NEAR(fa, 0.6f * lit, 0.01f * lit);
    EXPECT_NEAR(fn, 0.6f * lit, 0.01f * lit);
    EXPECT_EQ(a.stats.shadow, 2u * static_cast<unsigned>(adaptive.shadow_probes));
    EXPECT_EQ(n.stats.shadow, 2u * 64u);
}

// Half the sphere light behind an opaque wall, all of it behind a transparent sheet: the
// probes disagree, samples are traced, and the light is about 0.6 x half.
TEST(ShadowFilter, MixedProbesSampleWithTheFilterApplied) {
    Scene s = lit_floor();
    s.lights[0].type = LightType::Sphere;
    s.lights[0].radius = 0.5f;
    add_sheet(s, 2.0f, 3.0f, add_material(s, 0.6f));
    Mesh wall;  // opaque, at y = 3 over x < 0: hides the light's half x < 0 from the origin
    wall.positions = {DVec3(-3.0f, 3.0f, -3.0f), DVec3(0.0f, 3.0f, -3.0f), DVec3(0.0f, 3.0f, 3.0f),
                      DVec3(-3.0f, 3.0f, 3.0f)};
    wall.triangles = {UVec3(0, 1, 2), UVec3(0, 2, 3)};
    s.meshes.push_back(wall);
    RenderSettings adaptive;
    adaptive.shadow_samples = 64;
    Scene open = s;
    open.meshes.clear();
    Probe a(s, adaptive);
    const float lit = Probe(open, adaptive).floor(0.0f).x;
    const float f = a.floor(0.0f).x;
    EXPECT_GT(a.stats.shadow, 2u * static_cast<unsigned>(adaptive.shadow_probes));
    EXPECT_GT(f, 0.2f * lit);
    EXPECT_LT(f, 0.4f * lit);
}

TEST(ShadowFilter, AmbientOcclusionUnderATransparentCeilingCountsItsTransmit) {
    Scene s = lit_floor();
    s.lights.clear();
    s.ambient_occlusion.samples = 16;
    s.ambient_occlusion.color = Vec3(1.0f);
    const std::uint32_t glass = add_material(s, 0.4f);
    s.planes.push_back(Plane{DVec3(0.0f, 1.0f, 0.0f), Vec3(0.0f, -1.0f, 0.0f), glass});
    Probe p(s);
    // Every AO ray crosses the ceiling once: 0.5 (diffuse) x 0.4.
    EXPECT_NEAR(p.floor(0.0f).x, 0.5f * 0.4f, 1e-6f);
    EXPECT_EQ(p.stats.ambient_occlusion, 32u);
}

TEST(ShadowFilter, ImageIsBitIdenticalForAnyThreadsAndTiles) {
    Scene s = testing::make_soft_shadow_scene(32, 24);
    const std::uint32_t glass = add_material(s, 0.5f);
    s.spheres.push_back(Sphere{DVec3(0.3f, 1.2f, 0.2f), 0.4f, glass});
    s.ambient_occlusion.samples = 4;
    ASSERT_TRUE(make_scene_plan(s, RenderSettings{}).transparent_shadows);
    const Render ref = render(s, RenderSettings{}, 1, s.height);
    for (int threads : {2, 3}) {
        const Render r = render(s, RenderSettings{}, threads, 7);
        EXPECT_TRUE(bit_identical(ref.image, r.image)) << threads;
    }
}

TEST(ShadowFilter, LongStacksOfGlassEndTheWalk) {
    Scene s = lit_floor();
    const std::uint32_t clear = add_material(s, 0.999f);
    for (int k = 0; k < 400; ++k) add_sheet(s, 0.6f + 0.008f * k, 1.0f, clear);
    Probe p(s);
    const float f = p.floor(0.0f).x;
    EXPECT_GE(f, 0.0f);
    EXPECT_LT(f, Probe(lit_floor()).floor(0.0f).x);
    EXPECT_LE(p.stats.shadow, 256u);
}

// ---- the mode's sources and the wire ----

TEST(ShadowFilter, TachyonShaderModeWordsSetTheMode) {
    const std::string head = "BEGIN_SCENE\nRESOLUTION 20 10\n";
    auto mode = [&](const std::string& words) {
        return parse_scene_tachyon(
                   head + "SHADER_MODE FULL " + words + " END_SHADER_MODE\nEND_SCENE\n", "t.dat",
                   "", SceneLoadOptions{})
            .shader_mode.shadow_filter;
    };
    EXPECT_TRUE(parse_scene_tachyon(head + "END_SCENE\n", "t.dat", "", SceneLoadOptions{})
                    .shader_mode.shadow_filter);
    EXPECT_TRUE(mode("SHADOW_FILTER_ON"));
    EXPECT_FALSE(mode("SHADOW_FILTER_OFF"));
    EXPECT_TRUE(mode("SHADOW_FILTER_OFF TRANS_VMD SHADOW_FILTER_ON"));
}

TEST(ShadowFilter, JsonShaderModeBlockSetsTheMode) {
    EXPECT_TRUE(parse_scene_json("{}", "s.json", "").shader_mode.shadow_filter);
    EXPECT_FALSE(parse_scene_json(R"({"shader_mode": {"shadow_filter": false}})", "s.json", "")
                     .shader_mode.shadow_filter);
    EXPECT_TRUE(parse_scene_json(R"({"shader_mode": {}})", "s.json", "").shader_mode.shadow_filter);
}

TEST(ShadowFilter, ModeTravelsToWorkers) {
    Scene s = lit_floor();
    s.shader_mode.shadow_filter = false;
    EXPECT_FALSE(decode_scene(encode_scene(s)).shader_mode.shadow_filter);
    s.shader_mode.shadow_filter = true;
    EXPECT_TRUE(decode_scene(encode_scene(s)).shader_mode.shadow_filter);
}

}  // namespace
}  // namespace fastrt
