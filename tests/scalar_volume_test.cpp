// Scalar volumes (Tachyon's SCALARVOL, the JSON "scalar_volumes"): the march's invariants, what
// the readers make of the keyword and its file, what they refuse, how the codec carries a
// volume, and that a ray sees through the rest of the opacity.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/codec/scene_codec.h"
#include "common/render/scalar_volume.h"
#include "common/render/scene_plan.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "temp_folder_test.h"
#include "test_render.h"
#include "wire_fields_compare.h"

namespace fastrt {
namespace {

ScalarVolume constant_volume(int n, std::uint8_t value, float density) {
    ScalarVolume v;
    v.dim_x = v.dim_y = v.dim_z = n;
    v.density = density;
    v.values.assign(static_cast<std::size_t>(n) * n * n, value);
    return v;
}

Ray ray_from(Vec3 origin, Vec3 towards) {
    return Ray{origin, glm::normalize(towards - origin)};
}

// ---- the march ----

TEST(ScalarVolumeMarch, AnEmptyGridIsInvisible) {
    const ScalarVolume v = constant_volume(8, 0, 50.0f);
    const VolumeMarch m = march_scalar_volume(v, ray_from(Vec3(0.3f, -0.2f, -5), Vec3(0)));
    EXPECT_EQ(m.color, Vec3(0.0f));
    EXPECT_EQ(m.opacity, 0.0f);
}

TEST(ScalarVolumeMarch, OpacityGrowsWithThicknessAndDensity) {
    ScalarVolume thin = constant_volume(8, 128, 1.0f);
    thin.min = Vec3(-1, -1, -0.25f);
    thin.max = Vec3(1, 1, 0.25f);
    ScalarVolume thick = thin;
    thick.min.z = -1.0f;
    thick.max.z = 1.0f;
    const Ray ray = ray_from(Vec3(0.1f, 0.1f, -5), Vec3(0.1f, 0.1f, 0));
    const float a = march_scalar_volume(thin, ray).opacity;
    const float b = march_scalar_volume(thick, ray).opacity;
    EXPECT_GT(a, 0.0f);
    EXPECT_GT(b, a);
    ScalarVolume denser = thick;
    denser.density = 2.0f;
    EXPECT_GT(march_scalar_volume(denser, ray).opacity, b);
    // Enough density saturates: the opacity stops at 1 and the colour stops growing.
    denser.density = 1e4f;
    const VolumeMarch full = march_scalar_volume(denser, ray);
    EXPECT_EQ(full.opacity, 1.0f);
    EXPECT_LE(full.color.r, 1.0f);
}

TEST(ScalarVolumeMarch, SymmetricRaysSeeTheSame) {
    const ScalarVolume v = constant_volume(6, 200, 3.0f);
    const VolumeMarch a = march_scalar_volume(v, ray_from(Vec3(0.4f, 0, -4), Vec3(0.2f, 0, 0)));
    const VolumeMarch b = march_scalar_volume(v, ray_from(Vec3(-0.4f, 0, -4), Vec3(-0.2f, 0, 0)));
    EXPECT_NEAR(a.opacity, b.opacity, 1e-6f);
    EXPECT_NEAR(a.color.r, b.color.r, 1e-6f);
    EXPECT_NEAR(a.color.g, b.color.g, 1e-6f);
}

TEST(ScalarVolumeMarch, TheRampIsTachyons) {
    EXPECT_EQ(scalar_ramp(0.0f), Vec3(0, 0, 0));
    EXPECT_EQ(scalar_ramp(0.125f), Vec3(0.5f, 0, 0));
    EXPECT_EQ(scalar_ramp(0.5f), Vec3(1, 0.5f, 0));
    EXPECT_EQ(scalar_ramp(1.0f), Vec3(1, 1, 1));
    EXPECT_EQ(scalar_ramp(7.0f), Vec3(1, 1, 1));
}

// Stiff cases stay finite: a box of no thickness, one voxel, a ray along a face, a ray
// grazing an edge, a negative density.
TEST(ScalarVolumeMarch, StiffCasesStayFinite) {
    ScalarVolume flat = constant_volume(4, 255, 5.0f);
    flat.min.z = flat.max.z = 0.0f;
    ScalarVolume one = constant_volume(1, 255, 5.0f);
    ScalarVolume negative = constant_volume(4, 255, -5.0f);
    const Ray rays[] = {ray_from(Vec3(0.2f, 0.1f, -3), Vec3(0.2f, 0.1f, 0)),
                        Ray{Vec3(-3, 1.0f, 0.0f), Vec3(1, 0, 0)},
                        ray_from(Vec3(-3, 1.0f, -1.0f), Vec3(1, 1.0f, 1.0f)),
                        ray_from(Vec3(0, 0, 0), Vec3(1, 2, 3))};
    for (const ScalarVolume* v : {&flat, &one, &negative}) {
        for (const Ray& ray : rays) {
            const VolumeMarch m = march_scalar_volume(*v, ray);
            EXPECT_TRUE(std::isfinite(m.color.r) && std::isfinite(m.color.g) &&
                        std::isfinite(m.color.b));
            EXPECT_GE(m.opacity, 0.0f);
            EXPECT_LE(m.opacity, 1.0f);
        }
    }
    // A negative density takes colour away and lets everything behind through.
    EXPECT_EQ(march_scalar_volume(negative, rays[0]).opacity, 0.0f);
    EXPECT_LT(march_scalar_volume(negative, rays[0]).color.r, 0.0f);
}

TEST(ScalarVolumeBox, EntryFromOutsideExitFromInsideNothingPastIt) {
    const std::vector<ScalarVolume> vs{constant_volume(2, 1, 1.0f)};
    VolumeBoxHit hit;
    ASSERT_TRUE(first_volume_box(vs, Ray{Vec3(0, 0, -5), Vec3(0, 0, 1)}, 1e30f, hit));
    EXPECT_NEAR(hit.t, 4.0f, 1e-5f);
    // Continued from the entry face: the exit face; from the exit face: nothing.
    ASSERT_TRUE(first_volume_box(vs, Ray{Vec3(0, 0, -1), Vec3(0, 0, 1)}, 1e30f, hit));
    EXPECT_NEAR(hit.t, 2.0f, 1e-5f);
    EXPECT_FALSE(first_volume_box(vs, Ray{Vec3(0, 0, 1), Vec3(0, 0, 1)}, 1e30f, hit));
    // Something nearer hides the box.
    EXPECT_FALSE(first_volume_box(vs, Ray{Vec3(0, 0, -5), Vec3(0, 0, 1)}, 3.0f, hit));
}

// ---- Tachyon's SCALARVOL ----

class ScalarVolumeTachyon : public testing::TempFolderTest {
  protected:
    ScalarVolumeTachyon() : TempFolderTest("fastrt_scalarvol_") {}

