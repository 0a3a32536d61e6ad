// Tachyon's shader quality levels, transparency models, TRANS_MAX_SURFACES and outline shading
// (docs/tachyon-shading.md, "Quality levels, transparency, outline"): the plan's stages, ray
// counts, and the radiance the formulas predict for rays whose hits are known; and how the
// JSON and Tachyon readers fill scene.shader_mode and the material fields.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "common/codec/scene_codec.h"
#include "common/render/accel.h"
#include "common/render/integrator.h"
#include "common/render/scene_plan.h"
#include "common/render/shading_modes.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "expect_vec.h"
#include "scene_errors.h"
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

// A diffuse floor y = 0 lit from straight above by a point light at height 2, under a sphere
// that shadows the point (0, 0, 0); no ambient light.
Scene shadowed_floor(ShadingQuality quality) {
    Scene s;
    s.width = 16;
    s.height = 12;
    s.ambient = Vec3(0.0f);
    s.background = Vec3(0.2f, 0.3f, 0.4f);
    s.materials = {make_material("default", Vec3(0.5f))};
    s.materials[0].flat_color = Vec3(0.1f, 0.6f, 0.9f);
    s.planes.push_back(Plane{DVec3(0.0f), Vec3(0.0f, 1.0f, 0.0f), 0});
    s.spheres.push_back(Sphere{DVec3(0.0f, 1.0f, 0.0f), 0.3f, 0});
    s.lights.push_back(make_point_light(Vec3(0.0f, 2.0f, 0.0f)));
    s.shader_mode.quality = quality;
    return s;
}

Vec3 shadowed_point(Probe& p) {
    return p.trace(Vec3(0.0f, 0.5f, -3.0f), Vec3(0.0f));
}

TEST(ShaderMode, MediumLightsAsIfNothingBlockedAndTracesNoShadowRay) {
    Probe full(shadowed_floor(ShadingQuality::Full));
    EXPECT_EQ(shadowed_point(full), Vec3(0.0f));
    EXPECT_GT(full.stats.shadow, 0u);

    Probe medium(shadowed_floor(ShadingQuality::Medium));
    EXPECT_FALSE(medium.plan().shadow_rays);
    // 0.5 * cos 0 / d^0: the light straight above at full strength.
    expect_vec(shadowed_point(medium), Vec3(0.5f), 1e-6f);
    EXPECT_EQ(medium.stats.shadow, 0u);
    EXPECT_NE(medium.plan().describe().find("shading quality: medium"), std::string::npos);
}

TEST(ShaderMode, MediumRenderCountsNoShadowOrAoRays) {
    Scene s = testing::make_soft_shadow_scene(24, 18);
    s.lights.push_back(make_point_light(Vec3(2.0f, 3.0f, -2.0f)));
    s.ambient_occlusion.samples = 4;
    const Render full = render(s, RenderSettings{}, 2, 5);
    EXPECT_GT(full.stats.shadow, 0u);
    EXPECT_GT(full.stats.ambient_occlusion, 0u);
    s.shader_mode.quality = ShadingQuality::Medium;
    const ScenePlan plan = make_scene_plan(s, RenderSettings{});
    EXPECT_FALSE(plan.ambient_occlusion);
    const Render medium = render(s, RenderSettings{}, 2, 5);
    EXPECT_EQ(medium.stats.shadow, 0u);
    EXPECT_EQ(medium.stats.ambient_occlusion, 0u);
    EXPECT_GT(medium.stats.primary(), 0u);
}

TEST(ShaderMode, LowShowsTheFlatColourAndTracesNothingElse) {
    Scene s = shadowed_floor(ShadingQuality::Low);
    s.materials[0].reflect = 0.5f;
    s.fog.mode = FogMode::Linear;
    s.fog.end = 2.0f;
    Probe p(s);
    EXPECT_FALSE(p.plan().secondary_rays);
    EXPECT_FALSE(p.plan().fog);
    EXPECT_EQ(shadowed_point(p), Vec3(0.1f, 0.6f, 0.9f));
    EXPECT_EQ(p.trace(Vec3(0.0f, 0.5f, -3.0f), Vec3(0.0f, 5.0f, 0.0f)), s.background);
    EXPECT_EQ(p.stats.total(), 0u);
}

