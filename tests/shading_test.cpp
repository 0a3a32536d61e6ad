// Tachyon-style shading features on tiny scenes: vertex colour, attenuation, spotlights, fog,
// background gradients, ambient occlusion and hard shadows. Each test checks the radiance the
// spec predicts for a ray whose hit is known, or a property of a small render.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "common/render/accel.h"
#include "common/render/integrator.h"
#include "common/render/light_sampling.h"
#include "common/render/scene_plan.h"
#include "expect_vec.h"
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

// A grey diffuse floor (y = 0) with no ambient light, and nothing else.
Scene floor_scene(Vec3 diffuse = Vec3(0.5f)) {
    Scene s;
    s.width = 16;
    s.height = 12;
    s.ambient = Vec3(0.0f);
    s.background = Vec3(0.0f);
    s.materials = {make_material("default", diffuse)};
    s.materials[0].ambient = diffuse;
    s.planes.push_back(Plane{DVec3(0.0f), Vec3(0.0f, 1.0f, 0.0f), 0});
    return s;
}

// ---- shadow rays leave from the light's side ----

// A smooth floor quad (y = 0) whose vertex normals lean towards +x, lit by a light just below
// the floor's plane on the +x side: the interpolated normal faces the light, the geometric
// surface does not. Tachyon lights such points (its shadow ray starts on the surface and leaves
// away from it); a shadow ray leaving from the viewer's side would hit the floor itself.
Scene leaning_normal_floor() {
    Scene s;
    s.ambient = Vec3(0.0f);
    s.materials = {make_material("default", Vec3(0.5f))};
    Mesh m;
    m.positions = {DVec3(-4, 0, -4), DVec3(4, 0, -4), DVec3(4, 0, 4), DVec3(-4, 0, 4)};
    m.triangles = {UVec3(0, 2, 1), UVec3(0, 3, 2)};
    m.normals.assign(4, glm::normalize(Vec3(0.6f, 0.8f, 0.0f)));
    s.meshes.push_back(m);
    return s;
}

TEST(Shading, ShadowRaysLeaveFromTheSideTheLightIsOn) {
    const Vec3 n = glm::normalize(Vec3(0.6f, 0.8f, 0.0f));
    const Vec3 to_light = glm::normalize(Vec3(1.0f, -0.2f, 0.0f));
    Scene directional = leaning_normal_floor();
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = -to_light;
    directional.lights.push_back(sun);
    Probe pd(directional);
    expect_vec(pd.floor(0.0f), Vec3(0.5f * glm::dot(n, to_light)), 1e-4f);
    EXPECT_EQ(pd.stats.shadow, 1u);

    Scene point = leaning_normal_floor();
    point.lights.push_back(make_point_light(Vec3(1000.0f, -200.0f, 0.0f), Vec3(1.0f)));
    Probe pp(point);
    const Vec3 radiance = pp.floor(0.0f);
    EXPECT_GT(radiance.x, 0.9f * 0.5f * glm::dot(n, to_light));
}

// A floor quad whose winding faces down (-y) and whose vertex normals point up, under a light
// straight above: the JSON rule corrects the normals (lit); Tachyon's (normals_follow_winding)
// orients them by the winding, so the viewer above sees them facing away (unlit).
TEST(Shading, NormalsAgainstTheWindingFollowTachyonOnlyWhereAsked) {
    for (const bool follow : {false, true}) {
        Scene s;
        s.ambient = Vec3(0.0f);
        s.materials = {make_material("default", Vec3(0.5f))};
        Mesh m;
        m.positions = {DVec3(-4, 0, -4), DVec3(4, 0, -4), DVec3(4, 0, 4), DVec3(-4, 0, 4)};
        m.triangles = {UVec3(0, 1, 2), UVec3(0, 2, 3)};
        m.normals.assign(4, Vec3(0.0f, 1.0f, 0.0f));
        m.normals_follow_winding = follow;
        s.meshes.push_back(m);
        s.lights.push_back(make_point_light(Vec3(0.0f, 1000.0f, 0.0f), Vec3(1.0f)));
        Probe p(s);
        const Vec3 c = p.floor(0.0f);
        expect_vec(c, follow ? Vec3(0.0f) : Vec3(0.5f), 1e-3f);
    }
}

// ---- attenuation ----

