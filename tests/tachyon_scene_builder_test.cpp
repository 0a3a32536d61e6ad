// The Scene side of the Tachyon reader (src/common/scene/tachyon/scene_builder.h) on its own:
// values in, Scene out, no text.
#include "common/scene/tachyon/scene_builder.h"

#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/scene/tachyon/tachyon_loader.h"

namespace fastrt::tachyon {
namespace {

Texture coloured(Vec3 colour) {
    Texture t;
    t.color = colour;
    return t;
}

bool same_bits(float a, float b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(TachyonSceneBuilder, StartsWithTachyonsDefaults) {
    Scene scene;
    scene.materials.resize(3);
    SceneBuilder builder(scene);
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].name, "default");
    EXPECT_EQ(scene.materials[0].diffuse, Vec3(0.9f));
    EXPECT_EQ(scene.materials[0].ambient, Vec3(0.1f));
    EXPECT_EQ(scene.ambient, Vec3(1.0f));
    EXPECT_EQ(scene.background, Vec3(0.0f));
    EXPECT_EQ(scene.settings.aa_samples, 1);
    // Tachyon's default texture is the default material.
    EXPECT_EQ(builder.material(Texture{}, false, "other"), 0u);
}

TEST(TachyonSceneBuilder, EqualTexturesShareOneMaterialAndTheFirstNameWins) {
    Scene scene;
    SceneBuilder builder(scene);
    const std::uint32_t red = builder.material(coloured(Vec3(1, 0, 0)), false, "red");
    EXPECT_EQ(red, 1u);
    EXPECT_EQ(builder.material(coloured(Vec3(1, 0, 0)), false, "crimson"), red);
    EXPECT_EQ(builder.material(coloured(Vec3(1, 0, 0)), false, {}), red);
    const std::uint32_t green = builder.material(coloured(Vec3(0, 1, 0)), false, {});
    EXPECT_EQ(green, 2u);
    ASSERT_EQ(scene.materials.size(), 3u);
    EXPECT_EQ(scene.materials[red].name, "red");
    EXPECT_EQ(scene.materials[green].name, "tachyon2");
    EXPECT_EQ(scene.materials[red].diffuse, Vec3(0.9f, 0.0f, 0.0f));
}

TEST(TachyonSceneBuilder, VertexColouredTexturesIgnoreTheirColour) {
    Scene scene;
    SceneBuilder builder(scene);
    const std::uint32_t a = builder.material(coloured(Vec3(1, 0, 0)), true, {});
    const std::uint32_t b = builder.material(coloured(Vec3(0, 0, 1)), true, {});
    EXPECT_EQ(a, b);
    EXPECT_EQ(scene.materials[a].diffuse, Vec3(0.9f));
}

TEST(TachyonSceneBuilder, TextureTermsBecomeMaterialTerms) {
    Scene scene;
    SceneBuilder builder(scene);
    Texture t = coloured(Vec3(0.5f, 1.0f, 0.25f));
    t.specular = 0.3f;
    t.opacity = 0.75f;
    t.phong = 0.5f;
    t.phong_size = 20.0f;
    t.metal = true;
    const Material& m = scene.materials[builder.material(t, false, {})];
    EXPECT_EQ(m.reflect, 0.3f);
    EXPECT_EQ(m.transmit, 0.25f);
    EXPECT_EQ(m.ior, 1.0f);
    EXPECT_EQ(m.specular, 0.5f * Vec3(0.5f, 1.0f, 0.25f));  // metal: tinted by the colour
    EXPECT_EQ(m.shininess, 20.0f);
}

TEST(TachyonSceneBuilder, BatchingSplitsOnAMaterialOrKindChange) {
    Scene scene;
    SceneBuilder builder(scene);
    const std::uint32_t red = builder.material(coloured(Vec3(1, 0, 0)), false, {});
    const std::uint32_t blue = builder.material(coloured(Vec3(0, 0, 1)), false, {});
    const DVec3 v[3] = {DVec3(0, 0, 0), DVec3(1, 0, 0), DVec3(0, 1, 0)};
    const Vec3 n[3] = {Vec3(0, 0, 1), Vec3(0, 0, 0), Vec3(0, 0, 2)};
    builder.triangle(red, v, nullptr, nullptr);
    builder.triangle(red, v, nullptr, nullptr);
    builder.triangle(blue, v, nullptr, nullptr);
    builder.triangle(red, v, n, nullptr);  // same material, smooth: a mesh of its own
    builder.triangle(red, v, nullptr, nullptr);
    ASSERT_EQ(scene.meshes.size(), 3u);
    EXPECT_EQ(scene.meshes[0].material, red);
    EXPECT_EQ(scene.meshes[0].triangles.size(), 3u);  // a later red flat triangle joins it
    EXPECT_EQ(scene.meshes[1].material, blue);
    EXPECT_EQ(scene.meshes[1].triangles.size(), 1u);
    ASSERT_EQ(scene.meshes[2].normals.size(), 3u);
    EXPECT_EQ(scene.meshes[2].normals[1], Vec3(0, 0, 1));  // unusable: the geometric normal
    EXPECT_EQ(scene.meshes[2].normals[2], Vec3(0, 0, 1));  // unit length
    EXPECT_TRUE(scene.meshes[0].normals.empty());
}

TEST(TachyonSceneBuilder, BoxIsTwelveTrianglesInOneMesh) {
    Scene scene;
    SceneBuilder builder(scene);
    builder.box(DVec3(1, 1, 1), DVec3(0, 0, 0), 0);
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].positions.size(), 8u);
    EXPECT_EQ(scene.meshes[0].triangles.size(), 12u);
    EXPECT_EQ(scene.meshes[0].positions[0], DVec3(0, 0, 0));
    EXPECT_EQ(scene.meshes[0].positions[7], DVec3(1, 1, 1));
}