TEST(ShaderMode, LowestIsWhiteOnHitsAndBlackOnMisses) {
    Probe p(shadowed_floor(ShadingQuality::Lowest));
    EXPECT_EQ(shadowed_point(p), Vec3(1.0f));
    EXPECT_EQ(p.trace(Vec3(0.0f, 0.5f, -3.0f), Vec3(0.0f, 5.0f, 0.0f)), Vec3(0.0f));
}

// A transparent, ambient-only pane z = 0 (facing the ray) in front of the background.
Scene pane(TransparencyModel model, float transmit) {
    Scene s;
    s.width = 8;
    s.height = 8;
    s.ambient = Vec3(1.0f);
    s.background = Vec3(0.0f, 0.0f, 1.0f);
    s.materials = {make_material("default", Vec3(0.0f), 0.0f, transmit)};
    s.materials[0].ambient = Vec3(0.8f, 0.0f, 0.0f);
    s.materials[0].ior = 1.0f;
    s.planes.push_back(Plane{DVec3(0.0f), Vec3(0.0f, 0.0f, -1.0f), 0});
    s.shader_mode.transparency = model;
    return s;
}

Vec3 through_pane(Probe& p) {
    return p.trace(Vec3(0.0f, 0.0f, -2.0f), Vec3(0.0f));
}

TEST(ShaderMode, VmdScalesTheSurfaceColourByOpacityOrigDoesNot) {
    Probe vmd(pane(TransparencyModel::Vmd, 0.25f));
    expect_vec(through_pane(vmd), Vec3(0.75f * 0.8f, 0.0f, 0.25f), 1e-6f);
    Probe orig(pane(TransparencyModel::Orig, 0.25f));
    expect_vec(through_pane(orig), Vec3(0.8f, 0.0f, 0.25f), 1e-6f);
    // Fully clear: VMD shows only what is behind, ORIG still adds the whole surface colour.
    Probe clear(pane(TransparencyModel::Orig, 1.0f));
    expect_vec(through_pane(clear), Vec3(0.8f, 0.0f, 1.0f), 1e-6f);
}

TEST(ShaderMode, Raster3dOpacityIsClearFaceOnAndOpaqueAtTheRim) {
    EXPECT_FLOAT_EQ(raster3d_opacity(0.04f, 0.0f), 1.0f);
    EXPECT_FLOAT_EQ(raster3d_opacity(1.0f, 0.7f), 1.0f);
    EXPECT_LT(raster3d_opacity(0.04f, 1.0f), 1e-4f);
    EXPECT_FLOAT_EQ(raster3d_opacity(0.04f, -0.5f), raster3d_opacity(0.04f, 0.5f));

    Scene s = pane(TransparencyModel::Vmd, 0.96f);
    s.materials[0].raster3d = true;
    Probe p(s);
    EXPECT_TRUE(p.plan().raster3d);
    const float a = raster3d_opacity(0.04f, 1.0f);
    expect_vec(through_pane(p), Vec3(a * 0.8f, 0.0f, 1.0f - a), 1e-6f);
}

TEST(ShaderMode, PastTheMaximumTransparentSurfacesPassStraightThrough) {
    // Three panes at z = 0, 1, 2: ORIG, each adds its own colour and passes half on.
    Scene s = pane(TransparencyModel::Orig, 0.5f);
    s.planes.push_back(Plane{DVec3(0.0f, 0.0f, 1.0f), Vec3(0.0f, 0.0f, -1.0f), 0});
    s.planes.push_back(Plane{DVec3(0.0f, 0.0f, 2.0f), Vec3(0.0f, 0.0f, -1.0f), 0});
    const Vec3 local(0.8f, 0.0f, 0.0f);
    const Vec3 bg = s.background;
    {
        Probe p(s);
        expect_vec(through_pane(p), local + 0.5f * (local + 0.5f * (local + 0.5f * bg)), 1e-5f);
    }
    s.shader_mode.max_transparent_surfaces = 1;
    {
        Probe p(s);
        expect_vec(through_pane(p), local + 0.5f * bg, 1e-5f);
        EXPECT_NE(p.plan().describe().find("at most 1 transparent surface"), std::string::npos);
    }
    s.shader_mode.max_transparent_surfaces = 0;
    Probe none(s);
    expect_vec(through_pane(none), bg, 1e-6f);
}