    void write_grid(const std::string& name, std::size_t bytes, std::uint8_t value = 100) {
        std::ofstream out(file(name), std::ios::binary);
        const std::vector<char> data(bytes, static_cast<char>(value));
        out.write(data.data(), static_cast<std::streamsize>(data.size()));
    }
    Scene parse(const std::string& volume, std::vector<std::string>* warnings = nullptr) {
        SceneLoadOptions options;
        if (warnings) options.warn = [warnings](const std::string& w) { warnings->push_back(w); };
        const std::string text = "BEGIN_SCENE\nRESOLUTION 24 24\n" + volume + "\nEND_SCENE\n";
        return parse_scene_tachyon(text, "v.dat", dir_.string(), options);
    }
    static std::string scalarvol(const std::string& dims, const std::string& file,
                                 const char* opacity = "8.1") {
        return std::string("SCALARVOL MIN 1 -1 -1 MAX -1 1 1 DIM ") + dims + " FILE " + file +
               " TEXTURE AMBIENT 1 DIFFUSE 0 SPECULAR 0 OPACITY " + opacity +
               " COLOR 1 0.5 0.25 TEXFUNC 0";
    }
};

TEST_F(ScalarVolumeTachyon, ReadsTheGridRelativeToTheSceneAndTheDensity) {
    write_grid("g.raw", 2 * 3 * 4 + 10);  // a longer file is fine, as in Tachyon
    const Scene s = parse(scalarvol("2 3 4", "g.raw"));
    ASSERT_EQ(s.scalar_volumes.size(), 1u);
    const ScalarVolume& v = s.scalar_volumes[0];
    EXPECT_EQ(v.min, DVec3(-1, -1, -1));  // the corners in either order
    EXPECT_EQ(v.max, DVec3(1, 1, 1));
    EXPECT_EQ(v.dim_x, 2);
    EXPECT_EQ(v.dim_z, 4);
    EXPECT_EQ(v.values.size(), 24u);
    EXPECT_FLOAT_EQ(v.density, 8.1f);
    EXPECT_EQ(v.color, Vec3(1, 0.5f, 0.25f));
    EXPECT_EQ(make_scene_plan(s, s.settings).scalar_volumes, 1);
}

// Where Tachyon cannot load the grid it warns and draws the box in COLOR: so does fastrt.
TEST_F(ScalarVolumeTachyon, UnreadableGridsFallBackToTheFlatColourWithAWarning) {
    write_grid("short.raw", 7);
    const struct {
        std::string dims, file, warning;
    } rows[] = {
        {"2 2 2", "short.raw", "holds 7 bytes, fewer than the 8 voxels of DIM"},
        {"2 2 2", "missing.raw", "'missing.raw' cannot be read"},
        {"0 2 2", "short.raw", "DIM 0 2 2 has a side below 1"},
        {"-2 -2 2", "short.raw", "DIM -2 -2 2 has a side below 1"},
    };
    for (const auto& row : rows) {
        std::vector<std::string> warnings;
        const Scene s = parse(scalarvol(row.dims, row.file), &warnings);
        ASSERT_EQ(s.scalar_volumes.size(), 1u) << row.dims;
        EXPECT_TRUE(s.scalar_volumes[0].values.empty());
        EXPECT_EQ(s.scalar_volumes[0].color, Vec3(1, 0.5f, 0.25f));
        ASSERT_EQ(warnings.size(), 1u) << row.dims << " " << row.file;
        EXPECT_NE(warnings[0].find(row.warning), std::string::npos) << warnings[0];
        EXPECT_NE(warnings[0].find("flat COLOR"), std::string::npos) << warnings[0];
        EXPECT_EQ(warnings[0].rfind("v.dat:3:", 0), 0u) << warnings[0];
        wire::expect_same_fields(decode_scene(encode_scene(s)), s);
    }
}

// What Tachyon's parser refuses, fastrt refuses, with the place.
TEST_F(ScalarVolumeTachyon, MalformedBlocksAreErrorsWithThePlace) {
    const struct {
        std::string text, error;
    } rows[] = {
        {"SCALARVOL MIN 0 0 0 MAX 1 1 1 DIM 2 2 2 FILEX g.raw", "v.dat:3:41: expected FILE"},
        {"SCALARVOL MIN 0 0 0 MAX 1 1 1 DIM 2.5 2 2 FILE g.raw", "v.dat:3:"},
        {"SCALARVOL MIN 0 0 0 MAX 1 1 1 FILE g.raw", "v.dat:3:31: expected DIM"},
        {"SCALARVOL MIN 0 0 0 MAX 1 1 1 DIM 2 2 2 FILE g.raw COLOR 1 1 1", "v.dat:3:"},
        {"SCALARVOL MIN 0 0 0 MAX 1 1 1 DIM 65536 65536 2 FILE g.raw TEXTURE AMBIENT 1 "
         "DIFFUSE 0 SPECULAR 0 OPACITY 1 COLOR 1 1 1 TEXFUNC 0",
         "more than the limit"},
    };
    for (const auto& row : rows) {
        try {
            parse(row.text);
            ADD_FAILURE() << "no error for " << row.text;
        } catch (const SceneError& e) {
            EXPECT_NE(std::string(e.what()).find(row.error), std::string::npos)
                << e.what() << "\nwanted " << row.error;
        }
    }
}

// Tachyon renders a surface of OPACITY above 1 as opaque and one below 0 with more than the
// light behind it; fastrt takes [0, 1] for surfaces (one warning below 0) and any value as a
// volume's density.
TEST_F(ScalarVolumeTachyon, OpacityOutsideZeroOneIsAccepted) {
    std::vector<std::string> warnings;
    const Scene s = parse(
        "SPHERE CENTER 0 0 5 RAD 1 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 2.5 "
        "COLOR 1 1 1 TEXFUNC 0\n"
        "SPHERE CENTER 3 0 5 RAD 1 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY -0.5 "
        "COLOR 1 1 1 TEXFUNC 0\n"
        "SPHERE CENTER 6 0 5 RAD 1 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY -2 "
        "COLOR 1 1 1 TEXFUNC 0\n" +
            scalarvol("2 2 2", "none.raw", "-3"),
        &warnings);
    ASSERT_EQ(s.spheres.size(), 3u);
    EXPECT_EQ(s.materials[s.spheres[0].material].transmit, 0.0f);
    EXPECT_EQ(s.materials[s.spheres[1].material].transmit, 1.0f);
    EXPECT_FLOAT_EQ(s.scalar_volumes[0].density, -3.0f);
    ASSERT_EQ(warnings.size(), 2u);  // OPACITY once, the missing grid once
    EXPECT_NE(warnings[0].find("OPACITY -0.5 is below 0"), std::string::npos) << warnings[0];
}

// ---- JSON ----

TEST_F(ScalarVolumeTachyon, JsonVolumesFromValuesOrAFile) {
    write_grid("g.raw", 8, 77);
    const std::string text = R"({"scalar_volumes": [
        {"min": [-1, -1, -1], "max": [1, 1, 1], "size": [2, 2, 2], "file": "g.raw",
         "density": 4.5},
        {"min": [0, 0, 0], "max": [1, 1, 0], "size": [1, 2, 1], "values": [0, 255]},
        {"min": [0, 0, 0], "max": [1, 1, 1], "size": [3, 3, 3], "color": [1, 0, 0]}]})";
    std::vector<std::string> files;
    const Scene s = parse_scene_json(text, "s.json", dir_.string(), &files);
    ASSERT_EQ(s.scalar_volumes.size(), 3u);
    EXPECT_EQ(s.scalar_volumes[0].values, std::vector<std::uint8_t>(8, 77));
    EXPECT_FLOAT_EQ(s.scalar_volumes[0].density, 4.5f);
    EXPECT_EQ(s.scalar_volumes[1].values, (std::vector<std::uint8_t>{0, 255}));
    EXPECT_FLOAT_EQ(s.scalar_volumes[1].density, 1.0f);
    EXPECT_TRUE(s.scalar_volumes[2].values.empty());
    EXPECT_EQ(s.scalar_volumes[2].color, Vec3(1, 0, 0));
    ASSERT_EQ(files.size(), 1u);
    wire::expect_same_fields(decode_scene(encode_scene(s)), s);
}