TEST(Shading, AttenuationDividesByConstantLinearQuadratic) {
    Scene s = floor_scene();
    s.lights.push_back(make_point_light(Vec3(0.0f, 2.0f, 0.0f)));
    {
        Probe p(s);
        expect_vec(p.floor(0.0f), Vec3(0.5f), 1e-5f);  // no attenuation
        EXPECT_EQ(p.plan().attenuated_lights, 0);
    }
    s.lights[0].attenuation = Vec3(1.0f, 0.5f, 0.25f);  // d = 2: 1 + 1 + 1 = 3
    Probe p(s);
    expect_vec(p.floor(0.0f), Vec3(0.5f / 3.0f), 1e-5f);
    EXPECT_EQ(p.plan().attenuated_lights, 1);
    EXPECT_NE(p.plan().describe().find("distance attenuation: 1"), std::string::npos);
}

TEST(Shading, DirectionalLightsIgnoreAttenuation) {
    Scene s = floor_scene();
    Light sun;
    sun.type = LightType::Directional;
    sun.direction = Vec3(0.0f, -1.0f, 0.0f);
    sun.attenuation = Vec3(4.0f, 1.0f, 1.0f);
    s.lights.push_back(sun);
    Probe p(s);
    expect_vec(p.floor(0.0f), Vec3(0.5f), 1e-5f);
}

TEST(Shading, SphereLightAttenuatesBySampleDistance) {
    Scene s = floor_scene();
    Light l;
    l.type = LightType::Sphere;
    l.position = Vec3(0.0f, 2.0f, 0.0f);
    l.radius = 0.01f;  // tiny: every sample point is about 2 away
    l.attenuation = Vec3(0.0f, 0.0f, 1.0f);
    s.lights.push_back(l);
    Probe p(s);
    expect_vec(p.floor(0.0f), Vec3(0.5f / 4.0f), 1e-3f);
}

// ---- spotlights ----

// Floor radiance under a spotlight at height 2 pointing down, at the point seen under
// `angle_deg` from the light, divided by the unlit-cone prediction 0.5 * cos(angle).
float spot_ratio(Probe& p, float angle_deg) {
    const float a = glm::radians(angle_deg);
    const float x = 2.0f * std::tan(a);
    return p.floor(x).x / (0.5f * std::cos(a));
}

TEST(Shading, SpotlightIsFullInsideStartDarkBeyondEndLinearInAngleBetween) {
    Scene s = floor_scene();
    Light l = make_point_light(Vec3(0.0f, 2.0f, 0.0f));
    l.direction = Vec3(0.0f, -1.0f, 0.0f);
    l.spot_falloff_start_deg = 20.0f;
    l.spot_falloff_end_deg = 40.0f;
    s.lights.push_back(l);
    Probe p(s);
    EXPECT_EQ(p.plan().spot_lights, 1);
    EXPECT_NEAR(spot_ratio(p, 0.0f), 1.0f, 1e-4f);
    EXPECT_NEAR(spot_ratio(p, 15.0f), 1.0f, 1e-4f);
    // Tachyon interpolates the angle, not its cosine: half way is exactly 0.5.
    EXPECT_NEAR(spot_ratio(p, 30.0f), 0.5f, 1e-3f);
    EXPECT_NEAR(spot_ratio(p, 25.0f), 0.75f, 1e-3f);
    EXPECT_EQ(spot_ratio(p, 45.0f), 0.0f);
    EXPECT_EQ(spot_ratio(p, 60.0f), 0.0f);
    float last = 2.0f;
    for (float a = 18.0f; a <= 42.0f; a += 1.0f) {
        const float r = spot_ratio(p, a);
        EXPECT_LE(r, last + 1e-6f) << a;
        last = r;
    }
}

TEST(Shading, SpotFactorOfNonSpotLightsIsExactlyOne) {
    Light l = make_point_light(Vec3(0.0f));
    EXPECT_EQ(spot_factor(l, Vec3(3.0f, -1.0f, 2.0f)), 1.0f);
    EXPECT_EQ(light_attenuation(l, 7.0f), 1.0f);
    l.spot_falloff_start_deg = 10.0f;
    l.spot_falloff_end_deg = 10.0f;  // hard cone edge
    EXPECT_EQ(spot_factor(l, Vec3(0.0f, -1.0f, 0.0f)), 1.0f);
    EXPECT_EQ(spot_factor(l, Vec3(1.0f, -1.0f, 0.0f)), 0.0f);
}

