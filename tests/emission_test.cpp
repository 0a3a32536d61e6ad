// Emissive materials (Material::emission): the surface's own radiance, added to its local colour
// and seen by camera, mirror and transmitted rays; it lights nothing else.
#include <gtest/gtest.h>

#include "scene_errors.h"
#include "test_probe.h"
#include "test_scenes.h"

namespace fastrt {
namespace {

using testing::make_material;
using testing::make_point_light;
using testing::Probe;

// A grey floor at y = 0, a glowing ball over it, a mirror wall at z = 4; `lit` adds a point
// light high above. No ambient light.
Scene glow_scene(Vec3 emission, bool lit) {
    Scene s;
    s.background = Vec3(0.0f);
    s.ambient = Vec3(0.0f);
    s.materials = {make_material("floor", Vec3(0.7f)), make_material("glow", Vec3(0.5f)),
                   make_material("mirror", Vec3(0.0f), 1.0f)};
    s.materials[1].emission = emission;
    s.planes.push_back(Plane{DVec3(0.0), Vec3(0.0f, 1.0f, 0.0f), 0});
    s.planes.push_back(Plane{DVec3(0.0, 0.0, 4.0), Vec3(0.0f, 0.0f, -1.0f), 2});
    s.spheres.push_back(Sphere{DVec3(0.0, 1.0, 0.0), 0.5f, 1});
    if (lit) s.lights.push_back(make_point_light(Vec3(0.0f, 10.0f, -3.0f), Vec3(0.6f)));
    return s;
}

TEST(Emission, CameraSeesItWithoutAnyLight) {
    Probe dark(glow_scene(Vec3(0.9f, 0.3f, 0.1f), false));
    EXPECT_EQ(dark.trace(Vec3(0.0f, 1.0f, -3.0f), Vec3(0.0f, 1.0f, 0.0f)), Vec3(0.9f, 0.3f, 0.1f));
    Probe none(glow_scene(Vec3(0.0f), false));
    EXPECT_EQ(none.trace(Vec3(0.0f, 1.0f, -3.0f), Vec3(0.0f, 1.0f, 0.0f)), Vec3(0.0f));
}

TEST(Emission, AddsToTheLitColour) {
    Probe glowing(glow_scene(Vec3(0.2f), true));
    Probe plain(glow_scene(Vec3(0.0f), true));
    const Vec3 a = glowing.trace(Vec3(0.0f, 1.0f, -3.0f), Vec3(0.0f, 1.0f, 0.0f));
    const Vec3 b = plain.trace(Vec3(0.0f, 1.0f, -3.0f), Vec3(0.0f, 1.0f, 0.0f));
    EXPECT_GT(b.x, 0.05f);
    EXPECT_NEAR(a.x, b.x + 0.2f, 1e-6f);
}

TEST(Emission, SeenInAMirrorAndLightsNothing) {
    Probe glowing(glow_scene(Vec3(0.9f, 0.3f, 0.1f), false));
    // From behind the ball towards the mirror, which shows the ball's far side.
    const Vec3 seen = glowing.trace(Vec3(0.0f, 1.0f, 2.0f), Vec3(0.0f, 1.0f, 4.0f));
    EXPECT_NEAR(seen.x, 0.9f, 1e-5f);
    EXPECT_NEAR(seen.y, 0.3f, 1e-5f);
    // The floor under the ball stays dark: emission is not a light.
    EXPECT_EQ(glowing.floor(0.0f, 0.0f), Vec3(0.0f));
    EXPECT_EQ(glowing.floor(0.6f, 0.0f), Vec3(0.0f));
}

TEST(Emission, JsonKey) {
    const Scene s = testing::parse(
        R"({"materials": {"screen": {"emission": [0.2, 0.4, 0.6]}, "lamp": {"emission": 3},
                          "plain": {}}})");
    ASSERT_EQ(s.materials.size(), 4u);
    EXPECT_EQ(s.materials[1].emission, Vec3(0.2f, 0.4f, 0.6f));
    EXPECT_EQ(s.materials[2].emission, Vec3(3.0f));
    EXPECT_EQ(s.materials[3].emission, Vec3(0.0f));
}

}  // namespace
}  // namespace fastrt
