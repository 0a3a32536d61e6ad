// Tachyon's PHONG METAL highlight is the surface's colour times the highlight term, whatever the
// light's colour (measured with tachyon-nox: a light of 0.25 and one of 1.0 give the same
// highlight); PLASTIC's is tinted by the light, as Blinn-Phong (Material::light_tints_highlight).
#include <string>

#include <gtest/gtest.h>

#include "common/scene/tachyon/tachyon_loader.h"
#include "scene_errors.h"
#include "test_probe.h"
#include "test_scenes.h"

namespace fastrt {
namespace {

using testing::make_material;
using testing::make_point_light;
using testing::Probe;

// A highlight-only sphere seen head-on with the light behind the eye.
Scene highlight_scene(bool light_tints, float light, LightType type = LightType::Point) {
    Scene s;
    s.ambient = Vec3(0.0f);
    Material m = make_material("metal", Vec3(0.0f));
    m.ambient = Vec3(0.0f);
    m.specular = Vec3(0.4f, 0.3f, 0.2f);
    m.shininess = 10.0f;
    m.light_tints_highlight = light_tints;
    s.materials = {m};
    s.spheres.push_back(Sphere{DVec3(0.0f), 1.0f, 0});
    Light l = make_point_light(Vec3(0.0f, 0.0f, -5.0f), Vec3(light));
    if (type == LightType::Sphere) {
        l.type = LightType::Sphere;
        l.radius = 0.1f;
    }
    s.lights.push_back(l);
    return s;
}

Vec3 centre(const Scene& s, bool hard = true) {
    RenderSettings settings;
    settings.hard_shadows = hard;
    Probe probe(s, settings);
    return probe.trace(Vec3(0.0f, 0.0f, -5.0f), Vec3(0.0f));
}

TEST(MetalHighlight, IgnoresTheLightsColour) {
    const Vec3 dim = centre(highlight_scene(false, 0.25f));
    const Vec3 bright = centre(highlight_scene(false, 1.0f));
    EXPECT_NEAR(dim.x, 0.4f, 1e-4f);  // head-on: the highlight term is 1
    EXPECT_NEAR(dim.y, 0.3f, 1e-4f);
    EXPECT_NEAR(dim.z, 0.2f, 1e-4f);
    EXPECT_NEAR(bright.x, dim.x, 1e-5f);
    // Blinn-Phong's (PLASTIC's) highlight scales with the light.
    EXPECT_NEAR(centre(highlight_scene(true, 0.25f)).x, 0.25f * 0.4f, 1e-5f);
}

TEST(MetalHighlight, SampledSphereLightsToo) {
    // Under soft shadows the sphere light's samples add up to the same untinted highlight.
    const Vec3 soft = centre(highlight_scene(false, 0.25f, LightType::Sphere), false);
    const Vec3 hard = centre(highlight_scene(false, 0.25f, LightType::Sphere), true);
    EXPECT_NEAR(soft.x, hard.x, 0.01f);
    EXPECT_NEAR(hard.x, 0.4f, 1e-3f);
}

TEST(MetalHighlight, TachyonMetalAndPlasticDiffer) {
    // White METAL and white PLASTIC have the same coefficients: only the flag tells them apart,
    // so they must not be interned as one material.
    const Scene s = parse_scene_tachyon(
        "BEGIN_SCENE RESOLUTION 20 20\n"
        "SPHERE CENTER 0 0 0 RAD 1 TEXTURE AMBIENT 0 DIFFUSE 0.5 SPECULAR 0 OPACITY 1 "
        "PHONG METAL 0.5 PHONG_SIZE 5 COLOR 1 1 1 TEXFUNC 0\n"
        "SPHERE CENTER 3 0 0 RAD 1 TEXTURE AMBIENT 0 DIFFUSE 0.5 SPECULAR 0 OPACITY 1 "
        "PHONG PLASTIC 0.5 PHONG_SIZE 5 COLOR 1 1 1 TEXFUNC 0\nEND_SCENE\n",
        "m.dat", "", SceneLoadOptions{});
    ASSERT_EQ(s.spheres.size(), 2u);
    ASSERT_NE(s.spheres[0].material, s.spheres[1].material);
    EXPECT_FALSE(s.materials[s.spheres[0].material].light_tints_highlight);
    EXPECT_TRUE(s.materials[s.spheres[1].material].light_tints_highlight);
}

TEST(MetalHighlight, JsonKey) {
    const Scene s = testing::parse(
        R"({"materials": {"m": {"specular": 0.5, "light_tints_highlight": false}, "p": {}}})");
    ASSERT_EQ(s.materials.size(), 3u);
    EXPECT_FALSE(s.materials[1].light_tints_highlight);
    EXPECT_TRUE(s.materials[2].light_tints_highlight);
    EXPECT_NE(testing::parse_error(R"({"materials": {"m": {"light_tints_highlight": 0}}})"),
              "no error");
}

}  // namespace
}  // namespace fastrt
