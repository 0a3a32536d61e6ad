// Tachyon's lights drawn as balls (Light::visible): what tachyon-nox shows, measured with it
// (docs/tachyon-shading.md "Visible lights"): the light's colour, unlit and unfogged, seen by
// camera, mirror and transmitted rays, casting no shadow; and what the loaders set.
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

Light ball(Vec3 centre, float radius, Vec3 colour, bool visible = true) {
    Light l;
    l.type = LightType::Sphere;
    l.position = centre;
    l.radius = radius;
    l.color = colour;
    l.visible = visible;
    return l;
}

RenderSettings hard() {
    RenderSettings s;
    s.hard_shadows = true;
    return s;
}

// A grey floor at y = 0 lit from above by a point light, and a ball light between them.
Scene floor_under_ball(bool visible) {
    Scene s;
    s.background = Vec3(0.05f);
    s.materials = {make_material("floor", Vec3(0.7f)), make_material("mirror", Vec3(0.0f), 1.0f)};
    s.materials[1].ambient = Vec3(0.0f);
    s.planes.push_back(Plane{DVec3(0.0f), Vec3(0.0f, 1.0f, 0.0f), 0});
    s.lights.push_back(make_point_light(Vec3(0.0f, 6.0f, 0.0f), Vec3(0.8f)));
    s.lights.push_back(ball(Vec3(0.0f, 3.0f, 0.0f), 0.5f, Vec3(0.8f, 0.4f, 0.2f), visible));
    return s;
}

TEST(VisibleLights, CameraSeesTheLightsColour) {
    Probe probe(floor_under_ball(true), hard());
    const Vec3 c = probe.trace(Vec3(0.0f, 3.0f, -5.0f), Vec3(0.0f, 3.0f, 0.0f));
    EXPECT_EQ(c, Vec3(0.8f, 0.4f, 0.2f));  // as it is: no lighting
    EXPECT_EQ(probe.stats.shading_points, 0u);
    Probe hidden(floor_under_ball(false), hard());
    EXPECT_EQ(hidden.trace(Vec3(0.0f, 3.0f, -5.0f), Vec3(0.0f, 3.0f, 0.0f)), Vec3(0.05f));
}

TEST(VisibleLights, CastNoShadow) {
    // The floor under the ball is lit by the point light above as if the ball were not there.
    Probe with(floor_under_ball(true), hard());
    Probe without(floor_under_ball(false), hard());
    for (float x : {0.0f, 0.3f, 2.0f}) {
        const Vec3 a = with.trace(Vec3(x, 1.0f, -2.0f), Vec3(x, 0.0f, 0.0f));
        const Vec3 b = without.trace(Vec3(x, 1.0f, -2.0f), Vec3(x, 0.0f, 0.0f));
        EXPECT_EQ(a, b) << x;
        EXPECT_GT(a.x, 0.1f);
    }
}

TEST(VisibleLights, SeenInAMirrorAndBehindItTheFloor) {
    Scene s = floor_under_ball(true);
    s.planes[0].material = 1;  // the floor is a mirror
    Probe probe(s, hard());
    // Down at the mirror under the ball: the reflected ray meets the ball.
    const Vec3 c = probe.trace(Vec3(0.0f, 1.0f, -1.0f), Vec3(0.0f, 0.0f, -0.75f));
    EXPECT_NEAR(c.x, 0.8f, 1e-5f);
    EXPECT_NEAR(c.y, 0.4f, 1e-5f);
    EXPECT_NEAR(c.z, 0.2f, 1e-5f);
    // Something nearer than the ball hides it.
    Scene blocked = floor_under_ball(true);
    blocked.spheres.push_back(Sphere{DVec3(0.0f, 3.0f, -2.0f), 0.3f, 0});
    Probe p2(blocked, hard());
    const Vec3 b = p2.trace(Vec3(0.0f, 3.0f, -5.0f), Vec3(0.0f, 3.0f, 0.0f));
    EXPECT_NE(b, Vec3(0.8f, 0.4f, 0.2f));
}

TEST(VisibleLights, NotFogged) {
    Scene s = floor_under_ball(true);
    s.fog.mode = FogMode::Linear;
    s.fog.start = 0.0f;
    s.fog.end = 6.0f;
    s.fog.color = Vec3(1.0f);
    Probe probe(s, hard());
    EXPECT_EQ(probe.trace(Vec3(0.0f, 3.0f, -5.0f), Vec3(0.0f, 3.0f, 0.0f)), Vec3(0.8f, 0.4f, 0.2f));
}

