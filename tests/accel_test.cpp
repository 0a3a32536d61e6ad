#include "common/render/accel.h"
#include "common/render/sphere_intersection.h"

#include <cmath>
#include <optional>

#include <gtest/gtest.h>

namespace fastrt {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

Scene scene_with_sphere(DVec3 c, float r) {
    Scene s;
    s.materials.resize(1);
    s.spheres.push_back(Sphere{c, r, 0});
    return s;
}

// The nearest hit of `ray` in a fresh Accel over `s`, or none.
std::optional<Hit> first_hit(const Scene& s, const Ray& ray) {
    const Accel accel(s);
    Hit hit;
    if (!accel.intersect(ray, kInf, hit)) return std::nullopt;
    return hit;
}

TEST(Accel, SphereFromOutsideHitsNearSide) {
    const std::optional<Hit> hit =
        first_hit(scene_with_sphere(DVec3(0, 0, 5), 1.0f), Ray{Vec3(0), Vec3(0, 0, 1)});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 4.0f, 1e-5f);
    EXPECT_NEAR(hit->position.z, 4.0f, 1e-5f);
    EXPECT_NEAR(hit->geometric_normal.z, -1.0f, 1e-6f);
}

TEST(Accel, SphereFromInsideHitsFarSide) {
    const std::optional<Hit> hit =
        first_hit(scene_with_sphere(DVec3(0, 0, 0), 2.0f), Ray{Vec3(0), Vec3(1, 0, 0)});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 2.0f, 1e-5f);
    EXPECT_NEAR(hit->geometric_normal.x, 1.0f, 1e-6f);  // outward, whichever side we came from
}

TEST(Accel, SphereMissAndTangent) {
    const Scene s = scene_with_sphere(DVec3(0, 0, 5), 1.0f);
    const Accel accel(s);
    Hit hit;
    EXPECT_FALSE(accel.intersect(Ray{Vec3(0, 1.01f, 0), Vec3(0, 0, 1)}, kInf, hit));
    // A ray that grazes the silhouette: either outcome is legal, but a hit must lie on it.
    if (accel.intersect(Ray{Vec3(0, 1.0f, 0), Vec3(0, 0, 1)}, kInf, hit)) {
        EXPECT_NEAR(glm::length(hit.position - Vec3(0, 0, 5)), 1.0f, 1e-4f);
        EXPECT_NEAR(hit.position.z, 5.0f, 1e-2f);
    }
    EXPECT_FALSE(accel.intersect(Ray{Vec3(0), Vec3(0, 0, -1)}, kInf, hit));  // behind
}

TEST(Accel, RespectsTMax) {
    const Scene s = scene_with_sphere(DVec3(0, 0, 5), 1.0f);
    const Accel accel(s);
    Hit hit;
    EXPECT_FALSE(accel.intersect(Ray{Vec3(0), Vec3(0, 0, 1)}, 3.9f, hit));
    EXPECT_FALSE(accel.occluded(Ray{Vec3(0), Vec3(0, 0, 1)}, 3.9f));
    EXPECT_TRUE(accel.occluded(Ray{Vec3(0), Vec3(0, 0, 1)}, 4.1f));
}

// One triangle across the z axis in the plane z = 3.
Mesh triangle_at_z3() {
    Mesh m;
    m.positions = {DVec3(-1, -1, 3), DVec3(1, -1, 3), DVec3(0, 1, 3)};
    m.triangles = {UVec3(0, 1, 2)};
    return m;
}

Scene scene_with_mesh(const Mesh& m) {
    Scene s;
    s.materials.resize(1);
    s.meshes.push_back(m);
    return s;
}