// A sphere lit from the eye; the outline acts on the diffuse light only.
Scene lit_sphere(float outline, float width) {
    Scene s;
    s.width = 24;
    s.height = 24;
    s.camera.position = Vec3(0.0f, 0.0f, -5.0f);
    s.camera.look_at = Vec3(0.0f);
    s.camera.fov_deg = 30.0f;
    s.ambient = Vec3(1.0f);
    s.materials = {make_material("default", Vec3(0.6f))};
    s.materials[0].ambient = Vec3(0.1f);
    s.materials[0].specular = Vec3(0.3f);
    s.materials[0].outline = outline;
    s.materials[0].outline_width = width;
    s.spheres.push_back(Sphere{DVec3(0.0f), 1.0f, 0});
    s.lights.push_back(make_point_light(Vec3(0.0f, 0.0f, -5.0f)));
    return s;
}

TEST(ShaderMode, OutlineZeroIsBitIdenticalToNoOutline) {
    const Render plain = render(lit_sphere(0.0f, 0.0f), RenderSettings{}, 2, 7);
    const Scene zero = lit_sphere(0.0f, 0.6f);
    EXPECT_FALSE(make_scene_plan(zero, RenderSettings{}).outline);
    EXPECT_TRUE(bit_identical(plain.image, render(zero, RenderSettings{}, 2, 7).image));
    const Render edgy = render(lit_sphere(0.7f, 0.9f), RenderSettings{}, 2, 7);
    EXPECT_FALSE(bit_identical(plain.image, edgy.image));
}

TEST(ShaderMode, OutlineScalesDiffuseLightNotAmbientOrHighlight) {
    Probe plain(lit_sphere(0.0f, 0.0f));
    Probe edgy(lit_sphere(0.7f, 0.5f));
    EXPECT_TRUE(edgy.plan().outline);
    // Face-on the factor is 1.
    const Vec3 eye(0.0f, 0.0f, -5.0f);
    expect_vec(edgy.trace(eye, Vec3(0.0f, 0.0f, -1.0f)), plain.trace(eye, Vec3(0.0f, 0.0f, -1.0f)),
               1e-6f);
    // Off-centre: only the diffuse part (plain minus ambient minus highlight) is scaled.
    const Vec3 target(0.0f, 0.9f, -std::sqrt(1.0f - 0.81f));
    const Vec3 dir = glm::normalize(target - eye);
    const Vec3 n = glm::normalize(target);
    const float cos_v = glm::dot(n, dir);
    const float cos_l = glm::dot(n, -dir);  // the light is at the eye
    const Vec3 highlight = Vec3(0.3f) * std::pow(cos_l, 50.0f);
    const Vec3 diffuse = Vec3(0.6f) * cos_l;
    expect_vec(plain.trace(eye, target), Vec3(0.1f) + diffuse + highlight, 1e-5f);
    const float f = outline_factor(0.7f, 0.5f, cos_v);
    EXPECT_LT(f, 0.9f);
    expect_vec(edgy.trace(eye, target), Vec3(0.1f) + f * diffuse + highlight, 1e-5f);
}

TEST(ShaderMode, OutlineFactorRunsFromOneFaceOnToOneMinusOutlineAtTheRim) {
    EXPECT_FLOAT_EQ(outline_factor(0.62f, 0.93f, 1.0f), 1.0f);
    EXPECT_FLOAT_EQ(outline_factor(0.62f, 0.93f, 0.0f), 1.0f - 0.62f);
    EXPECT_FLOAT_EQ(outline_factor(4.0f, 0.9f, 0.0f), -3.0f);
    // A wider outline darkens more of the surface.
    EXPECT_LT(outline_factor(0.6f, 0.9f, 0.7f), outline_factor(0.6f, 0.5f, 0.7f));
}

TEST(ShaderMode, JsonDefaultsKeepTodaysModel) {
    const Scene s = testing::parse(R"({"materials": {"m": {"diffuse": [0.2, 0.4, 0.6]}}})");
    EXPECT_EQ(s.shader_mode.quality, ShadingQuality::Full);
    EXPECT_EQ(s.shader_mode.transparency, TransparencyModel::Vmd);
    EXPECT_FALSE(s.shader_mode.raster3d);
    EXPECT_EQ(s.shader_mode.max_transparent_surfaces, ShaderMode::kUnlimitedTransparentSurfaces);
    EXPECT_EQ(s.materials[1].flat_color, Vec3(0.2f, 0.4f, 0.6f));
    EXPECT_EQ(s.materials[1].outline, 0.0f);
    EXPECT_FALSE(s.materials[1].raster3d);
}