TEST(TachyonSceneBuilder, VertexArrayStripWindingAndNormals) {
    Scene scene;
    SceneBuilder builder(scene);
    VertexArray vertices({DVec3(0, 0, 0), DVec3(1, 0, 0), DVec3(0, 1, 0), DVec3(1, 1, 0), DVec3(9)},
                         std::vector<Vec3>(5, Vec3(0.0f)));
    builder.vertex_array_triangles(vertices, 0, {0, 1, 2, 3}, true);
    builder.vertex_array_triangles(vertices, 0, {0, 1, 2}, false);  // the same copy
    builder.finish_vertex_array(vertices);
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& mesh = scene.meshes[0];
    EXPECT_EQ(mesh.positions.size(), 5u);
    ASSERT_EQ(mesh.triangles.size(), 3u);
    EXPECT_EQ(mesh.triangles[0], UVec3(0, 1, 2));
    EXPECT_EQ(mesh.triangles[1], UVec3(2, 1, 3));  // odd strip triangles swap their first two
    EXPECT_EQ(mesh.normals[0], Vec3(0, 0, 1));
    EXPECT_EQ(mesh.normals[4], Vec3(0, 0, 1));  // no triangle: +z
}

TEST(TachyonSceneBuilder, NewVertexColoursMakeANewCopy) {
    Scene scene;
    SceneBuilder builder(scene);
    VertexArray vertices({DVec3(0, 0, 0), DVec3(1, 0, 0), DVec3(0, 1, 0)},
                         std::vector<Vec3>(3, Vec3(0, 0, 1)));
    vertices.set_colours(std::vector<Vec3>(3, Vec3(1, 0, 0)));
    builder.vertex_array_triangles(vertices, 0, {0, 1, 2}, false);
    vertices.set_colours(std::vector<Vec3>(3, Vec3(0, 1, 0)));
    builder.vertex_array_triangles(vertices, 0, {0, 1, 2}, false);
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& mesh = scene.meshes[0];
    ASSERT_EQ(mesh.colors.size(), 6u);
    EXPECT_EQ(mesh.colors[0], Vec3(1, 0, 0));
    EXPECT_EQ(mesh.colors[3], Vec3(0, 1, 0));
    EXPECT_EQ(mesh.triangles[1], UVec3(3, 4, 5));
}