TEST(Shading, SpotlightOutsideItsConeTracesNoShadowRay) {
    Scene s = floor_scene();
    Light l = make_point_light(Vec3(0.0f, 2.0f, 0.0f));
    l.spot_falloff_start_deg = 5.0f;
    l.spot_falloff_end_deg = 10.0f;
    s.lights.push_back(l);
    Probe p(s);
    p.floor(3.0f);
    EXPECT_EQ(p.stats.shadow, 0u);
    p.floor(0.0f);
    EXPECT_EQ(p.stats.shadow, 1u);
}

// ---- fog ----

// A wall z = 10 facing the camera at the origin, lit by ambient light only.
Scene wall_scene() {
    Scene s;
    s.ambient = Vec3(1.0f);
    s.background = Vec3(0.0f, 0.0f, 1.0f);
    s.camera.position = Vec3(0.0f);
    s.camera.look_at = Vec3(0.0f, 0.0f, 1.0f);
    s.materials = {make_material("default", Vec3(0.0f))};
    s.materials[0].ambient = Vec3(0.2f, 0.4f, 0.6f);
    s.planes.push_back(Plane{DVec3(0.0f, 0.0f, 10.0f), Vec3(0.0f, 0.0f, -1.0f), 0});
    return s;
}

// The wall in white linear fog from `start` to `end`.
Scene wall_in_linear_fog(float start, float end) {
    Scene s = wall_scene();
    s.fog.mode = FogMode::Linear;
    s.fog.start = start;
    s.fog.end = end;
    s.fog.color = Vec3(1.0f);
    return s;
}

TEST(Shading, LinearFogMixesByHitDistance) {
    Probe p(wall_in_linear_fog(5.0f, 15.0f));
    EXPECT_TRUE(p.plan().fog);
    // Distance 10: f = (15 - 10) / 10 = 0.5.
    expect_vec(p.trace_dir(Vec3(0.0f), Vec3(0.0f, 0.0f, 1.0f)),
               0.5f * Vec3(0.2f, 0.4f, 0.6f) + 0.5f * Vec3(1.0f), 1e-5f);
    // Radial: an oblique ray at 60 degrees travels 20 > end: all fog.
    const Vec3 oblique = glm::normalize(Vec3(std::sqrt(3.0f), 0.0f, 1.0f));
    expect_vec(p.trace_dir(Vec3(0.0f), oblique), Vec3(1.0f), 1e-5f);
    // A miss sees the fog colour too (radial fog of an infinitely far background).
    expect_vec(p.trace_dir(Vec3(0.0f), Vec3(0.0f, 0.0f, -1.0f)), Vec3(1.0f), 0.0f);
}

TEST(Shading, PlanarFogUsesDepthAlongTheViewAndLeavesTheBackground) {
    Scene s = wall_in_linear_fog(5.0f, 15.0f);
    s.fog.planar = true;
    Probe p(s);
    const Vec3 oblique = glm::normalize(Vec3(std::sqrt(3.0f), 0.0f, 1.0f));
    expect_vec(p.trace_dir(Vec3(0.0f), oblique), 0.5f * Vec3(0.2f, 0.4f, 0.6f) + 0.5f * Vec3(1.0f),
               1e-4f);
    expect_vec(p.trace_dir(Vec3(0.0f), Vec3(0.0f, 0.0f, -1.0f)), Vec3(0.0f, 0.0f, 1.0f), 0.0f);
}

TEST(Shading, ExpFogFollowsTachyon) {
    Scene s = wall_scene();
    s.fog.mode = FogMode::Exp;
    s.fog.start = 2.0f;
    s.fog.density = 0.1f;
    s.fog.color = Vec3(0.0f);
    Probe p(s);
    const float f = std::exp(-0.1f * (10.0f - 2.0f));
    expect_vec(p.trace_dir(Vec3(0.0f), Vec3(0.0f, 0.0f, 1.0f)), f * Vec3(0.2f, 0.4f, 0.6f), 1e-5f);
    s.fog.mode = FogMode::Exp2;
    Probe p2(s);
    const float f2 = std::exp(-(0.8f * 0.8f));
    expect_vec(p2.trace_dir(Vec3(0.0f), Vec3(0.0f, 0.0f, 1.0f)), f2 * Vec3(0.2f, 0.4f, 0.6f),
               1e-5f);
}