TEST(Accel, TriangleHitInsideAndMissOutside) {
    const Scene s = scene_with_mesh(triangle_at_z3());
    const Accel accel(s);
    Hit hit;
    ASSERT_TRUE(accel.intersect(Ray{Vec3(0), Vec3(0, 0, 1)}, kInf, hit));
    EXPECT_NEAR(hit.t, 3.0f, 1e-5f);
    EXPECT_NEAR(hit.position.z, 3.0f, 1e-6f);
    EXPECT_NEAR(std::fabs(hit.geometric_normal.z), 1.0f, 1e-6f);
    // Back side hits too (no culling).
    ASSERT_TRUE(accel.intersect(Ray{Vec3(0, 0, 6), Vec3(0, 0, -1)}, kInf, hit));
    EXPECT_NEAR(hit.t, 3.0f, 1e-5f);
    EXPECT_FALSE(accel.intersect(Ray{Vec3(2, 0, 0), Vec3(0, 0, 1)}, kInf, hit));
    // Parallel to the triangle's plane: no hit.
    EXPECT_FALSE(accel.intersect(Ray{Vec3(-5, 0, 3), Vec3(1, 0, 0)}, kInf, hit));
}

// The index buffer is the scene's own array (shared, not copied): a mesh with no triangles has
// none to share and is left out, the others still hit.
TEST(Accel, AnEmptyMeshBesideAFullOneIsLeftOut) {
    Scene s = scene_with_mesh(triangle_at_z3());
    s.meshes.insert(s.meshes.begin(), Mesh{});
    const Accel accel(s);
    Hit hit;
    ASSERT_TRUE(accel.intersect(Ray{Vec3(0), Vec3(0, 0, 1)}, kInf, hit));
    EXPECT_NEAR(hit.t, 3.0f, 1e-5f);
}

// Embree's memory monitor: what the built BVH holds, the most it held while building, and
// nothing for a scene without Embree geometry.
TEST(Accel, ReportsEmbreeBytes) {
    Scene s;
    s.materials.resize(1);
    for (int i = 0; i < 1000; ++i) s.spheres.push_back(Sphere{DVec3(i, 0, 5), 0.4f, 0});
    const Accel accel(s);
    EXPECT_GT(accel.embree_bytes(), 1000u * 8u);  // at least a reference a sphere
    EXPECT_GE(accel.embree_peak_bytes(), accel.embree_bytes());
    Scene planes_only;
    planes_only.materials.resize(1);
    planes_only.planes.push_back(Plane{});
    const Accel none(planes_only);
    EXPECT_FALSE(none.has_embree_scene());
    EXPECT_EQ(none.embree_bytes(), 0u);
}

TEST(Accel, SmoothNormalsAreInterpolated) {
    Mesh m = triangle_at_z3();
    const Vec3 tilted = glm::normalize(Vec3(1, 0, -1));
    m.normals = {tilted, tilted, tilted};
    const std::optional<Hit> hit = first_hit(scene_with_mesh(m), Ray{Vec3(0), Vec3(0, 0, 1)});
    ASSERT_TRUE(hit);
    // The shading normal stays on the geometric normal's side, whichever way that faces.
    EXPECT_GT(glm::dot(hit->shading_normal, hit->geometric_normal), 0.0f);
    EXPECT_NEAR(std::fabs(hit->shading_normal.x), tilted.x, 1e-5f);
}

TEST(Accel, PlaneBothSidesAndParallel) {
    Scene s;
    s.materials.resize(1);
    s.planes.push_back(Plane{DVec3(0, -1, 0), Vec3(0, 1, 0), 0});
    const Accel accel(s);
    EXPECT_FALSE(accel.has_embree_scene());  // planes alone need no BVH
    Hit hit;
    ASSERT_TRUE(accel.intersect(Ray{Vec3(0), glm::normalize(Vec3(0, -1, 1))}, kInf, hit));
    EXPECT_NEAR(hit.position.y, -1.0f, 1e-6f);
    EXPECT_NEAR(hit.t, std::sqrt(2.0f), 1e-5f);
    ASSERT_TRUE(accel.intersect(Ray{Vec3(0, -3, 0), Vec3(0, 1, 0)}, kInf, hit));  // from below
    EXPECT_NEAR(hit.t, 2.0f, 1e-6f);
    EXPECT_FALSE(accel.intersect(Ray{Vec3(0), Vec3(1, 0, 0)}, kInf, hit));  // parallel
    EXPECT_FALSE(accel.intersect(Ray{Vec3(0), Vec3(0, 1, 0)}, kInf, hit));  // away
    EXPECT_TRUE(accel.occluded(Ray{Vec3(0), Vec3(0, -1, 0)}, 2.0f));
    EXPECT_FALSE(accel.occluded(Ray{Vec3(0), Vec3(0, -1, 0)}, 0.5f));
}