TEST_F(ScalarVolumeTachyon, JsonBadVolumesAreErrorsWithThePath) {
    write_grid("g.raw", 7);
    const struct {
        std::string volume, error;
    } rows[] = {
        {R"({"min": [0,0,0], "max": [1,1,1], "size": [0, 1, 1]})", "scalar_volumes[0].size[0]"},
        {R"({"min": [0,0,0], "max": [1,1,1], "size": [2, 2]})", "expected [x, y, z]"},
        {R"({"min": [0,0,0], "max": [1,1,1], "size": [2,2,2], "file": "g.raw"})",
         "is 7 bytes, expected 8"},
        {R"({"min": [0,0,0], "max": [1,1,1], "size": [2,2,2], "file": "none.raw"})", "cannot open"},
        {R"({"min": [0,0,0], "max": [1,1,1], "size": [1,1,2], "values": [1]})",
         "expected 2 values"},
        {R"({"min": [0,0,0], "max": [1,1,1], "size": [1,1,1], "values": [256]})", "values[0]"},
        {R"({"min": [0,0,0], "max": [-1,1,1], "size": [1,1,1]})", "at least \"min\""},
        {R"({"max": [1,1,1], "size": [1,1,1]})", "min"},
        {R"({"min": [0,0,0], "max": [1,1,1], "size": [1,1,1], "opacity": 2})", "opacity"},
        {R"({"min": [0,0,0], "max": [1,1,1], "size": [1,1,1], "values": [1], "file": "g.raw"})",
         "at most one of"},
    };
    for (const auto& row : rows) {
        try {
            parse_scene_json("{\"scalar_volumes\": [" + row.volume + "]}", "s.json", dir_.string(),
                             nullptr);
            ADD_FAILURE() << "no error for " << row.volume;
        } catch (const SceneError& e) {
            EXPECT_NE(std::string(e.what()).find(row.error), std::string::npos)
                << e.what() << "\nwanted " << row.error;
        }
    }
}