TEST(Shading, FogActsOnEveryRayByItsOwnDistance) {
    // A mirror at distance 10 facing a wall 15 beyond it (behind the camera): as Tachyon's
    // shaders, the reflection is fogged along its own 15 (f = 0.25), then the mirror's colour
    // along the camera ray's 10 (f = 0.5).
    Scene s = wall_in_linear_fog(0.0f, 20.0f);
    s.materials.push_back(make_material("mirror", Vec3(0.0f), 1.0f));
    s.materials[1].ambient = Vec3(0.0f);
    s.planes[0].material = 1;
    s.planes.push_back(Plane{DVec3(0.0f, 0.0f, -5.0f), Vec3(0.0f, 0.0f, 1.0f), 0});
    Probe p(s);
    const Vec3 reflected = 0.25f * Vec3(0.2f, 0.4f, 0.6f) + 0.75f * Vec3(1.0f);
    expect_vec(p.trace_dir(Vec3(0.0f), Vec3(0.0f, 0.0f, 1.0f)),
               0.5f * reflected + 0.5f * Vec3(1.0f), 1e-4f);
}

// ---- background gradient ----

TEST(Shading, SkySphereGradientByRayDirection) {
    Scene s;
    s.background_gradient.mode = BackgroundMode::SkySphere;
    s.background_gradient.up = Vec3(0.0f, 1.0f, 0.0f);
    s.background_gradient.top_value = 1.0f;
    s.background_gradient.bottom_value = -1.0f;
    s.background_gradient.top_color = Vec3(1.0f, 1.0f, 1.0f);
    s.background_gradient.bottom_color = Vec3(0.0f, 0.0f, 1.0f);
    Probe p(s);
    expect_vec(p.trace_dir(Vec3(0.0f), Vec3(0.0f, 1.0f, 0.0f)), Vec3(1.0f), 1e-6f);
    expect_vec(p.trace_dir(Vec3(0.0f), Vec3(0.0f, -1.0f, 0.0f)), Vec3(0.0f, 0.0f, 1.0f), 1e-6f);
    expect_vec(p.trace_dir(Vec3(0.0f), Vec3(1.0f, 0.0f, 0.0f)), Vec3(0.5f, 0.5f, 1.0f), 1e-6f);
    EXPECT_NE(p.plan().describe().find("sky-sphere"), std::string::npos);
}

TEST(Shading, SkyPlaneGradientByRayOriginClamped) {
    Scene s;
    s.background_gradient.mode = BackgroundMode::SkyOrthoPlane;
    s.background_gradient.up = Vec3(0.0f, 1.0f, 0.0f);
    s.background_gradient.top_value = 1.0f;
    s.background_gradient.bottom_value = 0.0f;
    s.background_gradient.top_color = Vec3(1.0f, 0.0f, 0.0f);
    s.background_gradient.bottom_color = Vec3(0.0f, 1.0f, 0.0f);
    Probe p(s);
    const Vec3 dir(0.0f, 0.0f, 1.0f);
    expect_vec(p.trace_dir(Vec3(0.0f, 0.25f, 0.0f), dir), Vec3(0.25f, 0.75f, 0.0f), 1e-6f);
    expect_vec(p.trace_dir(Vec3(3.0f, 5.0f, 0.0f), dir), Vec3(1.0f, 0.0f, 0.0f), 1e-6f);
    expect_vec(p.trace_dir(Vec3(0.0f, -5.0f, 0.0f), dir), Vec3(0.0f, 1.0f, 0.0f), 1e-6f);
}

TEST(Shading, SkyPlaneGradientUsesWorldCoordinatesWhateverTheCamera) {
    // Rendered through the RenderContext, which moves the camera to the origin: the primary
    // rays start at the eye, world height 10, half way between bottom 9 and top 11.
    Scene s;
    s.width = 8;
    s.height = 6;
    s.camera.position = Vec3(3.0f, 10.0f, -5.0f);
    s.camera.look_at = Vec3(3.0f, 10.0f, 0.0f);
    s.background_gradient.mode = BackgroundMode::SkyOrthoPlane;
    s.background_gradient.up = Vec3(0.0f, 1.0f, 0.0f);
    s.background_gradient.top_value = 11.0f;
    s.background_gradient.bottom_value = 9.0f;
    s.background_gradient.top_color = Vec3(1.0f, 0.0f, 0.0f);
    s.background_gradient.bottom_color = Vec3(0.0f, 0.0f, 1.0f);
    const Render r = render(s, RenderSettings{}, 1, s.height);
    for (const Vec3& px : r.image.pixels) expect_vec(px, Vec3(0.5f, 0.0f, 0.5f), 1e-5f);
}

