// Cylinders, infinite cylinders, rings and vertex colours through Accel, the plan's decisions
// for them, the orthographic and frustum camera, and their JSON keys.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "common/render/accel.h"
#include "common/render/camera_model.h"
#include "common/render/scene_plan.h"
#include "common/scene/scene_loader.h"
#include "scene_errors.h"
#include "test_render.h"

namespace fastrt {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

Scene empty_scene() {
    Scene s;
    s.materials.resize(1);
    return s;
}

// A small deterministic generator for the randomised tests: [0, 1) and [-1, 1).
float next_unit(std::uint32_t& state) {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
}
float next_unit_signed(std::uint32_t& state) {
    return 2.0f * next_unit(state) - 1.0f;
}

TEST(AccelCylinder, HitIsOnTheSurfaceWithARadialNormal) {
    Scene s = empty_scene();
    s.cylinders.push_back(Cylinder{DVec3(0, 0, 5), Vec3(0, 2, 0), 1.0f, 0});
    const Accel accel(s);
    EXPECT_TRUE(accel.has_embree_scene());
    Hit hit;
    ASSERT_TRUE(accel.intersect(Ray{Vec3(0, 1, 0), Vec3(0, 0, 1)}, kInf, hit));
    EXPECT_NEAR(hit.t, 4.0f, 1e-5f);
    EXPECT_NEAR(hit.geometric_normal.z, -1.0f, 1e-6f);
    EXPECT_EQ(hit.shading_normal, hit.geometric_normal);
    EXPECT_EQ(hit.color, Vec3(1.0f));
    // An oblique hit: exactly on the shell, the normal perpendicular to the axis.
    const Ray oblique{Vec3(0.3f, 0.2f, 0), glm::normalize(Vec3(0.1f, 0.3f, 1))};
    ASSERT_TRUE(accel.intersect(oblique, kInf, hit));
    EXPECT_NEAR(std::hypot(hit.position.x, hit.position.z - 5.0f), 1.0f, 1e-6f);
    EXPECT_EQ(hit.geometric_normal.y, 0.0f);
    EXPECT_NEAR(glm::length(hit.geometric_normal), 1.0f, 1e-6f);
    // Above the end: nothing.
    EXPECT_FALSE(accel.intersect(Ray{Vec3(0, 2.1f, 0), Vec3(0, 0, 1)}, kInf, hit));
    EXPECT_FALSE(accel.occluded(Ray{Vec3(0, 2.1f, 0), Vec3(0, 0, 1)}, kInf));
}

TEST(AccelCylinder, BoundsKeepTheExtremePoints) {
    // A tilted cylinder: rays at the silhouette's extreme points and at the rims must still
    // reach the intersection code through the BVH.
    Scene s = empty_scene();
    const DVec3 base(1, -1, 4);
    const Vec3 axis(1, 2, 0.5f);
    s.cylinders.push_back(Cylinder{base, axis, 0.5f, 0});
    const Accel accel(s);
    const glm::dvec3 a = glm::normalize(glm::dvec3(axis));
    // The rim points farthest along +x and -x: the radial direction nearest the x axis.
    glm::dvec3 radial = glm::dvec3(1, 0, 0) - a.x * a;
    radial = glm::normalize(radial);
    for (const double h : {1e-4, 0.5, 1.0 - 1e-4}) {
        for (const double side : {1.0, -1.0}) {
            const glm::dvec3 p =
                glm::dvec3(base) + h * glm::dvec3(axis) + side * 0.5 * (1.0 - 1e-5) * radial;
            const Ray ray{Vec3(p.x, p.y, -3.0), Vec3(0, 0, 1)};
            Hit hit;
            EXPECT_TRUE(accel.intersect(ray, kInf, hit)) << h << " " << side;
        }
    }
}

// A cylinder of radius 1e6 used as ground, and one of radius 1e-4: hits lie on the surface,
// and shadow rays leaving them (offset as the integrator does) never hit the shell again.
TEST(AccelCylinder, HugeAndTinyCylindersHaveNoAcne) {
    struct Case {
        Cylinder c;
        Vec3 origin;  // above the top line, looking down at it
        float scale;  // of the surface near the hit
    };
    const Case cases[] = {
        {Cylinder{DVec3(0, -1e6f, -5e5f), Vec3(0, 0, 1e6f), 1e6f, 0}, Vec3(0.3f, 2, 0.7f), 1.0f},
        {Cylinder{DVec3(0, -1e-4f, -1e-3f), Vec3(0, 0, 2e-3f), 1e-4f, 0}, Vec3(1e-5f, 2e-4f, 0),
         1e-4f},
    };
    for (const Case& k : cases) {
        Scene s = empty_scene();
        s.cylinders.push_back(k.c);
        const Accel accel(s);
        std::uint32_t state = 3;
        for (int i = 0; i < 200; ++i) {
            const Vec3 target(k.scale * (next_unit_signed(state) * 0.5f), 0.0f,
                              k.scale * next_unit_signed(state));
            const Ray ray{k.origin, glm::normalize(target - k.origin)};
            Hit hit;
            ASSERT_TRUE(accel.intersect(ray, kInf, hit)) << i;
            const glm::dvec3 axis_point(0.0, k.c.base.y, hit.position.z);
            EXPECT_NEAR(glm::length(glm::dvec3(hit.position) - axis_point), k.c.radius,
                        1e-6 * k.scale + 1e-12 * k.c.radius);
            const Vec3 from = offset_ray_origin(hit.position, hit.geometric_normal);
            Vec3 d(next_unit_signed(state), next_unit_signed(state), next_unit_signed(state));
            if (glm::dot(d, hit.geometric_normal) < 0.0f) d = -d;
            if (glm::length(d) < 1e-3f) continue;
            EXPECT_FALSE(accel.occluded(Ray{from, glm::normalize(d)}, kInf)) << i;
        }
    }
}

TEST(AccelRing, TwoSidedWithAHole) {
    Scene s = empty_scene();
    s.rings.push_back(Ring{DVec3(0, 0, 0), Vec3(0, 1, 0), 0.5f, 1.0f, 0});
    const Accel accel(s);
    EXPECT_TRUE(accel.has_embree_scene());
    Hit hit;
    ASSERT_TRUE(accel.intersect(Ray{Vec3(0.7f, 3, 0.2f), Vec3(0, -1, 0)}, kInf, hit));
    EXPECT_NEAR(hit.t, 3.0f, 1e-6f);
    EXPECT_EQ(hit.position.y, 0.0f);
    EXPECT_EQ(hit.geometric_normal, Vec3(0, 1, 0));
    ASSERT_TRUE(accel.intersect(Ray{Vec3(0, -2, -0.9f), Vec3(0, 1, 0)}, kInf, hit));
    EXPECT_NEAR(hit.t, 2.0f, 1e-6f);
    EXPECT_FALSE(accel.intersect(Ray{Vec3(0.1f, 3, 0.2f), Vec3(0, -1, 0)}, kInf, hit));  // hole
    EXPECT_FALSE(accel.intersect(Ray{Vec3(-5, 0, 0.7f), Vec3(1, 0, 0)}, kInf, hit));     // in plane
    // Oblique, far from the flat box's centre.
    const Ray oblique{Vec3(-3, 1, 0.8f), glm::normalize(Vec3(3, -1, 0))};
    ASSERT_TRUE(accel.intersect(oblique, kInf, hit));
    EXPECT_EQ(hit.position.y, 0.0f);
    EXPECT_NEAR(hit.position.x, 0.0f, 1e-5f);
}

TEST(AccelInfiniteCylinder, AnalyticWithoutEmbree) {
    Scene s = empty_scene();
    s.infinite_cylinders.push_back(InfiniteCylinder{DVec3(0, 0, 5), Vec3(1, 0, 0), 1.0f, 0});
    const Accel accel(s);
    EXPECT_FALSE(accel.has_embree_scene());
    Hit hit;
    for (const float x : {1e4f, -1e4f, 0.0f}) {  // on both sides of the axis point
        ASSERT_TRUE(accel.intersect(Ray{Vec3(x, 0, 0), Vec3(0, 0, 1)}, kInf, hit)) << x;
        EXPECT_NEAR(hit.t, 4.0f, 1e-5f);
        EXPECT_NEAR(hit.geometric_normal.z, -1.0f, 1e-6f);
        EXPECT_EQ(hit.geometric_normal.x, 0.0f);
        EXPECT_NEAR(hit.position.x, x, 1e-3f);
    }
    // From inside: the far wall; along the axis: nothing.
    ASSERT_TRUE(accel.intersect(Ray{Vec3(0, 0, 5), Vec3(0, 1, 0)}, kInf, hit));
    EXPECT_NEAR(hit.t, 1.0f, 1e-6f);
    EXPECT_FALSE(accel.intersect(Ray{Vec3(0, 0.5f, 5), Vec3(1, 0, 0)}, kInf, hit));
    EXPECT_FALSE(accel.intersect(Ray{Vec3(1e4f, 0, 0), Vec3(0, 0, 1)}, 3.9f, hit));
    EXPECT_FALSE(accel.occluded(Ray{Vec3(1e4f, 0, 0), Vec3(0, 0, 1)}, 3.9f));
    EXPECT_TRUE(accel.occluded(Ray{Vec3(1e4f, 0, 0), Vec3(0, 0, 1)}, 4.1f));
}

TEST(AccelTachyonShapes, OccludedAgreesWithIntersect) {
    Scene s = empty_scene();
    s.cylinders.push_back(Cylinder{DVec3(-1, -1, 0), Vec3(0.5f, 2, 0.3f), 0.6f, 0});
    s.cylinders.push_back(Cylinder{DVec3(1, 0, 1), Vec3(0, 0, 1.5f), 0.3f, 0});
    s.rings.push_back(Ring{DVec3(0, 1, 0), glm::normalize(Vec3(0.2f, 1, 0.1f)), 0.4f, 1.2f, 0});
    s.infinite_cylinders.push_back(
        InfiniteCylinder{DVec3(0, -2, 0), glm::normalize(Vec3(1, 0, 1)), 0.25f, 0});
    const Accel accel(s);
    std::uint32_t state = 7;
    int hits = 0;
    for (int i = 0; i < 4000; ++i) {
        const Vec3 o(6 * next_unit(state) - 3, 6 * next_unit(state) - 3, 6 * next_unit(state) - 3);
        Vec3 d(2 * next_unit(state) - 1, 2 * next_unit(state) - 1, 2 * next_unit(state) - 1);
        if (glm::length(d) < 1e-3f) continue;
        d = glm::normalize(d);
        const float t_max = 1.0f + 5.0f * next_unit(state);
        Hit hit;
        const bool found = accel.intersect(Ray{o, d}, t_max, hit);
        ASSERT_EQ(found, accel.occluded(Ray{o, d}, t_max)) << i;
        if (!found) continue;
        ++hits;
        EXPECT_GT(hit.t, 0.0f);
        EXPECT_LT(hit.t, t_max);
        EXPECT_NEAR(glm::length(hit.geometric_normal), 1.0f, 1e-5f);
        EXPECT_LT(glm::length(hit.position - (o + hit.t * d)), 1e-4f);
    }
    EXPECT_GT(hits, 200);
}

TEST(AccelVertexColors, InterpolatedAndResetForOtherShapes) {
    Scene s = empty_scene();
    Mesh m;
    m.positions = {DVec3(0, 0, 5), DVec3(1, 0, 5), DVec3(0, 1, 5)};
    m.triangles = {UVec3(0, 1, 2)};
    m.colors = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
    s.meshes.push_back(m);
    s.spheres.push_back(Sphere{DVec3(5, 0, 5), 1.0f, 0});
    const Accel accel(s);
    Hit hit;
    ASSERT_TRUE(accel.intersect(Ray{Vec3(0.25f, 0.5f, 0), Vec3(0, 0, 1)}, kInf, hit));
    EXPECT_NEAR(hit.color.r, 0.25f, 1e-5f);
    EXPECT_NEAR(hit.color.g, 0.25f, 1e-5f);
    EXPECT_NEAR(hit.color.b, 0.5f, 1e-5f);
    // The same Hit reused for the sphere: back to white.
    ASSERT_TRUE(accel.intersect(Ray{Vec3(5, 0, 0), Vec3(0, 0, 1)}, kInf, hit));
    EXPECT_EQ(hit.color, Vec3(1.0f));
    s.meshes[0].colors.clear();
    const Accel plain(s);
    ASSERT_TRUE(plain.intersect(Ray{Vec3(0.25f, 0.5f, 0), Vec3(0, 0, 1)}, kInf, hit));
    EXPECT_EQ(hit.color, Vec3(1.0f));
}

TEST(ScenePlanTachyon, CylindersAndRingsNeedEmbreeInfiniteCylindersAreAnalytic) {
    Scene s = empty_scene();
    s.infinite_cylinders.push_back(InfiniteCylinder{});
    ScenePlan plan = make_scene_plan(s, s.settings);
    EXPECT_FALSE(plan.embree);
    EXPECT_EQ(plan.analytic_cylinders, 1);
    EXPECT_NE(plan.describe().find("none (no spheres, meshes, cylinders or rings), 0 analytic "
                                   "plane(s), 1 analytic infinite cylinder(s)"),
              std::string::npos)
        << plan.describe();
    s.rings.push_back(Ring{});
    EXPECT_TRUE(make_scene_plan(s, s.settings).embree);
    s.rings.clear();
    s.cylinders.push_back(Cylinder{});
    plan = make_scene_plan(s, s.settings);
    EXPECT_TRUE(plan.embree);
    EXPECT_NE(plan.describe().find("Embree BVH"), std::string::npos);
    // A mirror cylinder turns secondary rays on.
    Material mirror;
    mirror.reflect = 0.5f;
    s.materials.push_back(mirror);
    s.cylinders[0].material = 1;
    EXPECT_TRUE(make_scene_plan(s, s.settings).secondary_rays);
}

Camera camera_along_z() {
    Camera cam;
    cam.position = Vec3(1, 2, 3);
    cam.look_at = Vec3(1, 2, 13);
    cam.fov_deg = 60.0f;
    return cam;
}

TEST(CameraProjection, DefaultPathIsTheOriginalArithmetic) {
    const Camera cam = camera_along_z();
    const CameraModel model(cam, 64, 48);
    const Vec3 forward(glm::normalize(cam.look_at - cam.position));
    const Vec3 right = glm::normalize(glm::cross(cam.up, forward));
    const Vec3 up = glm::cross(forward, right);
    const float half_height = std::tan(0.5f * cam.fov_deg * kPi / 180.0f);
    const Vec3 r = right * (half_height * (64.0f / 48.0f));
    const Vec3 u = up * half_height;
    for (const float x : {0.0f, 13.5f, 64.0f}) {
        for (const float y : {0.0f, 30.25f, 48.0f}) {
            const float sx = 2.0f * x * (1.0f / 64.0f) - 1.0f;
            const float sy = 1.0f - 2.0f * y * (1.0f / 48.0f);
            const Ray ray = model.generate(x, y);
            EXPECT_EQ(ray.dir, glm::normalize(forward + sx * r + sy * u));
            EXPECT_EQ(ray.origin, Vec3(cam.position));
        }
    }
}

TEST(CameraProjection, FrustumEqualToTheFovWindowGivesTheSameRays) {
    Camera cam = camera_along_z();
    const CameraModel plain(cam, 64, 48);
    const float h = std::tan(0.5f * cam.fov_deg * kPi / 180.0f);
    cam.use_frustum = true;
    cam.frustum_left = -h * 64.0f / 48.0f;
    cam.frustum_right = h * 64.0f / 48.0f;
    cam.frustum_bottom = -h;
    cam.frustum_top = h;
    const CameraModel framed(cam, 64, 48);
    for (const float x : {0.0f, 7.25f, 32.0f, 64.0f}) {
        for (const float y : {0.0f, 20.5f, 48.0f}) {
            const Ray a = plain.generate(x, y);
            const Ray b = framed.generate(x, y);
            EXPECT_EQ(a.origin, b.origin);
            EXPECT_LT(glm::length(a.dir - b.dir), 1e-6f) << x << " " << y;
        }
    }
}

TEST(CameraProjection, SampleOffsetShiftsEverySampleByThatManyPixels) {
    // The Tachyon reader uses (+0.5, -0.5): Tachyon's pixels sit half a pixel right and up.
    Camera cam = camera_along_z();
    const CameraModel plain(cam, 64, 48);
    cam.sample_offset_x = 0.5f;
    cam.sample_offset_y = -0.5f;
    const CameraModel shifted(cam, 64, 48);
    for (const float x : {0.5f, 7.25f, 32.0f}) {
        for (const float y : {0.5f, 20.5f, 47.5f}) {
            const Ray a = plain.generate(x + 0.5f, y - 0.5f);
            const Ray b = shifted.generate(x, y);
            EXPECT_EQ(a.origin, b.origin);
            EXPECT_EQ(a.dir, b.dir) << x << " " << y;
        }
    }
}

TEST(CameraProjection, AsymmetricPerspectiveFrustum) {
    Camera cam = camera_along_z();
    cam.use_frustum = true;
    cam.frustum_left = 0.1f;
    cam.frustum_right = 0.5f;
    cam.frustum_bottom = -0.2f;
    cam.frustum_top = 0.3f;
    const CameraModel model(cam, 40, 50);
    // Top-left pixel corner: left and top; bottom-right: right and bottom (z is forward, the
    // camera's right is +x, its up +y).
    const Ray tl = model.generate(0, 0);
    EXPECT_LT(glm::length(tl.dir - glm::normalize(Vec3(0.1f, 0.3f, 1))), 1e-6f);
    const Ray br = model.generate(40, 50);
    EXPECT_LT(glm::length(br.dir - glm::normalize(Vec3(0.5f, -0.2f, 1))), 1e-6f);
    EXPECT_EQ(br.origin, Vec3(cam.position));
}

TEST(CameraProjection, OrthographicRaysAreParallelAndSpanTheWindow) {
    Camera cam = camera_along_z();
    cam.projection = Projection::Orthographic;
    cam.use_frustum = true;
    cam.frustum_left = -4.0f;
    cam.frustum_right = 2.0f;
    cam.frustum_bottom = -1.0f;
    cam.frustum_top = 3.0f;
    const CameraModel model(cam, 60, 40);
    for (const float x : {0.0f, 15.0f, 60.0f}) {
        for (const float y : {0.0f, 10.0f, 40.0f}) {
            const Ray ray = model.generate(x, y);
            EXPECT_EQ(ray.dir, Vec3(0, 0, 1));
            EXPECT_EQ(ray.origin.z, cam.position.z);  // the window lies around the eye
            EXPECT_NEAR(ray.origin.x, 1.0f - 4.0f + 6.0f * x / 60.0f, 1e-6f);
            EXPECT_NEAR(ray.origin.y, 2.0f + 3.0f - 4.0f * y / 40.0f, 1e-6f);
        }
    }
    // Without a frustum: the perspective window at the look_at distance (10 here).
    cam.use_frustum = false;
    const CameraModel fov(cam, 60, 40);
    const float h = 10.0f * std::tan(0.5f * cam.fov_deg * kPi / 180.0f);
    EXPECT_NEAR(fov.generate(0, 0).origin.y - cam.position.y, h, 1e-5f);
    EXPECT_NEAR(fov.generate(60, 40).origin.x - cam.position.x, 1.5f * h, 1e-5f);
    EXPECT_EQ(fov.generate(60, 40).dir, Vec3(0, 0, 1));
}

// A cylinder, a ring and an infinite cylinder rendered with the camera far from the world
// origin: the camera-relative shift (RenderContext) must move every kind, so each still shows
// where it should.
TEST(RenderTachyonShapes, EachShapeAppearsWhereItShould) {
    for (const DVec3 shift : {DVec3(0), DVec3(1e4f, -2e4f, 3e4f)}) {
        Scene s = empty_scene();
        s.width = 32;
        s.height = 32;
        s.background = Vec3(0);
        s.ambient = Vec3(1);
        s.camera.position = shift + DVec3(0, 0, -10);
        s.camera.look_at = shift;
        s.camera.projection = Projection::Orthographic;
        s.camera.use_frustum = true;
        s.camera.frustum_left = s.camera.frustum_bottom = -4.0f;
        s.camera.frustum_right = s.camera.frustum_top = 4.0f;
        // Left column: a vertical cylinder; right: a ring facing the camera; along the
        // bottom: an infinite horizontal cylinder.
        s.cylinders.push_back(Cylinder{shift + DVec3(-2.5f, -1, 0), Vec3(0, 4, 0), 0.5f, 0});
        s.rings.push_back(Ring{shift + DVec3(2, 1, 0), Vec3(0, 0, -1), 0.5f, 1.5f, 0});
        s.infinite_cylinders.push_back(
            InfiniteCylinder{shift + DVec3(0, -3, 0), Vec3(1, 0, 0), 0.5f, 0});
        RenderSettings settings = s.settings;
        settings.adaptive_aa = false;
        settings.aa_samples = 1;
        const testing::Render r = testing::render(s, settings, 1, 8);
        // World (x, y) on the window -> pixel.
        const auto at = [&](float x, float y) {
            const int px = static_cast<int>((x + 4.0f) / 8.0f * 32.0f);
            const int py = static_cast<int>((4.0f - y) / 8.0f * 32.0f);
            return r.image.pixels[static_cast<std::size_t>(py * 32 + px)];
        };
        EXPECT_GT(max_component(at(-2.5f, 1.0f)), 0.0f) << "cylinder";
        EXPECT_GT(max_component(at(2.0f + 1.0f, 1.0f)), 0.0f) << "ring";
        EXPECT_EQ(max_component(at(2.0f, 1.0f)), 0.0f) << "ring hole";
        for (const float x : {-3.5f, 0.5f, 3.5f}) {
            EXPECT_GT(max_component(at(x, -3.0f)), 0.0f) << "infinite cylinder at " << x;
        }
        EXPECT_EQ(max_component(at(0.0f, 2.0f)), 0.0f) << "empty space";
    }
}

using testing::parse;
using testing::parse_error;

TEST(SceneLoaderTachyon, ShapesCameraAndColors) {
    const Scene s = parse(R"({
      "camera": {"projection": "orthographic", "frustum": [-2, 3, -1, 0.5]},
      "materials": {"red": {"diffuse": [1, 0, 0]}},
      "objects": [
        {"type": "cylinder", "base": [1, 2, 3], "axis": [0, 0, 4], "radius": 0.5,
         "material": "red"},
        {"type": "infinite_cylinder", "point": [0, 1, 0], "axis": [0, 0, 2], "radius": 2},
        {"type": "ring", "center": [0, 0, 1], "normal": [0, 3, 0], "inner": 0.25, "outer": 1},
        {"type": "ring", "center": [0, 0, 1], "normal": [1, 0, 0], "outer": 2},
        {"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2],
         "colors": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
      ]})");
    EXPECT_EQ(s.camera.projection, Projection::Orthographic);
    EXPECT_TRUE(s.camera.use_frustum);
    EXPECT_EQ(s.camera.frustum_left, -2.0f);
    EXPECT_EQ(s.camera.frustum_right, 3.0f);
    EXPECT_EQ(s.camera.frustum_bottom, -1.0f);
    EXPECT_EQ(s.camera.frustum_top, 0.5f);
    ASSERT_EQ(s.cylinders.size(), 1u);
    EXPECT_EQ(s.cylinders[0].base, DVec3(1, 2, 3));
    EXPECT_EQ(s.cylinders[0].axis, Vec3(0, 0, 4));  // not normalised: it is the length too
    EXPECT_EQ(s.cylinders[0].radius, 0.5f);
    EXPECT_EQ(s.cylinders[0].material, 1u);
    ASSERT_EQ(s.infinite_cylinders.size(), 1u);
    EXPECT_EQ(s.infinite_cylinders[0].axis, Vec3(0, 0, 1));
    EXPECT_EQ(s.infinite_cylinders[0].radius, 2.0f);
    ASSERT_EQ(s.rings.size(), 2u);
    EXPECT_EQ(s.rings[0].normal, Vec3(0, 1, 0));
    EXPECT_EQ(s.rings[0].inner, 0.25f);
    EXPECT_EQ(s.rings[0].outer, 1.0f);
    EXPECT_EQ(s.rings[1].inner, 0.0f);
    ASSERT_EQ(s.meshes.size(), 1u);
    ASSERT_EQ(s.meshes[0].colors.size(), 3u);
    EXPECT_EQ(s.meshes[0].colors[2], Vec3(0, 0, 1));
    // Defaults: perspective, no frustum.
    const Scene d = parse("{}");
    EXPECT_EQ(d.camera.projection, Projection::Perspective);
    EXPECT_FALSE(d.camera.use_frustum);
}

TEST(SceneLoaderTachyon, ErrorsNameThePath) {
    EXPECT_EQ(parse_error(R"({"objects": [{"type": "cylinder", "base": [0, 0, 0],
                                           "axis": [0, 1, 0], "radius": -1}]})"),
              "scene.json: objects[0].radius: must be in [0, 1e+17], got -1");
    EXPECT_EQ(parse_error(R"({"objects": [{"type": "infinite_cylinder", "point": [0, 0, 0],
                                           "axis": [0, 0, 0], "radius": 1}]})"),
              "scene.json: objects[0].axis: must be non-zero, got [0, 0, 0]");
    EXPECT_EQ(parse_error(R"({"objects": [{"type": "ring", "center": [0, 0, 0],
                                           "normal": [0, 1, 0], "inner": -0.5, "outer": 1}]})"),
              "scene.json: objects[0].inner: must be in [0, 1e+17], got -0.5");
    EXPECT_EQ(parse_error(R"({"objects": [{"type": "ring", "center": [0, 0, 0],
                                           "normal": [0, 1, 0]}]})"),
              "scene.json: objects[0]: missing required field \"outer\"");
    EXPECT_EQ(parse_error(R"({"camera": {"frustum": [-1, 1, 2, 2]}})"),
              "scene.json: camera.frustum[3]: top must be > bottom (2), got 2");
    EXPECT_EQ(parse_error(R"({"camera": {"frustum": [-1, 1, "a", 2]}})"),
              "scene.json: camera.frustum[2]: expected a number, got string");
    EXPECT_EQ(parse_error(R"({"objects": [{"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0],
        [0, 1, 0]], "indices": [0, 1, 2], "colors": [[1, 0, 0]]}]})"),
              "scene.json: objects[0].colors: expected 3 colors (one per position), got 1");
    // A ring with outer == inner is legal (and invisible but for its rim).
    EXPECT_EQ(parse_error(R"({"objects": [{"type": "ring", "center": [0, 0, 0],
                                           "normal": [0, 1, 0], "inner": 1, "outer": 1}]})"),
              "no error");
}

}  // namespace
}  // namespace fastrt