TEST(Accel, NearestOfPlaneAndSphereWins) {
    Scene s = scene_with_sphere(DVec3(0, 0, 5), 1.0f);
    s.planes.push_back(Plane{DVec3(0, 0, 2), Vec3(0, 0, 1), 0});
    const std::optional<Hit> hit = first_hit(s, Ray{Vec3(0), Vec3(0, 0, 1)});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 2.0f, 1e-6f);
}

TEST(RayOffset, MovesAlongNormalByScaleOfPosition) {
    const Vec3 n(0, 1, 0);
    for (float mag : {0.0f, 1e-3f, 1.0f, 1e3f, 1e5f}) {
        const Vec3 p(mag, mag, -mag);
        const Vec3 q = offset_ray_origin(p, n);
        EXPECT_GT(q.y, p.y) << mag;
        EXPECT_EQ(q.x, p.x);
        EXPECT_EQ(q.z, p.z);
        // A few hundred ULPs of |p|, or a tiny absolute step near the origin.
        EXPECT_LT(q.y - p.y, std::max(1e-4f, mag * 1e-4f)) << mag;
    }
}

}  // namespace
}  // namespace fastrt

namespace fastrt {
namespace {

// The robust formula against exact answers where the textbook one loses every digit.
TEST(SphereIntersection, AccurateForHugeTinyAndFarSpheres) {
    using glm::dvec3;
    constexpr double kFar = std::numeric_limits<double>::infinity();
    // Radius 1e6, centre 1e6 below the origin: a ray straight down from 1e-3 above the top.
    // Double precision at 1e6 is 1.2e-10, so that is the accuracy; the textbook formula in
    // float gets |f|^2 - r^2 wrong by about 6e4 here.
    EXPECT_NEAR(
        intersect_sphere(dvec3(0, 1e-3, 0), dvec3(0, -1, 0), dvec3(0, -1e6, 0), 1e6, 0, kFar), 1e-3,
        1e-9);
    // Straight up from just above it: no hit (the near root is behind the origin).
    EXPECT_LT(intersect_sphere(dvec3(0, 1e-6, 0), dvec3(0, 1, 0), dvec3(0, -1e6, 0), 1e6, 0, kFar),
              0.0);
    // Radius 1e-5 from 5e-5 away.
    EXPECT_NEAR(intersect_sphere(dvec3(0, 0, -5e-5), dvec3(0, 0, 1), dvec3(0), 1e-5, 0, kFar), 4e-5,
                1e-18);
    // A unit sphere 1e7 away.
    EXPECT_NEAR(intersect_sphere(dvec3(0), dvec3(0, 0, 1), dvec3(0, 0, 1e7), 1.0, 0, kFar),
                1e7 - 1.0, 1e-7);
    // From inside: the far side. Missing by a hair: no hit.
    EXPECT_NEAR(intersect_sphere(dvec3(0), dvec3(1, 0, 0), dvec3(0), 2.0, 0, kFar), 2.0, 1e-15);
    EXPECT_LT(intersect_sphere(dvec3(0, 1.0 + 1e-9, -5), dvec3(0, 0, 1), dvec3(0), 1.0, 0, kFar),
              0.0);
    // t_max is respected.
    EXPECT_LT(intersect_sphere(dvec3(0, 0, -5), dvec3(0, 0, 1), dvec3(0), 1.0, 0, 3.9), 0.0);
}

}  // namespace
}  // namespace fastrt