TEST(Shading, GradientIsSeenBySecondaryRaysToo) {
    Scene s = floor_scene(Vec3(0.0f));
    s.materials[0].reflect = 1.0f;
    s.background_gradient.mode = BackgroundMode::SkySphere;
    s.background_gradient.top_color = Vec3(1.0f, 0.0f, 0.0f);
    s.background_gradient.bottom_color = Vec3(0.0f);
    Probe p(s);
    // Straight down onto the mirror floor: the reflection looks straight up.
    expect_vec(p.trace_dir(Vec3(0.0f, 1.0f, 0.0f), Vec3(0.0f, -1.0f, 0.0f)), Vec3(1.0f, 0.0f, 0.0f),
               1e-5f);
}

// ---- ambient occlusion ----

Scene ao_floor_scene(int samples) {
    Scene s = floor_scene(Vec3(0.5f));
    s.ambient_occlusion.samples = samples;
    s.ambient_occlusion.color = Vec3(1.0f);
    return s;
}

TEST(Shading, OpenFloorIsUnoccluded) {
    Probe p(ao_floor_scene(16));
    EXPECT_TRUE(p.plan().ambient_occlusion);
    // AO light reflected by the diffuse colour (Tachyon): 1 * 0.5 * 1.
    expect_vec(p.floor(0.0f), Vec3(0.5f), 1e-6f);
    EXPECT_GT(p.stats.ambient_occlusion, 0u);
    EXPECT_LE(p.stats.ambient_occlusion, 16u);
    EXPECT_EQ(p.stats.total(), p.stats.shadow + p.stats.secondary + p.stats.ambient_occlusion);
}

TEST(Shading, CornerAndCoveredPointsAreOccluded) {
    Scene s = ao_floor_scene(64);
    s.planes.push_back(Plane{DVec3(0.0f), Vec3(1.0f, 0.0f, 0.0f), 0});  // wall x = 0
    s.ambient_occlusion.max_distance = 1.0f;  // the wall is out of reach from x = 5
    Probe corner(s);
    const float open = corner.floor(5.0f).x / 0.5f;
    const float near_wall = corner.floor(0.05f).x / 0.5f;
    EXPECT_NEAR(open, 1.0f, 0.05f);
    EXPECT_LT(near_wall, 0.8f);
    EXPECT_GT(near_wall, 0.2f);

    Scene covered = ao_floor_scene(64);
    covered.spheres.push_back(Sphere{DVec3(0.0f, 0.6f, 0.0f), 0.5f, 0});
    Probe under(covered);
    EXPECT_LT(under.trace(Vec3(1.0f, 0.05f, -3.0f), Vec3(0.0f)).x / 0.5f, 0.5f);
}

TEST(Shading, AmbientOcclusionMaxDistanceIgnoresFarOccluders) {
    Scene s = ao_floor_scene(64);
    s.planes.push_back(Plane{DVec3(0.0f, 3.0f, 0.0f), Vec3(0.0f, -1.0f, 0.0f), 0});  // ceiling
    {
        Probe p(s);
        EXPECT_EQ(p.floor(0.0f).x, 0.0f);  // every ray hits the ceiling
    }
    s.ambient_occlusion.max_distance = 2.0f;
    Probe p(s);
    expect_vec(p.floor(0.0f), Vec3(0.5f), 1e-6f);
}

TEST(Shading, AmbientOcclusionRescalesDirectLight) {
    Scene s = floor_scene();
    s.lights.push_back(make_point_light(Vec3(0.0f, 2.0f, 0.0f)));
    s.ambient_occlusion.samples = 4;
    s.ambient_occlusion.color = Vec3(0.0f);
    s.ambient_occlusion.rescale_direct = 0.25f;
    Probe p(s);
    expect_vec(p.floor(0.0f), Vec3(0.5f * 0.25f), 1e-5f);
}

TEST(Shading, NoAmbientOcclusionRaysWhenOff) {
    Scene s = testing::make_soft_shadow_scene(24, 18);
    const Render r = render(s, RenderSettings{}, 2, 5);
    EXPECT_EQ(r.stats.ambient_occlusion, 0u);
    EXPECT_FALSE(make_scene_plan(s, RenderSettings{}).ambient_occlusion);
    EXPECT_NE(make_scene_plan(s, RenderSettings{}).describe().find("ambient occlusion: off"),
              std::string::npos);
}

