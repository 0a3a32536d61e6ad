// The fisheye camera (Tachyon's PROJECTION FISHEYE): the window holds angles, linear across the
// image; its loaders (Tachyon and JSON) and its invariants (symmetry, the edge angle, the
// direction formula's unit length).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "common/render/camera_model.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "scene_errors.h"

namespace fastrt {
namespace {

Camera fisheye(float half_width, float half_height) {
    Camera c;
    c.position = Vec3(0.0f);
    c.look_at = Vec3(0.0f, 0.0f, 1.0f);
    c.up = Vec3(0.0f, 1.0f, 0.0f);
    c.projection = Projection::Fisheye;
    c.use_frustum = true;
    c.frustum_left = -half_width;
    c.frustum_right = half_width;
    c.frustum_bottom = -half_height;
    c.frustum_top = half_height;
    return c;
}

// Azimuth about the up axis (positive towards the camera's right) and elevation of a direction,
// for a camera looking along +z with y up (its right is up x forward = +x).
float azimuth(Vec3 d) {
    return std::atan2(d.x, d.z);
}
float elevation(Vec3 d) {
    return std::asin(d.y);
}

TEST(FisheyeCamera, CentreLooksForward) {
    const CameraModel m(fisheye(1.0f, 0.5f), 40, 20);
    const Ray r = m.generate(20.0f, 10.0f);
    EXPECT_NEAR(r.dir.x, 0.0f, 1e-6f);
    EXPECT_NEAR(r.dir.y, 0.0f, 1e-6f);
    EXPECT_NEAR(r.dir.z, 1.0f, 1e-6f);
    EXPECT_EQ(r.origin, Vec3(0.0f));
}

TEST(FisheyeCamera, EdgesAreTheWindowsAngles) {
    const CameraModel m(fisheye(2.5f, 1.2f), 50, 24);
    EXPECT_NEAR(azimuth(m.generate(0.0f, 12.0f).dir), -2.5f, 1e-5f);  // beyond 90 degrees
    EXPECT_NEAR(azimuth(m.generate(50.0f, 12.0f).dir), 2.5f, 1e-5f);
    EXPECT_NEAR(elevation(m.generate(25.0f, 0.0f).dir), 1.2f, 1e-5f);  // top row looks up
    EXPECT_NEAR(elevation(m.generate(25.0f, 24.0f).dir), -1.2f, 1e-5f);
    // Linear in the angle: a quarter of the way across is half of the left edge's angle.
    EXPECT_NEAR(azimuth(m.generate(12.5f, 12.0f).dir), -1.25f, 1e-5f);
    // Off the horizon the azimuth stays the column's (equirectangular), and every ray is unit.
    const Vec3 d = m.generate(40.0f, 3.0f).dir;
    EXPECT_NEAR(azimuth(d), 1.5f, 1e-5f);
    EXPECT_NEAR(elevation(d), 0.9f, 1e-5f);
    EXPECT_NEAR(glm::length(d), 1.0f, 1e-6f);
}

TEST(FisheyeCamera, MirrorSymmetric) {
    const CameraModel m(fisheye(3.0f, 1.0f), 64, 32);
    for (float x : {0.0f, 5.5f, 17.0f, 31.0f}) {
        for (float y : {0.0f, 7.25f, 16.0f}) {
            const Vec3 a = m.generate(x, y).dir;
            const Vec3 b = m.generate(64.0f - x, y).dir;
            EXPECT_NEAR(a.x, -b.x, 1e-6f);
            EXPECT_NEAR(a.y, b.y, 1e-6f);
            EXPECT_NEAR(a.z, b.z, 1e-6f);
            const Vec3 c = m.generate(x, 32.0f - y).dir;
            EXPECT_NEAR(a.x, c.x, 1e-6f);
            EXPECT_NEAR(a.y, -c.y, 1e-6f);
        }
    }
}

TEST(FisheyeCamera, WithoutFrustumFovIsTheVerticalAngle) {
    Camera c = fisheye(1.0f, 1.0f);
    c.use_frustum = false;
    c.fov_deg = 90.0f;
    const CameraModel m(c, 200, 100);  // aspect 2: 180 degrees across
    EXPECT_NEAR(elevation(m.generate(100.0f, 0.0f).dir), 0.25f * kPi, 1e-5f);
    EXPECT_NEAR(azimuth(m.generate(200.0f, 50.0f).dir), 0.5f * kPi, 1e-5f);
}

TEST(FisheyeCamera, TachyonProjectionFisheye) {
    const Scene s = parse_scene_tachyon(
        "BEGIN_SCENE RESOLUTION 200 100\n"
        "CAMERA PROJECTION FISHEYE ZOOM 2 ASPECTRATIO 1 ANTIALIASING 0 RAYDEPTH 4\n"
        "  CENTER 0 0 -6 VIEWDIR 0 0 1 UPDIR 0 1 0 END_CAMERA\nEND_SCENE\n",
        "f.dat", "", SceneLoadOptions{});
    EXPECT_EQ(s.camera.projection, Projection::Fisheye);
    // Tachyon's window (w/h)/ASPECTRATIO/ZOOM by 1/ZOOM, read as radians.
    EXPECT_FLOAT_EQ(s.camera.frustum_left, -0.5f);
    EXPECT_FLOAT_EQ(s.camera.frustum_top, 0.25f);
    EXPECT_NEAR(s.camera.fov_deg, 0.5f * 180.0f / kPi, 1e-4f);
    const Scene f = parse_scene_tachyon(
        "BEGIN_SCENE RESOLUTION 512 512\n"
        "CAMERA PROJECTION FISHEYE ZOOM 1 ASPECTRATIO 1 ANTIALIASING 0 RAYDEPTH 4\n"
        "  CENTER 0 0 -6 VIEWDIR 0 0 1 UPDIR 0 1 0 FRUSTUM -3.1 3.1 -1.1 1.1 END_CAMERA\n"
        "END_SCENE\n",
        "f.dat", "", SceneLoadOptions{});
    EXPECT_FLOAT_EQ(f.camera.frustum_right, 3.1f);
    EXPECT_FLOAT_EQ(f.camera.frustum_bottom, -1.1f);
}

TEST(FisheyeCamera, JsonProjection) {
    const Scene s = testing::parse(
        R"({"camera": {"position": [0, 0, 0], "look_at": [0, 0, 1], "projection": "fisheye",
            "frustum": [-3, 3, -1, 1]}})");
    EXPECT_EQ(s.camera.projection, Projection::Fisheye);
    EXPECT_TRUE(s.camera.use_frustum);
}

struct BadFisheye {
    const char* json;
    const char* error;
};

const BadFisheye kBadFisheye[] = {
    {R"({"camera": {"projection": "fisheye", "lens_radius": 0.1}})",
     "scene.json: camera.lens_radius: a fisheye camera has no lens: lens_radius must be 0, got "
     "0.1"},
    {R"({"camera": {"projection": "fish"}})",
     "scene.json: camera.projection: unknown projection \"fish\"; did you mean \"fisheye\"?"},
};

TEST(FisheyeCamera, JsonErrors) {
    for (const BadFisheye& b : kBadFisheye) {
        EXPECT_EQ(testing::parse_error(b.json), b.error) << b.json;
    }
}

}  // namespace
}  // namespace fastrt
