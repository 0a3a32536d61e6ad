// Clip groups (scene.h ClipGroup, render/clipping.h): every query skips clipped hits and finds
// what lies behind them, the Tachyon and JSON readers build the groups, the plan reports them,
// and the invariants hold: a plane that removes nothing changes no bit, mirrored planes give
// mirrored images, and clip groups no material uses cost nothing.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/codec/scene_codec.h"
#include "common/render/accel.h"
#include "common/render/scene_plan.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "scene_errors.h"
#include "test_render.h"

namespace fastrt {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Material 0 unclipped, material 1 clipped by group 0 (planes as given).
Scene scene_with_group(std::vector<ClipPlane> planes) {
    Scene s;
    s.materials.resize(2);
    s.materials[1].clip_group = 0;
    s.clip_groups.push_back(ClipGroup{std::move(planes)});
    return s;
}

// Removes z < z0: -z > -z0.
ClipPlane removes_nearer_than(float z0) {
    return ClipPlane{Vec3(0, 0, -1), -z0};
}

const Ray kAlongZ{Vec3(0, 0, 0), Vec3(0, 0, 1)};

TEST(ClipAccel, SphereWithItsNearHalfClippedShowsItsFarSide) {
    Scene s = scene_with_group({removes_nearer_than(5.0f)});
    s.spheres.push_back(Sphere{DVec3(0, 0, 5), 1.0f, 1});
    const Accel accel(s);
    Hit hit;
    ASSERT_TRUE(accel.intersect(kAlongZ, kInf, hit));
    EXPECT_NEAR(hit.t, 6.0f, 1e-5f);
    EXPECT_NEAR(hit.geometric_normal.z, 1.0f, 1e-6f);  // outward at the far side
    EXPECT_TRUE(accel.occluded(kAlongZ, 7.0f));
    EXPECT_FALSE(accel.occluded(kAlongZ, 5.5f));  // the removed near half casts no shadow

    s.materials[1].clip_group = kNoClipGroup;  // the same sphere unclipped
    const Accel whole(s);
    ASSERT_TRUE(whole.intersect(kAlongZ, kInf, hit));
    EXPECT_NEAR(hit.t, 4.0f, 1e-5f);
}

TEST(ClipAccel, WhollyClippedObjectsAreInvisibleAndCastNoShadow) {
    Scene s = scene_with_group({removes_nearer_than(100.0f)});
    s.spheres.push_back(Sphere{DVec3(0, 0, 5), 1.0f, 1});
    s.cylinders.push_back(Cylinder{DVec3(0, -1, 10), Vec3(0, 2, 0), 1.0f, 1});
    s.rings.push_back(Ring{DVec3(0, 0, 15), Vec3(0, 0, -1), 0.0f, 1.0f, 1});
    s.planes.push_back(Plane{DVec3(0, 0, 20), Vec3(0, 0, -1), 1});
    s.infinite_cylinders.push_back(InfiniteCylinder{DVec3(0, 0, 30), Vec3(0, 1, 0), 1.0f, 1});
    Mesh m;
    m.positions = {DVec3(-1, -1, 40), DVec3(1, -1, 40), DVec3(0, 1, 40)};
    m.triangles = {UVec3(0, 1, 2)};
    m.material = 1;
    s.meshes.push_back(m);
    // Behind them all, an unclipped sphere.
    s.spheres.push_back(Sphere{DVec3(0, 0, 60), 1.0f, 0});
    const Accel accel(s);
    Hit hit;
    ASSERT_TRUE(accel.intersect(kAlongZ, kInf, hit));
    EXPECT_NEAR(hit.t, 59.0f, 1e-4f);
    EXPECT_EQ(hit.material, 0u);
    EXPECT_FALSE(accel.occluded(kAlongZ, 58.0f));
    EXPECT_TRUE(accel.occluded(kAlongZ, 61.0f));
}

TEST(ClipAccel, EveryKindKeepsWhatThePlaneKeeps) {
    // Each object crosses z = 5 on the ray; the plane removes z < 5, the near part.
    struct Case {
        const char* kind;
        float kept_t;  // the first hit the plane keeps
    };
    for (const Case& k : {Case{"sphere", 6}, Case{"cylinder", 6}, Case{"infinite_cylinder", 6},
                          Case{"mesh", 5.1f}}) {
        Scene s = scene_with_group({removes_nearer_than(5.0f)});
        const std::string kind = k.kind;
        if (kind == "sphere") s.spheres.push_back(Sphere{DVec3(0, 0, 5), 1.0f, 1});
        if (kind == "cylinder")
            s.cylinders.push_back(Cylinder{DVec3(0, -1, 5), Vec3(0, 2, 0), 1, 1});
        if (kind == "infinite_cylinder") {
            s.infinite_cylinders.push_back(InfiniteCylinder{DVec3(0, 0, 5), Vec3(0, 1, 0), 1, 1});
        }
        if (kind == "mesh") {
            // A triangle tilted through z = 5: the ray meets it at z = 5 + 0.5 y.
            Mesh m;
            m.positions = {DVec3(-1, -1, 4.5f), DVec3(1, -1, 4.5f), DVec3(0, 1, 5.5f)};
            m.triangles = {UVec3(0, 1, 2)};
            m.material = 1;
            s.meshes.push_back(m);
        }
        const Accel accel(s);
        Hit hit;
        const Ray ray = kind == "mesh" ? Ray{Vec3(0, 0.2f, 0), Vec3(0, 0, 1)} : kAlongZ;
        ASSERT_TRUE(accel.intersect(ray, kInf, hit)) << kind;
        EXPECT_NEAR(hit.t, k.kept_t, 1e-5f) << kind;
        EXPECT_TRUE(accel.occluded(ray, k.kept_t + 0.01f)) << kind;
        EXPECT_FALSE(accel.occluded(ray, k.kept_t - 0.01f)) << kind;
        // Just below y = 0 the mesh lies at z < 5: removed, so the ray passes.
        const Ray low{Vec3(0, -0.2f, 0), Vec3(0, 0, 1)};
        if (kind == "mesh") {
            EXPECT_FALSE(accel.intersect(low, kInf, hit));
            EXPECT_FALSE(accel.occluded(low, kInf));
        }
    }
}

TEST(ClipAccel, PlanesAndRingsAreClippedWherePointsLieBeyond) {
    // A floor plane y = -1 and a ring around the axis, both clipped at x > 0.
    Scene s = scene_with_group({ClipPlane{Vec3(1, 0, 0), 0.0f}});
    s.planes.push_back(Plane{DVec3(0, -1, 0), Vec3(0, 1, 0), 1});
    s.rings.push_back(Ring{DVec3(0, 0, 5), Vec3(0, 0, -1), 0.5f, 1.0f, 1});
    const Accel accel(s);
    Hit hit;
    const Ray left{Vec3(0, 0, 0), glm::normalize(Vec3(-0.5f, -1, 1))};
    const Ray right{Vec3(0, 0, 0), glm::normalize(Vec3(0.5f, -1, 1))};
    EXPECT_TRUE(accel.intersect(left, kInf, hit));
    EXPECT_FALSE(accel.intersect(right, kInf, hit));
    EXPECT_TRUE(accel.occluded(left, kInf));
    EXPECT_FALSE(accel.occluded(right, kInf));
    EXPECT_TRUE(accel.intersect(Ray{Vec3(-0.75f, 0, 0), Vec3(0, 0, 1)}, kInf, hit));
    EXPECT_FALSE(accel.intersect(Ray{Vec3(0.75f, 0, 0), Vec3(0, 0, 1)}, kInf, hit));
}

// ---- invariants on whole renders ----

// Spheres, a cylinder, a ring, a mesh, a plane and an infinite cylinder, symmetric about x = 0
// (camera and light on that plane), every material given `clip_group`.
Scene symmetric_scene(std::uint32_t clip_group) {
    Scene s;
    s.width = 48;
    s.height = 36;
    s.camera.position = Vec3(0, 1, -6);
    s.camera.look_at = Vec3(0, 0.5f, 0);
    s.settings.adaptive_aa = false;
    s.settings.adaptive_shadows = false;
    s.settings.aa_samples = 1;
    s.settings.hard_shadows = true;
    Material m;
    m.diffuse = Vec3(0.7f, 0.3f, 0.2f);
    m.specular = Vec3(0.3f);
    m.clip_group = clip_group;
    s.materials = {m, m};
    s.materials[1].diffuse = Vec3(0.2f, 0.6f, 0.3f);
    Light light;
    light.position = Vec3(0, 6, -3);
    s.lights.push_back(light);
    s.spheres.push_back(Sphere{DVec3(-1.2f, 0.8f, 0), 0.8f, 0});
    s.spheres.push_back(Sphere{DVec3(1.2f, 0.8f, 0), 0.8f, 0});
    s.cylinders.push_back(Cylinder{DVec3(-1.5f, 2, 1), Vec3(3, 0, 0), 0.3f, 1});
    s.rings.push_back(Ring{DVec3(0, 1, 2), Vec3(0, 0, -1), 0.3f, 1.2f, 1});
    Mesh floor;
    floor.positions = {DVec3(-3, 0, -2), DVec3(3, 0, -2), DVec3(3, 0, 4), DVec3(-3, 0, 4)};
    floor.triangles = {UVec3(0, 2, 1), UVec3(0, 3, 2)};
    floor.material = 0;
    s.meshes.push_back(floor);
    s.planes.push_back(Plane{DVec3(0, 0, 6), Vec3(0, 0, -1), 1});
    s.infinite_cylinders.push_back(InfiniteCylinder{DVec3(0, 0, 5), Vec3(0, 1, 0), 0.4f, 0});
    return s;
}

testing::Render render(const Scene& s) {
    return testing::render(s, s.settings, 2, 8);
}

TEST(ClipInvariants, APlaneThatRemovesNothingChangesNoBit) {
    const testing::Render plain = render(symmetric_scene(kNoClipGroup));
    Scene clipped = symmetric_scene(0);
    clipped.clip_groups.push_back(ClipGroup{{ClipPlane{Vec3(0, 0, 1), 1e6f}}});
    const testing::Render same = render(clipped);
    EXPECT_TRUE(testing::bit_identical(plain.image, same.image));
}

TEST(ClipInvariants, UnusedClipGroupsCostNothing) {
    Scene s = symmetric_scene(kNoClipGroup);
    const testing::Render plain = render(s);
    s.clip_groups.push_back(ClipGroup{{ClipPlane{Vec3(1, 0, 0), 0.0f}}});  // no material uses it
    const testing::Render same = render(s);
    EXPECT_TRUE(testing::bit_identical(plain.image, same.image));
    EXPECT_EQ(make_scene_plan(s, s.settings).clip_groups, 0);
    EXPECT_EQ(make_scene_plan(s, s.settings).describe().find("clip"), std::string::npos);
}

TEST(ClipInvariants, MirroredPlanesGiveMirroredImages) {
    Scene right_removed = symmetric_scene(0);
    right_removed.clip_groups.push_back(ClipGroup{{ClipPlane{Vec3(1, 0, 0), 0.3f}}});
    Scene left_removed = symmetric_scene(0);
    left_removed.clip_groups.push_back(ClipGroup{{ClipPlane{Vec3(-1, 0, 0), 0.3f}}});
    const Image a = render(right_removed).image;
    const Image b = render(left_removed).image;
    const Image whole = render(symmetric_scene(kNoClipGroup)).image;
    int differing = 0, changed = 0;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const Vec3 pa = a.pixels[y * a.width + x];
            const Vec3 pb = b.pixels[y * b.width + (b.width - 1 - x)];
            if (glm::length(pa - pb) > 1e-3f) ++differing;
            if (glm::length(pa - whole.pixels[y * a.width + x]) > 1e-3f) ++changed;
        }
    }
    // Mirrored to rounding (a silhouette pixel may fall either way); and the planes did cut.
    EXPECT_LE(differing, a.width * a.height / 200);
    EXPECT_GT(changed, a.width * a.height / 10);
}