TEST(TachyonSceneBuilder, PolycylinderIsSpheresAndCylindersBetweenDistinctPoints) {
    Scene scene;
    SceneBuilder builder(scene);
    builder.polycylinder({DVec3(0, 0, 0), DVec3(0, 1, 0), DVec3(0, 1, 0), DVec3(1, 1, 0)}, 0.5f, 0);
    EXPECT_EQ(scene.spheres.size(), 4u);
    ASSERT_EQ(scene.cylinders.size(), 2u);
    EXPECT_EQ(scene.cylinders[1].base, DVec3(0, 1, 0));
    EXPECT_EQ(scene.cylinders[1].axis, Vec3(1, 0, 0));
}

// The spheres go straight into scene.spheres, which a text's size has made room for: no copy
// while the text is read (each copy touches the array's pages again), and past that room (a
// POLYCYLINDER's points) the array grows, in order.
TEST(TachyonSceneBuilder, SpheresFillTheRoomForTheTextThenGrowInOrder) {
    Scene scene;
    SceneBuilder builder(scene);
    const int room = 1000;
    builder.reserve_for_text(28 * room);
    ASSERT_GE(scene.spheres.capacity(), static_cast<std::size_t>(room));
    builder.sphere(DVec3(0, 0, 0), 1.0f, 0);
    const Sphere* first = scene.spheres.data();
    for (int i = 1; i < room; ++i) builder.sphere(DVec3(i, 0.5 * i, -i), 1.0f, 0);
    EXPECT_EQ(scene.spheres.data(), first);  // never moved within the room made
    const int n = 5 * room;
    for (int i = room; i < n; ++i) builder.sphere(DVec3(i, 0.5 * i, -i), 1.0f, 0);
    ASSERT_EQ(scene.spheres.size(), static_cast<std::size_t>(n));
    for (int i = 0; i < n; i += 97) EXPECT_EQ(scene.spheres[i].center, DVec3(i, 0.5 * i, -i));
    EXPECT_EQ(scene.spheres.back().center, DVec3(n - 1, 0.5 * (n - 1), -(n - 1)));
}

TEST(TachyonSceneBuilder, Lights) {
    Scene scene;
    SceneBuilder builder(scene);
    LightKeywords point;
    point.center = Vec3(1, 2, 3);
    builder.light(point);
    LightKeywords spot;
    spot.radius = 0.5f;
    spot.spot = SpotKeywords{Vec3(0, 0, -2), 10.0f, 20.0f};
    builder.light(spot);
    builder.directional_light(Vec3(0, -3, 0), Vec3(0.5f));
    ASSERT_EQ(scene.lights.size(), 3u);
    EXPECT_EQ(scene.lights[0].type, LightType::Point);
    EXPECT_FALSE(scene.lights[0].is_spot());
    EXPECT_EQ(scene.lights[1].type, LightType::Sphere);
    EXPECT_EQ(scene.lights[1].direction, Vec3(0, 0, -1));
    EXPECT_EQ(scene.lights[1].spot_falloff_end_deg, 20.0f);
    EXPECT_EQ(scene.lights[2].type, LightType::Directional);
    EXPECT_EQ(scene.lights[2].direction, Vec3(0, -1, 0));
}