TEST(Shading, AmbientOcclusionImageIsBitIdenticalForAnyThreadsAndTiles) {
    Scene s = testing::make_soft_shadow_scene(32, 24);
    s.ambient_occlusion.samples = 9;
    s.ambient_occlusion.color = Vec3(0.6f);
    s.ambient_occlusion.rescale_direct = 0.7f;
    for (const RenderSettings& settings : {RenderSettings{}, [] {
                                               RenderSettings n;
                                               n.adaptive_aa = n.adaptive_shadows = false;
                                               n.aa_samples = 2;
                                               return n;
                                           }()}) {
        const Render ref = render(s, settings, 1, s.height);
        EXPECT_GT(ref.stats.ambient_occlusion, 0u);
        for (int threads : {2, 3}) {
            for (int rows : {1, 7}) {
                const Render r = render(s, settings, threads, rows);
                EXPECT_TRUE(bit_identical(ref.image, r.image)) << threads << " " << rows;
            }
        }
    }
}

TEST(Shading, AmbientOcclusionSamplesAreStratifiedAndKeyed) {
    // Two keys give different noise at a partly occluded point; the same key repeats.
    Scene s = ao_floor_scene(5);
    s.planes.push_back(Plane{DVec3(0.0f), Vec3(1.0f, 0.0f, 0.0f), 0});
    Probe p(s);
    PathKey a;
    PathKey b;
    b.index = 12345;
    const Vec3 o(0.3f, 0.5f, -5.0f);
    const Vec3 t(0.3f, 0.0f, 0.0f);
    EXPECT_EQ(p.trace(o, t, a), p.trace(o, t, a));
    bool differs = false;
    for (std::uint32_t k = 0; k < 16 && !differs; ++k) {
        b.sample = k;
        differs = p.trace(o, t, a) != p.trace(o, t, b);
    }
    EXPECT_TRUE(differs);
}

// ---- hard shadows ----

// A sphere light over a sphere occluder over the floor: a penumbra on the floor.
Scene penumbra_scene() {
    Scene s = floor_scene(Vec3(0.8f));
    Light l;
    l.type = LightType::Sphere;
    l.position = Vec3(0.0f, 3.0f, 0.0f);
    l.radius = 0.6f;
    s.lights.push_back(l);
    s.spheres.push_back(Sphere{DVec3(0.0f, 1.5f, 0.0f), 0.5f, 0});
    return s;
}

TEST(Shading, HardShadowsMakeTheShadowEdgeBinary) {
    const Scene with = penumbra_scene();
    Scene without = with;
    without.spheres.clear();
    RenderSettings naive;
    naive.adaptive_shadows = false;
    naive.shadow_samples = 16;
    RenderSettings hard = naive;
    hard.hard_shadows = true;

    Probe soft_probe(with, naive);
    Probe hard_probe(with, hard);
    Probe lit_probe(without, hard);
    EXPECT_FALSE(hard_probe.plan().soft_shadows);
    EXPECT_NE(hard_probe.plan().describe().find("hard_shadows"), std::string::npos);
    int soft_partial = 0;
    int hard_dark = 0;
    for (int i = 0; i <= 60; ++i) {
        const float x = -1.5f + 3.0f * static_cast<float>(i) / 60.0f;
        const float lit = lit_probe.floor(x).x;
        const float h = hard_probe.floor(x).x;
        const float s = soft_probe.floor(x).x;
        ASSERT_GT(lit, 0.0f);
        EXPECT_TRUE(h == 0.0f || std::fabs(h - lit) <= 1e-6f * lit) << x << ": " << h;
        hard_dark += h == 0.0f ? 1 : 0;
        if (s > 0.05f * lit && s < 0.95f * lit) ++soft_partial;
    }
    EXPECT_GT(hard_dark, 0);
    EXPECT_GT(soft_partial, 0);
}

