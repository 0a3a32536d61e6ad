// The stiff-scene suite (tests/scenes/stiff/, docs/robustness.md): scenes that break naive
// float arithmetic, each with a measured, automated check.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "common/image/image_metrics.h"
#include "common/scene/scene_loader.h"
#include "test_render.h"

namespace fastrt {
namespace {

using testing::render;
using testing::Render;

const std::string kStiff = std::string(FASTRT_SOURCE_DIR) + "/tests/scenes/stiff/";

float luminance(Vec3 c) {
    return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
}

void expect_finite(const Image& img) {
    for (const Vec3& p : img.pixels) {
        ASSERT_TRUE(all_finite(p));
        ASSERT_GE(std::min(p.x, std::min(p.y, p.z)), 0.0f);
    }
}

RenderSettings one_sample() {
    RenderSettings s;
    s.adaptive_aa = false;
    s.aa_samples = 1;
    return s;
}

// One sample per pixel, so each pixel is one primary ray's answer; none may be NaN or negative.
Render render_one_sample(const Scene& scene) {
    Render r = render(scene, one_sample(), 2, 16);
    expect_finite(r.image);
    return r;
}

// Of `checked` pixels (more than `at_least`, or the check saw too little to mean anything),
// none may be bad; both counts are recorded as test properties, pass or fail.
void expect_no_bad_pixels(const std::string& checked_name, int checked, int at_least,
                          const std::string& bad_name, int bad) {
    EXPECT_GT(checked, at_least);
    EXPECT_EQ(bad, 0) << "of " << checked << " " << checked_name;
    ::testing::Test::RecordProperty(checked_name, checked);
    ::testing::Test::RecordProperty(bad_name, bad);
}

// A ground sphere of radius 1e6 against the same ground as an exact plane: wherever the plane
// render is lit, the sphere render must be lit too. A dark speckle is a lit plane pixel whose
// sphere twin is much darker (the sphere's top deviates from the plane by < 1e-4 here).
TEST(StiffScenes, HugeGroundSphereHasNoShadowAcne) {
    const Scene sphere_ground = load_scene_file(kStiff + "big_ground_sphere.json");
    Scene plane_ground = sphere_ground;
    plane_ground.spheres.erase(plane_ground.spheres.begin());
    plane_ground.planes.push_back(
        Plane{DVec3(0.0f), Vec3(0, 1, 0), sphere_ground.spheres[0].material});
    const Render a = render_one_sample(sphere_ground);
    const Render b = render(plane_ground, one_sample(), 2, 16);
    int lit = 0, speckles = 0;
    for (std::size_t i = 0; i < a.image.pixels.size(); ++i) {
        const float want = luminance(b.image.pixels[i]);
        if (want < 0.3f) continue;  // shadowed, sky or ball: not the lit ground
        ++lit;
        if (luminance(a.image.pixels[i]) < 0.5f * want) ++speckles;
    }
    expect_no_bad_pixels("lit_pixels", lit, 5000, "speckles", speckles);
}

// r = 1e-5 seen from 5e-5: the disk must have the analytic size and be shaded smoothly.
TEST(StiffScenes, TinySphereSeenFromCloseIsARoundShadedDisk) {
    const Scene scene = load_scene_file(kStiff + "tiny_sphere.json");
    const Render r = render_one_sample(scene);
    int covered = 0;
    for (const Vec3& p : r.image.pixels) covered += luminance(p) > 0.0f ? 1 : 0;
    // Silhouette half-angle asin(r/d); image half-height tan(20 deg).
    const double d = 5e-5, radius = 1e-5;
    const double disk = std::tan(std::asin(radius / d)) / std::tan(20.0 * M_PI / 180.0) * 64.0;
    const double expected = M_PI * disk * disk;
    EXPECT_NEAR(covered, expected, 0.03 * expected);
    // Lit from the camera's side: brightest in the middle, darker towards the rim.
    const float centre = luminance(r.image.at(64, 64));
    EXPECT_GT(centre, 0.8f);
    EXPECT_GT(centre, luminance(r.image.at(64 + int(disk * 0.9), 64)));
    // Symmetric: the pixel-corner rays at (64 - k, 64) and (64 + k, 64) mirror each other.
    const RenderContext context(scene, one_sample());
    RayStats stats;
    for (int k = 1; k < 64; ++k) {
        const float left = luminance(context.sampler().corner(64 - k, 64, stats).radiance);
        const float right = luminance(context.sampler().corner(64 + k, 64, stats).radiance);
        EXPECT_NEAR(left, right, 1e-3f) << k;
    }
    RecordProperty("disk_pixels", covered);
}

// Every position of a scene moved by `t` (scene.h: the positions, in double).
Scene translated(Scene s, DVec3 t) {
    s.camera.position += t;
    s.camera.look_at += t;
    for (Sphere& x : s.spheres) x.center += t;
    for (Plane& x : s.planes) x.point += t;
    for (Cylinder& x : s.cylinders) x.base += t;
    for (InfiniteCylinder& x : s.infinite_cylinders) x.point += t;
    for (Ring& x : s.rings) x.center += t;
    for (Mesh& m : s.meshes) {
        for (DVec3& v : m.positions) v += t;
    }
    for (Light& l : s.lights) {
        l.position += t;
        l.corner += t;
    }
    return s;
}

// The stiff scenes and the default scene moved 1e5, 1e6 and 1e7 from the origin, by offsets
// that are not exact in float at that size (99998.9, 100000.01, 99999.7 at 1e5): the picture
// of each is its untranslated picture to 46 dB or better (docs/robustness.md, "Far from the
// origin", has the figures and tachyon-nox's for the same pairs).
// r = 1e-4 seen from 1e4: the hit distance, which Embree keeps as a float (exact to 6e-4 at
// 1e4, six radii), is refined in double before the hit point and normal are formed, so the disk
// is lit like the close one above: bright in the middle, darker at the rim, never dark inside.
TEST(StiffScenes, TinySphereFarAwayIsARoundShadedDisk) {
    const Scene scene = load_scene_file(kStiff + "tiny_far_sphere.json");
    const Render r = render_one_sample(scene);
    int covered = 0, dark = 0;
    const float ambient_only = 0.1f * 0.8f + 1e-3f;
    for (const Vec3& p : r.image.pixels) {
        const float l = luminance(p);
        covered += l > 0.0f ? 1 : 0;
        dark += l > 0.0f && l <= ambient_only ? 1 : 0;
    }
    // Silhouette half-angle asin(r/d); image half-height tan(fov / 2).
    const double half = std::tan(0.5 * 0.000004 * M_PI / 180.0);
    const double disk = std::tan(std::asin(1e-4 / 1e4)) / half * 64.0;
    const double expected = M_PI * disk * disk;
    EXPECT_NEAR(covered, expected, 0.05 * expected);
    EXPECT_LT(dark, covered / 20) << "pixels of the disk lit by the ambient term alone";
    const float centre = luminance(r.image.at(64, 64));
    EXPECT_GT(centre, 0.8f);
    EXPECT_GT(centre, luminance(r.image.at(64 + int(disk * 0.9), 64)));
    RecordProperty("disk_pixels", covered);
}

TEST(StiffScenes, ScenesFarFromTheOriginRenderLikeTheScenesAtTheOrigin) {
    std::vector<std::pair<std::string, Scene>> scenes;
    for (const char* name :
         {"big_ground_sphere", "tiny_sphere", "grazing_plane", "coplanar_triangles"}) {
        scenes.emplace_back(name, load_scene_file(kStiff + name + ".json"));
    }
    Scene near = load_default_scene();
    near.width = 160;
    near.height = 120;
    scenes.emplace_back("default", near);
    for (const auto& [name, scene] : scenes) {
        const Render a = render(scene, RenderSettings{}, 2, 16);
        for (const double size : {1e5, 1e6, 1e7}) {
            const Render b = render(translated(scene, DVec3(size - 1.1, size + 0.01, size - 0.3)),
                                    RenderSettings{}, 2, 16);
            expect_finite(b.image);
            const double psnr = compare_srgb8(b.image, a.image).psnr_db;
            EXPECT_GE(psnr, 46.0) << name << " moved by " << size;
            RecordProperty(name + "_psnr_db_at_" + std::to_string(int(std::log10(size))),
                           std::to_string(psnr));
        }
    }
}

TEST(StiffScenes, GrazingViewOfAPlaneIsLitEverywhere) {
    const Scene scene = load_scene_file(kStiff + "grazing_plane.json");
    const Render r = render_one_sample(scene);
    const float ambient_only = luminance(scene.ambient * scene.materials[1].diffuse);
    int plane = 0, dark = 0;
    for (const Vec3& p : r.image.pixels) {
        if (luminance(p) == 0.0f) continue;  // sky
        ++plane;
        if (luminance(p) <= ambient_only * 1.01f) ++dark;
    }
    expect_no_bad_pixels("plane_pixels", plane, 1000, "dark_pixels", dark);
}

// Seen from above, a floor of triangles that share edges must cover its square: no
// background (magenta) pixel may show through inside it, and the coplanar quad on top must
// not add noise (both have the same material, so the floor must be one flat colour).
TEST(StiffScenes, CoplanarTrianglesAreWatertightAndQuiet) {
    const Scene scene = load_scene_file(kStiff + "coplanar_triangles.json");
    const Render r = render_one_sample(scene);
    // The floor spans [-2, 2]^2 at distance 10 with a 20-degree field of view: its image is the
    // central 4 / (2 * 10 * tan 10deg) = 113% of the frame, so it fills every pixel.
    int holes = 0;
    float lo = 1e9f, hi = -1e9f;
    for (const Vec3& p : r.image.pixels) {
        if (p == scene.background) {
            ++holes;
            continue;
        }
        lo = std::min(lo, luminance(p));
        hi = std::max(hi, luminance(p));
    }
    EXPECT_EQ(holes, 0);
    // A point light straight above: shading varies smoothly with n.l, never pixel to pixel.
    EXPECT_LT(hi - lo, 0.05f);
    RecordProperty("holes", holes);
    RecordProperty("luminance_range", std::to_string(hi - lo));
}

// Degenerate but legal input: zero-area triangles, coincident vertices, a light inside a
// sphere, the camera inside a sphere, extreme intensities, 1x1 and 1xN images.
TEST(StiffScenes, DegenerateInputRendersFinite) {
    Scene s = load_default_scene();
    s.width = 1;
    s.height = 1;
    expect_finite(render(s, RenderSettings{}, 2, 1).image);
    s.width = 1;
    s.height = 37;
    expect_finite(render(s, RenderSettings{}, 2, 4).image);
    s.width = 53;
    s.height = 1;
    expect_finite(render(s, RenderSettings{}, 2, 4).image);

    Scene d = load_default_scene();
    d.width = 64;
    d.height = 48;
    Mesh degenerate;
    degenerate.positions = {DVec3(0, 1, 0), DVec3(0, 1, 0), DVec3(1, 1, 1), DVec3(2, 2, 2),
                            DVec3(3, 3, 3)};
    degenerate.triangles = {UVec3(0, 1, 2), UVec3(2, 3, 4), UVec3(0, 0, 0)};
    d.meshes.push_back(degenerate);
    d.spheres.push_back(Sphere{DVec3(0.5f, 0.5f, -1.0f), 0.0f, 0});  // zero radius
    Light dot;
    dot.type = LightType::Sphere;
    dot.position = Vec3(-2, 3, -2);
    dot.radius = 0.0f;  // a zero-radius sphere light: a point light
    d.lights.push_back(dot);
    d.lights[0].color = Vec3(1e6f);
    d.lights[1].color = Vec3(1e-6f);
    Light inside;
    inside.position = d.spheres[0].center;  // inside the red sphere
    d.lights.push_back(inside);
    expect_finite(render(d, RenderSettings{}, 2, 8).image);

    Scene cam_inside = load_default_scene();
    cam_inside.width = 32;
    cam_inside.height = 24;
    cam_inside.camera.position = cam_inside.spheres[0].center;
    const Render r = render(cam_inside, RenderSettings{}, 2, 8);
    expect_finite(r.image);
}

}  // namespace
}  // namespace fastrt