// The camera the builder makes is the one the loader makes from the same keywords, bit for
// bit, for a few windows, including an uneven one.
TEST(TachyonSceneBuilder, CameraFromZoomAndAspectRatioMatchesTheLoader) {
    struct Case {
        float zoom;
        float aspect;
        const char* text;
    };
    const Case cases[] = {{1.0f, 1.0f, "ZOOM 1 ASPECTRATIO 1"},
                          {2.0f, 1.0f, "ZOOM 2 ASPECTRATIO 1"},
                          {0.7f, 1.3f, "ZOOM 0.7 ASPECTRATIO 1.3"}};
    for (const Case& c : cases) {
        const Scene loaded = parse_scene_tachyon(
            std::string("BEGIN_SCENE RESOLUTION 333 200 CAMERA ") + c.text +
                " CENTER 1 2 3 VIEWDIR 0.1 0 2 UPDIR 0 1 0.2 END_CAMERA END_SCENE",
            "t.dat", "");
        Scene built;
        built.width = 333;
        built.height = 200;
        SceneBuilder builder(built);
        CameraKeywords keywords;
        keywords.zoom = c.zoom;
        keywords.aspect = c.aspect;
        keywords.center = Vec3(1, 2, 3);
        keywords.view = Vec3(0.1f, 0, 2);
        keywords.up = Vec3(0, 1, 0.2f);
        ASSERT_EQ(builder.camera(keywords), CameraFault::None);
        const Camera& a = loaded.camera;
        const Camera& b = built.camera;
        EXPECT_TRUE(same_bits(a.frustum_left, b.frustum_left)) << c.text;
        EXPECT_TRUE(same_bits(a.frustum_right, b.frustum_right)) << c.text;
        EXPECT_TRUE(same_bits(a.frustum_bottom, b.frustum_bottom)) << c.text;
        EXPECT_TRUE(same_bits(a.frustum_top, b.frustum_top)) << c.text;
        EXPECT_TRUE(same_bits(a.fov_deg, b.fov_deg)) << c.text;
        EXPECT_EQ(a.look_at, b.look_at) << c.text;
        EXPECT_EQ(a.position, b.position) << c.text;
        EXPECT_EQ(a.up, b.up) << c.text;
        EXPECT_TRUE(b.use_frustum);
    }
}

TEST(TachyonSceneBuilder, CameraWindowAndExplicitFrustum) {
    Scene scene;
    scene.width = 200;
    scene.height = 100;
    SceneBuilder builder(scene);
    CameraKeywords keywords;
    keywords.zoom = 2.0f;  // width (200/100)/1/2 = 1, height 1/2
    ASSERT_EQ(builder.camera(keywords), CameraFault::None);
    EXPECT_EQ(scene.camera.frustum_left, -0.5f);
    EXPECT_EQ(scene.camera.frustum_right, 0.5f);
    EXPECT_EQ(scene.camera.frustum_bottom, -0.25f);
    EXPECT_EQ(scene.camera.frustum_top, 0.25f);
    EXPECT_EQ(scene.camera.sample_offset_x, 0.5f);  // Tachyon's pixel grid
    EXPECT_EQ(scene.camera.sample_offset_y, -0.5f);
    keywords.frustum = std::array<float, 4>{-1.0f, 2.0f, -3.0f, 4.0f};
    keywords.projection = Projection::Orthographic;
    ASSERT_EQ(builder.camera(keywords), CameraFault::None);
    EXPECT_EQ(scene.camera.frustum_right, 2.0f);
    EXPECT_EQ(scene.camera.frustum_bottom, -3.0f);
    EXPECT_EQ(scene.camera.projection, Projection::Orthographic);
}

TEST(TachyonSceneBuilder, CameraFaultsLeaveTheCameraAlone) {
    Scene scene;
    scene.width = scene.height = 10;
    SceneBuilder builder(scene);
    const Camera before = scene.camera;
    CameraKeywords zero_view;
    zero_view.view = Vec3(0.0f);
    EXPECT_EQ(builder.camera(zero_view), CameraFault::ViewZero);
    CameraKeywords parallel;
    parallel.up = Vec3(0, 0, -3);
    EXPECT_EQ(builder.camera(parallel), CameraFault::UpParallelToView);
    CameraKeywords far_away;
    far_away.center = Vec3(1e30f, 0, 0);
    far_away.view = Vec3(1, 0, 0);
    EXPECT_EQ(builder.camera(far_away), CameraFault::CenterTooLarge);
    EXPECT_EQ(scene.camera.position, before.position);
    EXPECT_FALSE(scene.camera.use_frustum);
    EXPECT_STREQ(camera_fault_message(CameraFault::UpParallelToView),
                 "CAMERA UPDIR must not be parallel to VIEWDIR");
}

}  // namespace
}  // namespace fastrt::tachyon