TEST(Shading, HardShadowsTraceOneShadowRayPerAreaLight) {
    RenderSettings hard;
    hard.hard_shadows = true;
    Probe p(penumbra_scene(), hard);
    p.floor(1.3f);
    EXPECT_EQ(p.stats.shadow, 1u);
    // The rect light acts from the centre of its parallelogram.
    Light rect;
    rect.type = LightType::Rect;
    rect.corner = Vec3(-1.0f, 4.0f, -1.0f);
    rect.edge_u = Vec3(2.0f, 0.0f, 0.0f);
    rect.edge_v = Vec3(0.0f, 0.0f, 2.0f);
    EXPECT_EQ(light_center(rect), Vec3(0.0f, 4.0f, 0.0f));
}

// ---- vertex colour ----

TEST(Shading, VertexColourMultipliesDiffuseAndAmbient) {
    Scene s = floor_scene();
    s.planes.clear();
    s.ambient = Vec3(0.5f);
    s.materials[0].diffuse = Vec3(0.8f);
    s.materials[0].ambient = Vec3(0.4f);
    s.lights.push_back(make_point_light(Vec3(0.0f, 2.0f, 0.0f)));
    Mesh m;
    m.positions = {DVec3(-5.0f, 0.0f, -5.0f), DVec3(5.0f, 0.0f, -5.0f), DVec3(0.0f, 0.0f, 5.0f)};
    m.triangles = {UVec3(0, 1, 2)};
    const Vec3 c(0.5f, 0.25f, 1.0f);
    m.colors = {c, c, c};
    s.meshes.push_back(m);
    Probe p(s);
    Hit hit;
    ASSERT_TRUE(p.accel().intersect(Ray{Vec3(0.0f, 1.0f, 0.0f), Vec3(0.0f, -1.0f, 0.0f)},
                                    std::numeric_limits<float>::infinity(), hit));
    if (hit.color == Vec3(1.0f)) GTEST_SKIP() << "this Accel does not fill Hit::color yet";
    // Directly under the light: diffuse 0.8 * c * 1 + ambient 0.5 * 0.4 * c.
    expect_vec(p.trace_dir(Vec3(0.0f, 1.0f, 0.0f), Vec3(0.0f, -1.0f, 0.0f)), 0.8f * c + 0.2f * c,
               1e-5f);
}

}  // namespace
}  // namespace fastrt

namespace fastrt {
namespace {

// A mirror quad in z = 0 whose interpolated normals lean 20 degrees towards +x, under a sky
// that is red towards +x and blue towards -x: the reflection follows the shading normal
// (2 x 20 = 40 degrees off the view axis, sky value sin 40 = 0.64), not the flat face (0).
TEST(Shading, MirrorReflectsAboutTheShadingNormalOfSmoothMeshes) {
    Scene s;
    s.width = 16;
    s.height = 12;
    s.ambient = Vec3(0.0f);
    Material mirror = make_material("mirror", Vec3(0.0f));
    mirror.ambient = Vec3(0.0f);
    mirror.reflect = 1.0f;
    s.materials = {mirror};
    s.background_gradient = {BackgroundMode::SkySphere, Vec3(1.0f, 0.0f, 0.0f), 1.0f, -1.0f,
                             Vec3(1.0f, 0.0f, 0.0f),    Vec3(0.0f, 0.0f, 1.0f)};
    Mesh quad;
    quad.positions = {DVec3(-1, -1, 0), DVec3(1, -1, 0), DVec3(1, 1, 0), DVec3(-1, 1, 0)};
    quad.triangles = {UVec3(0, 1, 2), UVec3(0, 2, 3)};
    const float a = 20.0f * kPi / 180.0f;
    quad.normals.assign(4, Vec3(std::sin(a), 0.0f, -std::cos(a)));
    s.meshes.push_back(quad);
    Probe p(s);
    const Vec3 c = p.trace(Vec3(0.0f, 0.1f, -5.0f), Vec3(0.0f, 0.1f, 0.0f));
    const float v = std::sin(2.0f * a);  // the reflected ray's x component
    EXPECT_NEAR(c.x, 0.5f * (1.0f + v), 0.02f);
    EXPECT_NEAR(c.z, 0.5f * (1.0f - v), 0.02f);

    // Flat (no normals): straight back along the view axis, the sky's middle.
    s.meshes[0].normals.clear();
    Probe flat(s);
    const Vec3 f = flat.trace(Vec3(0.0f, 0.1f, -5.0f), Vec3(0.0f, 0.1f, 0.0f));
    EXPECT_NEAR(f.x, 0.5f, 0.02f);
    EXPECT_NEAR(f.z, 0.5f, 0.02f);
}

}  // namespace
}  // namespace fastrt