TEST(ShaderMode, JsonReadsShaderModeAndMaterialKeys) {
    const Scene s = testing::parse(R"({
      "shader_mode": {"quality": "medium", "transparency": "orig", "raster3d": true,
                      "max_transparent_surfaces": 3},
      "materials": {"m": {"flat_color": [1, 0, 0], "outline": 4, "outline_width": 0.9,
                          "raster3d": true, "transmit": 0.5}}
    })");
    EXPECT_EQ(s.shader_mode.quality, ShadingQuality::Medium);
    EXPECT_EQ(s.shader_mode.transparency, TransparencyModel::Orig);
    EXPECT_TRUE(s.shader_mode.raster3d);
    EXPECT_EQ(s.shader_mode.max_transparent_surfaces, 3);
    const Material& m = s.materials[1];
    EXPECT_EQ(m.flat_color, Vec3(1.0f, 0.0f, 0.0f));
    EXPECT_EQ(m.outline, 4.0f);
    EXPECT_FLOAT_EQ(m.outline_width, 0.9f);
    EXPECT_TRUE(m.raster3d);
    // The fields travel to MPI workers.
    const Scene back = decode_scene(encode_scene(s));
    EXPECT_EQ(back.shader_mode.quality, ShadingQuality::Medium);
    EXPECT_EQ(back.shader_mode.max_transparent_surfaces, 3);
    EXPECT_EQ(back.materials[1].outline, 4.0f);
    EXPECT_TRUE(back.materials[1].raster3d);
}

Scene tachyon(const std::string& body) {
    return parse_scene_tachyon("BEGIN_SCENE\nRESOLUTION 32 24\n" + body + "END_SCENE\n", "t.dat",
                               "", SceneLoadOptions{});
}

TEST(ShaderMode, TachyonDefaultIsOrigAndModesFollowTachyonsParser) {
    EXPECT_EQ(tachyon("").shader_mode.transparency, TransparencyModel::Orig);
    const Scene vmd = tachyon("SHADER_MODE MEDIUM TRANS_RASTER3D TRANS_VMD END_SHADER_MODE\n");
    EXPECT_EQ(vmd.shader_mode.quality, ShadingQuality::Medium);
    EXPECT_EQ(vmd.shader_mode.transparency, TransparencyModel::Vmd);
    EXPECT_TRUE(vmd.shader_mode.raster3d);
    // TRANS_ORIG resets both flags.
    const Scene reset = tachyon(
        "SHADER_MODE LOW TRANS_RASTER3D TRANS_VMD TRANS_ORIG TRANS_MAX_SURFACES 2\n"
        "END_SHADER_MODE\n");
    EXPECT_EQ(reset.shader_mode.quality, ShadingQuality::Low);
    EXPECT_EQ(reset.shader_mode.transparency, TransparencyModel::Orig);
    EXPECT_FALSE(reset.shader_mode.raster3d);
    EXPECT_EQ(reset.shader_mode.max_transparent_surfaces, 2);
}

TEST(ShaderMode, TachyonTextureOutlineAndTransmode) {
    const Scene s = tachyon(
        "SPHERE CENTER 0 0 5 RAD 1 TEXTURE AMBIENT 0.25 DIFFUSE 0.34 SPECULAR 0 OPACITY 0.04\n"
        "  TRANSMODE R3D OUTLINE 0.62 OUTLINE_WIDTH 0.93 PHONG PLASTIC 1 PHONG_SIZE 100\n"
        "  COLOR 0.2 0.4 0.8 TEXFUNC 0\n"
        "SPHERE CENTER 2 0 5 RAD 1 TEXTURE AMBIENT 0.25 DIFFUSE 0.34 SPECULAR 0 OPACITY 0.04\n"
        "  TRANSMODE OTHER COLOR 0.2 0.4 0.8 TEXFUNC 0\n");
    const Material& m = s.materials[s.spheres[0].material];
    EXPECT_TRUE(m.raster3d);
    EXPECT_FLOAT_EQ(m.outline, 0.62f);
    EXPECT_FLOAT_EQ(m.outline_width, 0.93f);
    EXPECT_EQ(m.flat_color, Vec3(0.2f, 0.4f, 0.8f));
    const Material& other = s.materials[s.spheres[1].material];
    EXPECT_FALSE(other.raster3d);
    EXPECT_NE(s.spheres[0].material, s.spheres[1].material);
}

}  // namespace
}  // namespace fastrt