// ---- the readers, the plan and the codec ----

const std::string kHead = "BEGIN_SCENE\nRESOLUTION 20 10\n";
const std::string kRed =
    "TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 COLOR 1 0 0 TEXFUNC 0\n";

Scene parse_tachyon(const std::string& body, std::vector<std::string>* warnings = nullptr) {
    SceneLoadOptions options;
    options.lenient = warnings != nullptr;
    if (warnings) options.warn = [warnings](const std::string& w) { warnings->push_back(w); };
    return parse_scene_tachyon(kHead + body + "END_SCENE\n", "t.dat", "", options);
}

TEST(ClipTachyon, GroupsBecomePartOfTheMaterials) {
    const Scene s = parse_tachyon(
        "SPHERE CENTER 0 0 0 RAD 1 " + kRed +
        "Start_ClipGroup NumPlanes 2\n 0 0 -2 -0.5\n 1 0 0 3\n"
        "SPHERE CENTER 0 0 1 RAD 1 " +
        kRed + "TRI V0 0 0 0 V1 1 0 0 V2 0 1 0 " + kRed +
        "End_ClipGroup\nSTART_CLIPGROUP NUMPLANES 1 0 1 0 0\nSPHERE CENTER 0 0 2 RAD 1 " + kRed +
        "TRI V0 0 0 1 V1 1 0 1 V2 0 1 1 " + kRed + "END_CLIPGROUP\nSPHERE CENTER 0 0 3 RAD 1 " +
        kRed + "TRI V0 0 0 2 V1 1 0 2 V2 0 1 2 " + kRed);
    ASSERT_EQ(s.clip_groups.size(), 2u);
    ASSERT_EQ(s.clip_groups[0].planes.size(), 2u);
    // As written: Tachyon's test a x + b y + c z > d does not need a unit normal.
    EXPECT_EQ(s.clip_groups[0].planes[0].normal, Vec3(0, 0, -2));
    EXPECT_EQ(s.clip_groups[0].planes[0].distance, -0.5f);
    EXPECT_EQ(s.clip_groups[0].planes[1].normal, Vec3(1, 0, 0));
    ASSERT_EQ(s.spheres.size(), 4u);
    const auto group_of = [&](std::uint32_t material) { return s.materials[material].clip_group; };
    EXPECT_EQ(group_of(s.spheres[0].material), kNoClipGroup);
    EXPECT_EQ(group_of(s.spheres[1].material), 0u);
    EXPECT_EQ(group_of(s.spheres[2].material), 1u);
    EXPECT_EQ(group_of(s.spheres[3].material), kNoClipGroup);
    EXPECT_EQ(s.spheres[0].material, s.spheres[3].material);  // still interned by value
    // The triangles of one texture split into a mesh per group, and no more.
    ASSERT_EQ(s.meshes.size(), 3u);
    EXPECT_EQ(group_of(s.meshes[0].material), 0u);
    EXPECT_EQ(group_of(s.meshes[1].material), 1u);
    EXPECT_EQ(group_of(s.meshes[2].material), kNoClipGroup);
    const ScenePlan plan = make_scene_plan(s, s.settings);
    EXPECT_EQ(plan.clip_groups, 2);
    EXPECT_EQ(plan.clip_planes, 3);
    EXPECT_NE(plan.describe().find("plan: clip groups: 2 (3 plane(s))"), std::string::npos);
}

