// Lights with a surface (Light::visible): Tachyon's lights drawn as balls, what tachyon-nox
// shows, measured with it (docs/tachyon-shading.md "Visible lights"): the light's colour,
// unlit and unfogged, seen by camera, mirror and transmitted rays, casting no shadow; rect
// lights' parallelograms the same way; one-sided rect lights (Light::two_sided); and what the
// loaders set.
#include <string>

#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "scene_errors.h"
#include "test_probe.h"
#include "test_render.h"
#include "test_scenes.h"

namespace fastrt {
namespace {

using testing::make_material;
using testing::make_point_light;
using testing::make_rect_light;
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

// A grey floor at y = 0 under a 2 m x 2 m lamp at y = 3 whose front (cross(edge_u, edge_v))
// faces down, and a mirror wall at z = 4 facing -z.
Scene room_with_lamp(bool visible, bool two_sided) {
    Scene s;
    s.background = Vec3(0.05f);
    s.materials = {make_material("floor", Vec3(0.7f)), make_material("mirror", Vec3(0.0f), 1.0f)};
    s.materials[0].ambient = Vec3(0.0f);
    s.materials[1].ambient = Vec3(0.0f);
    s.planes.push_back(Plane{DVec3(0.0), Vec3(0.0f, 1.0f, 0.0f), 0});
    s.planes.push_back(Plane{DVec3(0.0, 0.0, 4.0), Vec3(0.0f, 0.0f, -1.0f), 1});
    // cross((2, 0, 0), (0, 0, 2)) = (0, -4, 0): the front faces down.
    Light lamp =
        make_rect_light(Vec3(-1.0f, 3.0f, -1.0f), Vec3(2.0f, 0.0f, 0.0f), Vec3(0.0f, 0.0f, 2.0f));
    lamp.color = Vec3(0.9f, 0.8f, 0.6f);
    lamp.visible = visible;
    lamp.two_sided = two_sided;
    s.lights.push_back(lamp);
    return s;
}

TEST(VisibleLights, RectLightSeenAtItsRadianceByCameraAndInAMirror) {
    for (bool two_sided : {true, false}) {
        Probe probe(room_with_lamp(true, two_sided));
        // Up at the lamp's front from below.
        EXPECT_EQ(probe.trace(Vec3(0.3f, 1.0f, 0.2f), Vec3(0.5f, 3.0f, 0.5f)),
                  Vec3(0.9f, 0.8f, 0.6f))
            << two_sided;
        EXPECT_EQ(probe.stats.shading_points, 0u);
        // Into the mirror wall from (0, 1, 2): meeting it at height 5/3, the reflection climbs
        // on at the same slope and reaches the lamp's plane (y = 3) at z = 0.
        const Vec3 seen = probe.trace(Vec3(0.0f, 1.0f, 2.0f), Vec3(0.0f, 5.0f / 3.0f, 4.0f));
        EXPECT_NEAR(seen.x, 0.9f, 1e-5f) << two_sided;
        EXPECT_NEAR(seen.y, 0.8f, 1e-5f) << two_sided;
        EXPECT_NEAR(seen.z, 0.6f, 1e-5f) << two_sided;
        // Just past the lamp's edge the ray goes on to the background.
        EXPECT_NE(probe.trace(Vec3(0.0f, 1.0f, 0.0f), Vec3(1.05f, 3.0f, 0.0f)),
                  Vec3(0.9f, 0.8f, 0.6f));
    }
    Probe hidden(room_with_lamp(false, true));
    EXPECT_NE(hidden.trace(Vec3(0.3f, 1.0f, 0.2f), Vec3(0.5f, 3.0f, 0.5f)), Vec3(0.9f, 0.8f, 0.6f));
}

TEST(VisibleLights, OneSidedRectLightIsSeenOnlyFromItsFront) {
    Probe one_sided(room_with_lamp(true, false));
    // From above, looking down through the lamp at the floor: its back is not seen.
    const Vec3 from_above = one_sided.trace(Vec3(0.2f, 5.0f, 0.1f), Vec3(0.2f, 0.0f, 0.1f));
    EXPECT_NE(from_above, Vec3(0.9f, 0.8f, 0.6f));
    Probe two_sided(room_with_lamp(true, true));
    EXPECT_EQ(two_sided.trace(Vec3(0.2f, 5.0f, 0.1f), Vec3(0.2f, 0.0f, 0.1f)),
              Vec3(0.9f, 0.8f, 0.6f));
}

// The visible surface is not in the shadow rays' scene: the floor is lit as by an unseen lamp,
// bit for bit, in every shadow mode.
TEST(VisibleLights, RectLightsSurfaceCastsNoShadow) {
    for (int mode = 0; mode < 3; ++mode) {
        RenderSettings settings;
        settings.adaptive_shadows = mode != 1;
        settings.hard_shadows = mode == 2;
        Probe with(room_with_lamp(true, false), settings);
        Probe without(room_with_lamp(false, false), settings);
        for (float x : {0.0f, 0.9f, 3.0f}) {
            const Vec3 a = with.floor(x);
            EXPECT_EQ(a, without.floor(x)) << mode << " " << x;
            EXPECT_GT(a.x, 0.05f) << mode << " " << x;
        }
    }
}

// Under a lamp whose front faces down: the floor below is lit, a ceiling above it (the same
// floor turned over at y = 4) is not, unless the lamp is two-sided; in every shadow mode.
TEST(VisibleLights, OneSidedRectLightLightsItsFrontAndLeavesItsBackDark) {
    Scene below = room_with_lamp(false, false);
    below.planes.pop_back();  // no mirror
    Scene above = below;
    above.planes[0] = Plane{DVec3(0.0, 4.0, 0.0), Vec3(0.0f, -1.0f, 0.0f), 0};
    for (int mode = 0; mode < 3; ++mode) {
        RenderSettings settings;
        settings.adaptive_shadows = mode != 1;
        settings.hard_shadows = mode == 2;
        Probe front(below, settings);
        Probe back(above, settings);
        Scene both = above;
        both.lights[0].two_sided = true;
        Probe back_two_sided(both, settings);
        const Vec3 lit = front.trace(Vec3(0.2f, 2.0f, -1.0f), Vec3(0.2f, 0.0f, 0.1f));
        EXPECT_GT(lit.x, 0.1f) << mode;
        const RayStats before = back.stats;
        EXPECT_EQ(back.trace(Vec3(0.2f, 3.5f, -1.0f), Vec3(0.2f, 4.0f, 0.1f)), Vec3(0.0f)) << mode;
        EXPECT_EQ(back.stats.shadow, before.shadow) << mode;  // no ray towards a light behind
        EXPECT_GT(back_two_sided.trace(Vec3(0.2f, 3.5f, -1.0f), Vec3(0.2f, 4.0f, 0.1f)).x, 0.1f)
            << mode;
    }
}

TEST(VisibleLights, RectLightImageIsBitIdenticalForAnyThreadsAndTiles) {
    Scene s = room_with_lamp(true, false);
    s.width = 40;
    s.height = 30;
    s.camera.position = DVec3(0.5, 1.5, -3.0);
    s.camera.look_at = DVec3(0.0, 2.5, 2.0);
    s.camera.fov_deg = 70.0f;
    s.spheres.push_back(Sphere{DVec3(0.3, 0.5, 0.5), 0.5f, 1});
    const testing::Render one = testing::render(s, RenderSettings{}, 1, 30);
    const testing::Render many = testing::render(s, RenderSettings{}, 3, 7);
    EXPECT_TRUE(testing::bit_identical(one.image, many.image));
    // The lamp's edge is an edge like any other: the corner grid refines along it.
    std::size_t refined = 0;
    for (std::uint8_t r : one.refined) refined += r;
    EXPECT_GT(refined, 0u);
}

TEST(VisibleLights, RectLightJsonKeys) {
    const Scene s = testing::parse(
        R"({"lights": [{"type": "rect", "corner": [0, 3, 0], "edge_u": [1, 0, 0],
                        "edge_v": [0, 0, 1], "visible": true, "two_sided": false},
                       {"type": "rect", "corner": [0, 3, 0], "edge_u": [1, 0, 0],
                        "edge_v": [0, 0, 1]}]})");
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_TRUE(s.lights[0].visible);
    EXPECT_FALSE(s.lights[0].two_sided);
    EXPECT_FALSE(s.lights[1].visible);   // invisible unless asked
    EXPECT_TRUE(s.lights[1].two_sided);  // both faces unless asked
}

// scenes/room.json, the room of issue 20: its lamp, 5 cm under the ceiling, is seen and faces
// down, so the ceiling gets nothing from it.
TEST(VisibleLights, RoomLampIsVisibleAndShinesDownOnly) {
    const Scene s = load_scene_file(std::string(FASTRT_SOURCE_DIR) + "/scenes/room.json");
    ASSERT_FALSE(s.lights.empty());
    const Light& lamp = s.lights[0];
    ASSERT_EQ(lamp.type, LightType::Rect);
    EXPECT_TRUE(lamp.visible);
    EXPECT_FALSE(lamp.two_sided);
    EXPECT_LT(glm::cross(lamp.edge_u, lamp.edge_v).y, 0.0f);
    EXPECT_EQ(s.meshes.size(), 3u);  // the mirror and the two OBJ files
}

}  // namespace
}  // namespace fastrt