// ---- rendering ----

Scene volume_scene(std::uint8_t value, float density) {
    Scene s;
    s.width = 16;
    s.height = 16;
    s.camera.position = Vec3(0, 0, -4);
    s.camera.look_at = Vec3(0, 0, 0);
    s.background = Vec3(0.0f, 0.0f, 1.0f);
    s.materials.push_back(Material{});
    s.scalar_volumes.push_back(constant_volume(4, value, density));
    return s;
}

RenderSettings plain_settings() {
    RenderSettings settings;
    settings.adaptive_aa = false;
    settings.aa_samples = 1;
    settings.max_depth = 3;
    return settings;
}

TEST(ScalarVolumeRender, TheBackgroundShowsThroughTheRestOfTheOpacity) {
    const RenderSettings settings = plain_settings();
    const Image empty = testing::render(volume_scene(0, 5.0f), settings, 1, 4).image;
    // Samples of 128: the ramp's orange (no blue), so the blue is the background's alone.
    const Image glowing = testing::render(volume_scene(128, 0.5f), settings, 1, 4).image;
    const Image opaque = testing::render(volume_scene(128, 1e4f), settings, 1, 4).image;
    const Vec3 centre_empty = empty.pixels[8 * 16 + 8];
    const Vec3 centre_glow = glowing.pixels[8 * 16 + 8];
    const Vec3 centre_opaque = opaque.pixels[8 * 16 + 8];
    EXPECT_EQ(centre_empty, Vec3(0, 0, 1));  // an empty grid is invisible
    EXPECT_GT(centre_glow.r, 0.0f);          // the samples glow
    EXPECT_GT(centre_glow.b, 0.0f);          // and the blue background shows through
    EXPECT_LT(centre_glow.b, 1.0f);
    EXPECT_LT(centre_opaque.b, centre_glow.b);
    // The corner pixel misses the box: the plain background.
    EXPECT_EQ(glowing.pixels[0], Vec3(0, 0, 1));
}

TEST(ScalarVolumeRender, AVolumeWithoutValuesIsAFlatBoxAndTheImageIsThreadIndependent) {
    Scene s = volume_scene(0, 1.0f);
    s.scalar_volumes[0].values.clear();
    s.scalar_volumes[0].color = Vec3(1, 0.5f, 0.25f);
    const RenderSettings settings = plain_settings();
    const Image one = testing::render(s, settings, 1, 4).image;
    EXPECT_EQ(one.pixels[8 * 16 + 8], Vec3(1, 0.5f, 0.25f));
    const Image glow1 = testing::render(volume_scene(180, 2.0f), settings, 1, 3).image;
    const Image glow4 = testing::render(volume_scene(180, 2.0f), settings, 4, 5).image;
    EXPECT_TRUE(testing::bit_identical(glow1, glow4));
}

}  // namespace
}  // namespace fastrt