TEST(ClipTachyon, AZeroNormalIsDroppedWithAWarning) {
    std::vector<std::string> warnings;
    const Scene s =
        parse_tachyon("START_CLIPGROUP NUMPLANES 2 0 0 0 1 0 0 1 0\nSPHERE CENTER 0 0 0 RAD 1 " +
                          kRed + "END_CLIPGROUP\n",
                      &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0],
              "t.dat:3:29: warning: START_CLIPGROUP plane normal must be non-zero; skipped (one "
              "warning for all such objects)");
    ASSERT_EQ(s.clip_groups.size(), 1u);
    EXPECT_EQ(s.clip_groups[0].planes.size(), 1u);
    // With every plane dropped there is no group: the objects are whole.
    warnings.clear();
    const Scene none =
        parse_tachyon("START_CLIPGROUP NUMPLANES 1 0 0 0 1\nSPHERE CENTER 0 0 0 RAD 1 " + kRed +
                          "END_CLIPGROUP\n",
                      &warnings);
    EXPECT_TRUE(none.clip_groups.empty());
    EXPECT_EQ(none.materials[none.spheres[0].material].clip_group, kNoClipGroup);
}

TEST(ClipJson, GroupsAndTheMaterialsThatNameThem) {
    const Scene s = testing::parse(R"({
        "clip_groups": [{"planes": [{"normal": [0, 0, -1], "distance": 0.5}]},
                        {"planes": [{"normal": [1, 0, 0], "distance": 0},
                                    {"normal": [0, 2, 0], "distance": -1}]}],
        "materials": {"whole": {}, "cut": {"clip_group": 1}},
        "objects": [{"type": "sphere", "center": [0, 0, 5], "radius": 1, "material": "cut"},
                    {"type": "sphere", "center": [0, 0, 8], "radius": 1, "material": "whole"}]
    })");
    ASSERT_EQ(s.clip_groups.size(), 2u);
    EXPECT_EQ(s.clip_groups[0].planes[0].distance, 0.5f);
    ASSERT_EQ(s.clip_groups[1].planes.size(), 2u);
    EXPECT_EQ(s.clip_groups[1].planes[1].normal, Vec3(0, 2, 0));
    EXPECT_EQ(s.materials[s.spheres[0].material].clip_group, 1u);
    EXPECT_EQ(s.materials[s.spheres[1].material].clip_group, kNoClipGroup);
    EXPECT_EQ(s.materials[0].clip_group, kNoClipGroup);
}

TEST(ClipCodec, GroupsTravelAndABadIndexIsRefused) {
    Scene s = scene_with_group({removes_nearer_than(1.0f), ClipPlane{Vec3(1, 2, 3), -4.0f}});
    const Scene back = decode_scene(encode_scene(s));
    ASSERT_EQ(back.clip_groups.size(), 1u);
    ASSERT_EQ(back.clip_groups[0].planes.size(), 2u);
    EXPECT_EQ(back.clip_groups[0].planes[1].normal, Vec3(1, 2, 3));
    EXPECT_EQ(back.clip_groups[0].planes[1].distance, -4.0f);
    EXPECT_EQ(back.materials[1].clip_group, 0u);
    EXPECT_EQ(back.materials[0].clip_group, kNoClipGroup);

    s.materials[1].clip_group = 3;
    std::string error = "no error";
    try {
        decode_scene(encode_scene(s));
    } catch (const std::exception& e) {  // SceneCodecError
        error = e.what();
    }
    EXPECT_NE(error.find("clip group index 3 out of range (1 clip groups)"), std::string::npos)
        << error;
}

}  // namespace
}  // namespace fastrt