TEST(VisibleLights, PlanCountsOnlyVisibleBalls) {
    Probe with(floor_under_ball(true), hard());
    EXPECT_EQ(with.plan().visible_lights, 1);
    EXPECT_NE(with.plan().describe().find("visible lights: 1"), std::string::npos);
    Probe without(floor_under_ball(false), hard());
    EXPECT_EQ(without.plan().visible_lights, 0);
    EXPECT_EQ(without.plan().describe().find("visible lights"), std::string::npos);
}

TEST(VisibleLights, TachyonLightsWithRadiusAreVisible) {
    const Scene s = parse_scene_tachyon(
        "BEGIN_SCENE RESOLUTION 20 20\n"
        "LIGHT CENTER 0 0 0 RAD 0.5 COLOR 1 1 1\n"
        "LIGHT CENTER 0 0 0 RAD 0 COLOR 1 1 1\n"
        "SPOTLIGHT CENTER 0 0 0 RAD 0.2 DIRECTION 0 0 1 FALLOFF_START 10 FALLOFF_END 20 "
        "COLOR 1 1 1\n"
        "DIRECTIONAL_LIGHT DIRECTION 0 0 1 COLOR 1 1 1\nEND_SCENE\n",
        "l.dat", "", SceneLoadOptions{});
    ASSERT_EQ(s.lights.size(), 4u);
    EXPECT_TRUE(s.lights[0].visible);
    EXPECT_FALSE(s.lights[1].visible);
    EXPECT_TRUE(s.lights[2].visible);
    EXPECT_FALSE(s.lights[3].visible);
}

// tachyon-nox clips a light's ball like the clip group's other objects (a red and a green ball
// at x = +1 and -1 in a group removing x > 0: only the green one shows); the light it gives is
// not clipped.
TEST(VisibleLights, ClippedAsTheirClipGroup) {
    const Scene t = parse_scene_tachyon(
        "BEGIN_SCENE RESOLUTION 20 20\n"
        "START_CLIPGROUP NUMPLANES 1 1 0 0 0\n"
        "LIGHT CENTER 1 0 0 RAD 0.4 COLOR 1 0 0\n"
        "END_CLIPGROUP\n"
        "LIGHT CENTER -1 0 0 RAD 0.4 COLOR 0 1 0\nEND_SCENE\n",
        "c.dat", "", SceneLoadOptions{});
    ASSERT_EQ(t.lights.size(), 2u);
    EXPECT_EQ(t.lights[0].clip_group, 0u);
    EXPECT_EQ(t.lights[1].clip_group, kNoClipGroup);

    Scene s = floor_under_ball(true);
    // Removes y > 3: the ball's upper half, which a ray from above meets first.
    s.clip_groups.push_back(ClipGroup{{ClipPlane{Vec3(0.0f, 1.0f, 0.0f), 3.0f}}});
    s.lights[1].clip_group = 0;
    Probe probe(s, hard());
    // From the side, at the height of the centre plus a little: the near side is clipped, the
    // far side is too (both above y = 3), so the ray goes on to the background.
    EXPECT_EQ(probe.trace(Vec3(0.0f, 3.2f, -5.0f), Vec3(0.0f, 3.2f, 0.0f)), Vec3(0.05f));
    // From above, straight down: the top (y = 3.5) is clipped, the bottom (y = 2.5) is seen.
    EXPECT_EQ(probe.trace(Vec3(0.0f, 5.0f, 0.0f), Vec3(0.0f, 0.0f, 0.0f)), Vec3(0.8f, 0.4f, 0.2f));
    // Below the plane it is the whole ball.
    EXPECT_EQ(probe.trace(Vec3(0.0f, 2.8f, -5.0f), Vec3(0.0f, 2.8f, 0.0f)), Vec3(0.8f, 0.4f, 0.2f));
}

TEST(VisibleLights, JsonKey) {
    const Scene s = testing::parse(
        R"({"lights": [{"type": "sphere", "center": [0, 1, 0], "radius": 0.2, "visible": true},
                       {"type": "sphere", "center": [0, 1, 0], "radius": 0.2}]})");
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_TRUE(s.lights[0].visible);
    EXPECT_FALSE(s.lights[1].visible);  // JSON lights stay invisible unless asked
    EXPECT_NE(testing::parse_error(
                  R"({"lights": [{"type": "point", "position": [0, 1, 0], "visible": true}]})"),
              "no error");
    EXPECT_NE(testing::parse_error(R"({"lights": [{"type": "sphere", "center": [0, 1, 0],
                                     "radius": 0.2, "visible": 1}]})"),
              "no error");
}

}  // namespace
}  // namespace fastrt
