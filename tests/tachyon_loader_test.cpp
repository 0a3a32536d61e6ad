// The Tachyon scene reader (src/common/scene/tachyon/tachyon_loader.h) on small inline texts: each
// keyword lands in the expected Scene fields, errors name file:line:col, --lenient skips exactly.
#include "common/scene/tachyon/tachyon_loader.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/cli_options.h"
#include "common/codec/scene_codec.h"
#include "expect_vec.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

const std::string kHead = "BEGIN_SCENE\nRESOLUTION 200 100\n";
const std::string kWhite =
    "TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 COLOR 1 1 1 TEXFUNC 0\n";

Scene parse(const std::string& body, bool lenient = false,
            std::vector<std::string>* warnings = nullptr) {
    SceneLoadOptions options;
    options.lenient = lenient;
    if (warnings) options.warn = [warnings](const std::string& w) { warnings->push_back(w); };
    return parse_scene_tachyon(kHead + body + "END_SCENE\n", "t.dat", "", options);
}

std::string error_of(const std::string& text, bool lenient = false) {
    SceneLoadOptions options;
    options.lenient = lenient;
    try {
        parse_scene_tachyon(text, "t.dat", "", options);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(TachyonLoader, ResolutionAndDefaults) {
    const Scene s = parse("");
    EXPECT_EQ(s.width, 200);
    EXPECT_EQ(s.height, 100);
    ASSERT_EQ(s.materials.size(), 1u);    // Tachyon's default texture
    EXPECT_EQ(s.settings.aa_samples, 1);  // no ANTIALIASING: none, as in Tachyon
    EXPECT_FALSE(s.settings.adaptive_aa);
    expect_vec(s.ambient, Vec3(1.0f));
    EXPECT_TRUE(s.settings.hard_shadows);  // Tachyon's look; --soft-shadows for a penumbra
}

TEST(TachyonLoader, CameraZoomAspectRatioWindow) {
    const Scene s = parse(
        "CAMERA ZOOM 2 ASPECTRATIO 1 ANTIALIASING 3 RAYDEPTH 1\n"
        "  CENTER 1 2 3 VIEWDIR 0 0 2 UPDIR 0 1 0\nEND_CAMERA\n");
    const Camera& c = s.camera;
    EXPECT_TRUE(c.use_frustum);
    EXPECT_EQ(c.projection, Projection::Perspective);
    EXPECT_EQ(c.sample_offset_x, 0.5f);  // Tachyon's pixel grid, measured against tachyon-nox
    EXPECT_EQ(c.sample_offset_y, -0.5f);
    // Width (w/h)/aspect/zoom = 1, height 1/zoom = 0.5.
    EXPECT_FLOAT_EQ(c.frustum_left, -0.5f);
    EXPECT_FLOAT_EQ(c.frustum_right, 0.5f);
    EXPECT_FLOAT_EQ(c.frustum_bottom, -0.25f);
    EXPECT_FLOAT_EQ(c.frustum_top, 0.25f);
    EXPECT_NEAR(c.fov_deg, 2.0 * std::atan(0.25) * 180.0 / M_PI, 1e-4);
    expect_vec(c.position, Vec3(1, 2, 3));
    expect_vec(c.look_at, Vec3(1, 2, 4));
    EXPECT_EQ(s.settings.aa_samples, 4);
    EXPECT_TRUE(s.settings.adaptive_aa);  // the file asks for samples: the adaptive sampler
    EXPECT_EQ(s.settings.max_depth, 0);
}

TEST(TachyonLoader, AspectRatioNarrowsTheWidth) {
    const Scene s = parse(
        "CAMERA ZOOM 1 ASPECTRATIO 2 ANTIALIASING 0 RAYDEPTH 6 CENTER 0 0 0 VIEWDIR 0 0 1 "
        "UPDIR 0 1 0 END_CAMERA\n");
    EXPECT_FLOAT_EQ(s.camera.frustum_right, 0.5f);  // (200/100)/2/1 = 1 wide
    EXPECT_FLOAT_EQ(s.camera.frustum_top, 0.5f);
    EXPECT_EQ(s.settings.aa_samples, 1);
    EXPECT_FALSE(s.settings.adaptive_aa);  // ANTIALIASING 0: Tachyon's one ray a pixel
    EXPECT_EQ(s.settings.max_depth, 5);
}

TEST(TachyonLoader, ExplicitFrustumAndOrthographic) {
    const Scene s = parse(
        "CAMERA PROJECTION ORTHOGRAPHIC ZOOM 0.5 ASPECTRATIO 1 ANTIALIASING 0 RAYDEPTH 4\n"
        "CENTER 0 0 -5 VIEWDIR 0 0 1 UPDIR 0 1 0 FRUSTUM -3 2 -1 4 END_CAMERA\n");
    EXPECT_EQ(s.camera.projection, Projection::Orthographic);
    EXPECT_FLOAT_EQ(s.camera.frustum_left, -3.0f);
    EXPECT_FLOAT_EQ(s.camera.frustum_right, 2.0f);
    EXPECT_FLOAT_EQ(s.camera.frustum_bottom, -1.0f);
    EXPECT_FLOAT_EQ(s.camera.frustum_top, 4.0f);

    const Scene o = parse(
        "CAMERA PROJECTION ORTHOGRAPHIC ZOOM 0.25 ASPECTRATIO 1 ANTIALIASING 0 RAYDEPTH 4\n"
        "CENTER 0 0 -5 VIEWDIR 0 0 1 UPDIR 0 1 0 END_CAMERA\n");
    EXPECT_FLOAT_EQ(o.camera.frustum_right, 4.0f);  // world units: (2/1)/0.25/2
    EXPECT_FLOAT_EQ(o.camera.frustum_top, 2.0f);
}

TEST(TachyonLoader, TextureMapping) {
    const Scene s = parse(
        "TEXDEF shiny AMBIENT 0.2 DIFFUSE 0.5 SPECULAR 0.3 OPACITY 0.75\n"
        "  PHONG PLASTIC 0.6 PHONG_SIZE 40 COLOR 1 0.5 0 TEXFUNC 0\n"
        "TEXDEF gold AMBIENT 0 DIFFUSE 1 SPECULAR 0 OPACITY 1 PHONG METAL 0.5 PHONG_SIZE 10\n"
        "  COLOR 1 0.8 0 TEXFUNC 0\n"
        "TEXALIAS alias shiny\n"
        "SPHERE CENTER 0 0 0 RAD 1 shiny\n"
        "SPHERE CENTER 0 0 0 RAD 1 gold\n"
        "SPHERE CENTER 0 0 0 RAD 1 alias\n");
    ASSERT_EQ(s.spheres.size(), 3u);
    const Material& m = s.materials[s.spheres[0].material];
    expect_vec(m.diffuse, Vec3(0.5f, 0.25f, 0.0f));
    expect_vec(m.ambient, Vec3(0.2f, 0.1f, 0.0f));
    EXPECT_FLOAT_EQ(m.reflect, 0.3f);
    EXPECT_FLOAT_EQ(m.transmit, 0.25f);
    EXPECT_FLOAT_EQ(m.ior, 1.0f);
    expect_vec(m.specular, Vec3(0.6f));
    EXPECT_FLOAT_EQ(m.shininess, 40.0f);
    const Material& g = s.materials[s.spheres[1].material];
    expect_vec(g.specular, Vec3(0.5f, 0.4f, 0.0f));  // metal: tinted by COLOR
    EXPECT_EQ(s.spheres[2].material, s.spheres[0].material);
    EXPECT_EQ(m.name, "shiny");
}

TEST(TachyonLoader, RedefinedTextureKeepsTheFirstDefinitionAsTachyonDoes) {
    // tachyon-nox renders both spheres red (checked on this scene); lattice.dat relies on it.
    std::vector<std::string> warnings;
    const Scene s = parse(
        "TEXDEF a AMBIENT 0 DIFFUSE 1 SPECULAR 0 OPACITY 1 COLOR 1 0 0 TEXFUNC 0\n"
        "SPHERE CENTER -1 0 0 RAD 0.5 a\n"
        "TEXDEF a AMBIENT 0 DIFFUSE 1 SPECULAR 0 OPACITY 1 COLOR 0 0 1 TEXFUNC 0\n"
        "SPHERE CENTER 1 0 0 RAD 0.5 a\n",
        false, &warnings);
    ASSERT_EQ(s.spheres.size(), 2u);
    EXPECT_EQ(s.spheres[0].material, s.spheres[1].material);
    expect_vec(s.materials[s.spheres[1].material].diffuse, Vec3(1.0f, 0.0f, 0.0f));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("t.dat:5:8: warning: texture 'a' is defined again"),
              std::string::npos)
        << warnings[0];
}

TEST(TachyonLoader, TexturesAreCaseSensitiveKeywordsAreNot) {
    const Scene s = parse(
        "texdef Red ambient 0 diffuse 1 specular 0 opacity 1 color 1 0 0 texfunc 0\n"
        "Sphere Center 0 0 0 Rad 1 Red\n");
    ASSERT_EQ(s.spheres.size(), 1u);
    expect_vec(s.materials[s.spheres[0].material].diffuse, Vec3(1, 0, 0));
    // An unknown name: Tachyon's default texture, as Tachyon draws it, with one warning.
    std::vector<std::string> warnings;
    const Scene d =
        parse("SPHERE CENTER 0 0 0 RAD 1 red\nSPHERE CENTER 0 0 3 RAD 1 red\n", false, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0],
              "t.dat:3:27: warning: unknown texture name 'red': Tachyon's default texture is "
              "used (one warning for this name)");
    ASSERT_EQ(d.spheres.size(), 2u);
    EXPECT_EQ(d.spheres[0].material, 0u);  // Tachyon's default texture
}

TEST(TachyonLoader, IdenticalInlineTexturesShareOneMaterial) {
    std::string body;
    for (int i = 0; i < 1000; ++i) {
        body += "SPHERE CENTER " + std::to_string(i) + " 0 0 RAD 0.5 " + kWhite;
    }
    body +=
        "SPHERE CENTER 0 0 0 RAD 1 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 "
        "COLOR 1 0 0 TEXFUNC 0\n";
    const Scene s = parse(body);
    EXPECT_EQ(s.spheres.size(), 1001u);
    EXPECT_EQ(s.materials.size(), 2u);  // white is the default texture's value; plus red
}

TEST(TachyonLoader, TrianglesAreBatchedByMaterialAndKind) {
    const Scene s =
        parse("TRI V0 0 0 0 V1 1 0 0 V2 0 1 0 " + kWhite + "TRI V0 0 0 1 V1 1 0 1 V2 0 1 1 " +
              kWhite + "SPHERE CENTER 0 0 0 RAD 1 " + kWhite + "TRI V0 0 0 2 V1 1 0 2 V2 0 1 2 " +
              kWhite + "STRI V0 0 0 0 V1 1 0 0 V2 0 1 0 N0 0 0 2 N1 0 0 0 N2 0 0 1 " + kWhite +
              "VCSTRI V0 0 0 0 V1 1 0 0 V2 0 1 0 N0 0 0 1 N1 0 0 1 N2 0 0 1\n"
              "  C0 1 0 0 C1 0 1 0 C2 0 0 1\n"
              "  TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 VCST\n");
    ASSERT_EQ(s.meshes.size(), 3u);
    EXPECT_EQ(s.meshes[0].triangles.size(), 3u);  // the sphere between does not split them
    EXPECT_TRUE(s.meshes[0].normals.empty());
    const Mesh& smooth = s.meshes[1];
    ASSERT_EQ(smooth.normals.size(), 3u);
    expect_vec(smooth.normals[0], Vec3(0, 0, 1));  // normalised
    expect_vec(smooth.normals[1], Vec3(0, 0, 1));  // zero: the geometric normal
    const Mesh& colored = s.meshes[2];
    ASSERT_EQ(colored.colors.size(), 3u);
    expect_vec(colored.colors[1], Vec3(0, 1, 0));
    expect_vec(s.materials[colored.material].diffuse, Vec3(0.9f));
}

TEST(TachyonLoader, VertexArrayTrimeshAndTristrip) {
    const Scene s = parse(
        "VERTEXARRAY NUMVERTS 4\n"
        "COORDS 0 0 0  1 0 0  0 1 0  1 1 0\n"
        "NORMALS 0 0 1  0 0 1  0 0 1  0 0 1\n"
        "COLORS 1 0 0  0 1 0  0 0 1  1 1 1\n"
        "TEXTURE AMBIENT 0.1 DIFFUSE 0.8 SPECULAR 0 OPACITY 1 COLOR 1 1 1 TEXFUNC 0\n"
        "TRIMESH 2 0 1 2  2 1 3\n"
        "TRISTRIP 4 0 1 2 3\n"
        "END_VERTEXARRAY\n");
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    EXPECT_EQ(m.positions.size(), 4u);
    EXPECT_EQ(m.colors.size(), 4u);
    ASSERT_EQ(m.triangles.size(), 4u);
    EXPECT_EQ(m.triangles[1], UVec3(2, 1, 3));
    EXPECT_EQ(m.triangles[2], UVec3(0, 1, 2));  // strip: v0 v1 v2, then v2 v1 v3
    EXPECT_EQ(m.triangles[3], UVec3(2, 1, 3));
    expect_vec(s.materials[m.material].diffuse, Vec3(0.8f));
}

TEST(TachyonLoader, GeometryObjects) {
    const Scene s = parse("PLANE CENTER 0 -1 0 NORMAL 0 2 0 " + kWhite +
                          "RING CENTER 0 0 0 NORMAL 0 0 3 INNER 0.5 OUTER 1 " + kWhite +
                          "CYLINDER CENTER 0 0 0 AXIS 0 5 0 RAD 0.25 " + kWhite +
                          "FCYLINDER BASE 0 0 0 APEX 0 2 0 RAD 0.5 " + kWhite +
                          "POLYCYLINDER POINTS 3 0 0 0 1 0 0 1 1 0 RAD 0.1 " + kWhite +
                          "BOX MIN 1 1 1 MAX 0 0 0 " + kWhite);
    ASSERT_EQ(s.planes.size(), 1u);
    expect_vec(s.planes[0].normal, Vec3(0, 1, 0));
    ASSERT_EQ(s.rings.size(), 1u);
    EXPECT_FLOAT_EQ(s.rings[0].inner, 0.5f);
    expect_vec(s.rings[0].normal, Vec3(0, 0, 1));
    ASSERT_EQ(s.infinite_cylinders.size(), 1u);
    expect_vec(s.infinite_cylinders[0].axis, Vec3(0, 1, 0));
    ASSERT_EQ(s.cylinders.size(), 3u);  // the FCYLINDER and the two polycylinder segments
    expect_vec(s.cylinders[0].axis, Vec3(0, 2, 0));
    expect_vec(s.cylinders[2].axis, Vec3(0, 1, 0));
    EXPECT_EQ(s.spheres.size(), 3u);  // the polycylinder's joints
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].positions.size(), 8u);
    EXPECT_EQ(s.meshes[0].triangles.size(), 12u);
}

TEST(TachyonLoader, Lights) {
    const Scene s = parse(
        "LIGHT CENTER 1 2 3 RAD 0 COLOR 1 1 1\n"
        "LIGHT CENTER 0 0 0 RAD 0.5 ATTENUATION CONSTANT 1 LINEAR 0.5 QUADRATIC 0.25 "
        "COLOR 0.5 0.5 0.5\n"
        "SPOTLIGHT CENTER 0 3 0 RAD 0.2 DIRECTION 0 -2 0 FALLOFF_START 20 FALLOFF_END 45 "
        "COLOR 1 0 0\n"
        "DIRECTIONAL_LIGHT DIRECTION 0 0 -3 COLOR 1 1 1\n");
    ASSERT_EQ(s.lights.size(), 4u);
    EXPECT_EQ(s.lights[0].type, LightType::Point);
    expect_vec(s.lights[0].position, Vec3(1, 2, 3));
    EXPECT_EQ(s.lights[1].type, LightType::Sphere);
    EXPECT_FLOAT_EQ(s.lights[1].radius, 0.5f);
    expect_vec(s.lights[1].attenuation, Vec3(1, 0.5f, 0.25f));
    EXPECT_TRUE(s.lights[2].is_spot());
    expect_vec(s.lights[2].direction, Vec3(0, -1, 0));
    EXPECT_FLOAT_EQ(s.lights[2].spot_falloff_start_deg, 20.0f);
    EXPECT_FLOAT_EQ(s.lights[2].spot_falloff_end_deg, 45.0f);
    EXPECT_EQ(s.lights[3].type, LightType::Directional);
    expect_vec(s.lights[3].direction, Vec3(0, 0, -1));
}

TEST(TachyonLoader, BackgroundFogShaderMode) {
    const Scene s = parse(
        "BACKGROUND 0.1 0.2 0.3\n"
        "BACKGROUND_GRADIENT SKY_SPHERE UPDIR 0 1 0 TOPVAL 1 BOTTOMVAL -0.5 "
        "TOPCOLOR 1 1 1 BOTTOMCOLOR 0 0 0.5\n"
        "SHADER_MODE MEDIUM TRANS_VMD FOG_VMD AMBIENT_OCCLUSION AMBIENT_COLOR 0.5 0.5 0.5 "
        "RESCALE_DIRECT 0.7 SAMPLES 12 END_SHADER_MODE\n"
        "FOG EXP2 START 0 END 10 DENSITY 0.3 COLOR 1 1 1\n");
    expect_vec(s.background, Vec3(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(s.background_gradient.mode, BackgroundMode::SkySphere);
    EXPECT_FLOAT_EQ(s.background_gradient.bottom_value, -0.5f);
    expect_vec(s.background_gradient.bottom_color, Vec3(0, 0, 0.5f));
    EXPECT_EQ(s.fog.mode, FogMode::Exp2);
    EXPECT_TRUE(s.fog.planar);
    EXPECT_FLOAT_EQ(s.fog.density, 0.3f);
    EXPECT_EQ(s.ambient_occlusion.samples, 12);
    EXPECT_FLOAT_EQ(s.ambient_occlusion.rescale_direct, 0.7f);
}

TEST(TachyonLoader, CommentsAnywhere) {
    const Scene s =
        parse("# a comment\nSPHERE # here too\n CENTER 0 0 0 RAD 1 " + kWhite + "#no space\n");
    EXPECT_EQ(s.spheres.size(), 1u);
}

TEST(TachyonLoader, IncludeIsRelativeToTheIncludingFile) {
    const fs::path dir = fs::temp_directory_path() / ("fastrt_tachyon_" + std::to_string(getpid()));
    fs::create_directories(dir / "sub");
    std::ofstream(dir / "main.dat") << kHead << "INCLUDE sub/part.dat\nEND_SCENE\n";
    std::ofstream(dir / "sub" / "part.dat") << "INCLUDE more.inc\n";
    std::ofstream(dir / "sub" / "more.inc") << "SPHERE CENTER 0 0 0 RAD 2 " << kWhite;
    std::ofstream(dir / "cycle.dat") << kHead << "INCLUDE cycle.dat\nEND_SCENE\n";
    const Scene s = load_scene_file((dir / "main.dat").string());
    ASSERT_EQ(s.spheres.size(), 1u);
    EXPECT_FLOAT_EQ(s.spheres[0].radius, 2.0f);
    try {
        load_scene_file((dir / "cycle.dat").string());
        ADD_FAILURE() << "no error";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("cycle.dat:3:9: include cycle"), std::string::npos)
            << e.what();
    }
    fs::remove_all(dir);
}

TEST(TachyonLoader, ErrorsNameLineAndColumn) {
    EXPECT_EQ(error_of(kHead + "SPHERE CENTER 0 abc 0"),
              "t.dat:3:17: expected a number after CENTER, got 'abc'");
    EXPECT_EQ(error_of(kHead + "FOO\n"), "t.dat:3:1: unknown keyword 'FOO'");
    EXPECT_EQ(error_of(kHead + "SPHERE CENTER 0 0 0 RAD"),
              "t.dat:3:24: unexpected end of file, expected a number after RAD");
    EXPECT_EQ(error_of(kHead), "t.dat:3:1: unexpected end of file, expected END_SCENE");
}

// Tachyon renders any number. A value outside fastrt's range is clamped into it, with a
// warning that says what the JSON reader would refuse ("must be in [0, 1], got 1.5") and what
// is used, the numbers written as the shortest text that reads back as the same float.
TEST(TachyonLoader, ValuesOutsideTheRangeAreClampedWithAWarning) {
    const std::string sphere = "SPHERE CENTER 0 0 0 RAD 1 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 ";
    std::vector<std::string> warnings;
    Scene s = parse(sphere + "SPECULAR -0.33333334 OPACITY 1.5 COLOR 1 1 1 TEXFUNC 0\n" +
                        "BACKGROUND 1 -1 2e6\nCAMERA ZOOM -0.1 ASPECTRATIO 1 ANTIALIASING 0 "
                        "RAYDEPTH 2 CENTER 0 0 -5 VIEWDIR 0 0 1 UPDIR 0 1 0 END_CAMERA\n",
                    false, &warnings);
    ASSERT_EQ(warnings.size(), 3u);  // OPACITY above 1 is opaque, as in Tachyon: no warning
    EXPECT_EQ(warnings[0],
              "t.dat:3:68: warning: SPECULAR must be in [0, 1], got -0.33333334: 0 is used (one "
              "warning for all SPECULAR values)");
    EXPECT_EQ(warnings[1],
              "t.dat:4:12: warning: BACKGROUND must be in [0, 1000000], got 1 -1 2000000: 1 0 "
              "1000000 is used (one warning for all BACKGROUND values)");
    EXPECT_EQ(warnings[2],
              "t.dat:5:13: warning: ZOOM must be >= 1e-06, got -0.1: 1e-06 is used (one warning "
              "for all ZOOM values)");
    const Material& m = s.materials[s.spheres.at(0).material];
    EXPECT_EQ(m.reflect, 0.0f);
    EXPECT_EQ(m.transmit, 0.0f);  // OPACITY 1
    expect_vec(s.background, Vec3(1, 0, 1e6f));
    // "inf" and numbers beyond a float clamp the same way; NaN has no value to clamp.
    warnings.clear();
    s = parse("SPHERE CENTER 0 0 1e39 RAD inf " + kWhite, false, &warnings);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(s.spheres.at(0).center.z, 1e17);  // positions are double
    EXPECT_EQ(s.spheres.at(0).radius, 1e17f);
    EXPECT_EQ(error_of(kHead + "BACKGROUND 0 nan 0\n"),
              "t.dat:3:14: expected a finite number after BACKGROUND, got 'nan'");
    // Integers that count what follows stay errors: their tokens could not be found.
    EXPECT_EQ(error_of(kHead + "CAMERA ANTIALIASING 2.5\n"),
              "t.dat:3:21: expected an integer after ANTIALIASING, got '2.5'");
}

// Values tachyon-nox renders without complaint are never an error: each is honoured as
// Tachyon honours it, or clamped to what fastrt can do, with one warning where that differs
// from what the file says (tachyon-nox 0.99b6, checked on one-object scenes).
TEST(TachyonLoader, AcceptsWhatTachyonAccepts) {
    std::vector<std::string> warnings;
    const Scene s = parse(
        "CAMERA ZOOM 1 ASPECTRATIO 1 ANTIALIASING 5000 RAYDEPTH 1000 CENTER 0 0 -5 VIEWDIR 0 0 1 "
        "UPDIR 0 1 0 END_CAMERA\n"
        "LIGHT CENTER 0 5 0 RAD -0.5 COLOR 1 1 1\n"
        "SPHERE CENTER 0 0 0 RAD 0 " +
            kWhite + "SPHERE CENTER 1 0 0 RAD -2 " + kWhite +
            "FCYLINDER BASE 0 0 0 APEX 0 1 0 RAD -0.5 " + kWhite +
            "FCYLINDER BASE 0 0 0 APEX 0 0 0 RAD 0.5 " + kWhite +
            "RING CENTER 0 0 0 NORMAL 0 0 1 INNER 0.5 OUTER 0.2 " + kWhite +
            "RING CENTER 0 0 0 NORMAL 0 0 1 INNER -1 OUTER 0.2 " + kWhite +
            "POLYCYLINDER POINTS 2 0 0 0 0 1 0 RAD -0.25 " + kWhite,
        false, &warnings);
    EXPECT_EQ(s.settings.aa_samples, 1024);
    EXPECT_EQ(s.settings.max_depth, 64);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].radius, 0.5f);
    // RAD 0 draws nothing (a JSON sphere of radius 0); RAD -2 draws radius 2; the polycylinder
    // keeps its two spheres at 0.25 and no cylinder.
    ASSERT_EQ(s.spheres.size(), 4u);
    EXPECT_EQ(s.spheres[0].radius, 0.0f);
    EXPECT_EQ(s.spheres[1].radius, 2.0f);
    EXPECT_EQ(s.spheres[2].radius, 0.25f);
    EXPECT_TRUE(s.cylinders.empty());
    ASSERT_EQ(s.rings.size(), 1u);
    EXPECT_EQ(s.rings[0].inner, 0.0f);
    EXPECT_EQ(s.rings[0].outer, 0.2f);
    // One warning per kind: ANTIALIASING, RAYDEPTH, light RAD, sphere RAD, FCYLINDER with
    // RAD <= 0 (the zero-length one shares it), RING.
    ASSERT_EQ(warnings.size(), 6u);
    EXPECT_NE(warnings[0].find("ANTIALIASING 5000 is more than fastrt takes"), std::string::npos)
        << warnings[0];
    EXPECT_NE(warnings[1].find("RAYDEPTH 1000 is deeper than fastrt traces: 65 is used"),
              std::string::npos)
        << warnings[1];
    EXPECT_EQ(parse("CAMERA ZOOM 1 ASPECTRATIO 1 ANTIALIASING -3 RAYDEPTH 0 CENTER 0 0 -5 VIEWDIR "
                    "0 0 1 UPDIR 0 1 0 END_CAMERA\n",
                    false)
                  .settings.max_depth,
              0);
}

TEST(TachyonLoader, LenientSkipsExactly) {
    std::vector<std::string> warnings;
    const Scene s = parse(
        "MGFFILE v.mgf\n"
        "SPHERE CENTER 0 0 0 RAD 1 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 "
        "COLOR 1 0 0 TEXFUNC 0\n"
        "PLANE CENTER 0 0 0 NORMAL 0 0 0 " +
            kWhite,
        true, &warnings);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0].rfind("t.dat:3:1: warning: unsupported keyword 'MGFFILE'", 0), 0u)
        << warnings[0];
    EXPECT_EQ(s.spheres.size(), 1u);
    EXPECT_TRUE(s.planes.empty());  // the zero-normal plane is skipped
    expect_vec(s.materials[s.spheres[0].material].diffuse, Vec3(0.9f, 0, 0));
    EXPECT_NE(error_of(kHead + "SCALARVOL MIN 0 0 0\n"), "(no error)");
}

TEST(TachyonLoader, LenientWarnsOncePerKeyword) {
    // A VMD file repeats a construct per object: what fastrt does not honour is said once.
    std::vector<std::string> warnings;
    std::string body;
    for (int i = 0; i < 3; ++i) body += "MGFFILE a.mgf\n";
    parse(body, true, &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].rfind("t.dat:3:1: warning: unsupported keyword 'MGFFILE'", 0), 0u)
        << warnings[0];
}

TEST(TachyonLoader, ConstructsNotHonouredWarnOnceEach) {
    // A mode word other than R3D (Tachyon ignores it too) and an unsupported texture function
    // under --lenient: one line each however many objects repeat them.
    std::vector<std::string> warnings;
    std::string body;
    for (int i = 0; i < 3; ++i) {
        body +=
            "SPHERE CENTER 0 0 0 RAD 1 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 0.5 "
            "TRANSMODE FOO COLOR 1 0 0 TEXFUNC 0\nSPHERE CENTER 0 0 3 RAD 1 nosuch\n";
    }
    const Scene s = parse(body, false, &warnings);
    EXPECT_EQ(s.spheres.size(), 6u);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_NE(warnings[0].find("TRANSMODE 'FOO' is not R3D"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[1].find("unknown texture name 'nosuch'"), std::string::npos) << warnings[1];
    EXPECT_FALSE(s.materials[s.spheres[0].material].raster3d);
}

TEST(TachyonLoader, LenientWarningsAreCapped) {
    std::vector<std::string> warnings;
    std::string body;
    // 100 different unknown texture names: one warning each, 20 of them shown.
    for (int i = 0; i < 100; ++i) {
        body += "SPHERE CENTER 0 0 0 RAD 1 nosuch" + std::to_string(i) + "\n";
    }
    const Scene s = parse(body, true, &warnings);
    EXPECT_EQ(s.spheres.size(), 100u);
    ASSERT_EQ(warnings.size(), 21u);
    EXPECT_EQ(warnings.back(), "t.dat: warning: 80 more warnings not shown");
}

TEST(TachyonLoader, LenientCameraAndClipGroupsRead) {
    std::vector<std::string> warnings;
    const Scene s = parse(
        "CAMERA PROJECTION PERSPECTIVE_DOF FOCALLENGTH 2 APERTURE 0.1 ZOOM 1 ASPECTRATIO 1\n"
        "  ANTIALIASING 0 RAYDEPTH 4 CENTER 0 0 0 VIEWDIR 0 0 1 UPDIR 0 1 0 END_CAMERA\n"
        "START_CLIPGROUP NUMPLANES 1 0 0 1 0\nSPHERE CENTER 0 0 5 RAD 1 " +
            kWhite + "END_CLIPGROUP\n",
        true, &warnings);
    EXPECT_EQ(warnings.size(), 1u);  // the camera's; clip groups are in the subset
    EXPECT_EQ(s.camera.projection, Projection::Perspective);
    ASSERT_EQ(s.spheres.size(), 1u);
    ASSERT_EQ(s.clip_groups.size(), 1u);
    EXPECT_EQ(s.materials[s.spheres[0].material].clip_group, 0u);
}

TEST(TachyonLoader, ExtensionIsCaseInsensitive) {
    const fs::path file =
        fs::temp_directory_path() / ("fastrt_tachyon_" + std::to_string(getpid()) + ".DAT");
    std::ofstream(file) << kHead << "END_SCENE\n";
    EXPECT_EQ(load_scene_file(file.string()).width, 200);
    fs::remove(file);
}

// ---- Tachyon's own example scenes (package tachyon-doc) ----

const fs::path kExamples = "/usr/share/doc/tachyon/examples/scenes";

struct Refused {
    const char* file;
    const char* keyword;  // must appear in the strict error
    bool lenient_parses;  // parses with --lenient
};

// Everything else in the folder must parse as it is.
const Refused kRefused[] = {
    // Its TEXFUNC 7 lacks the image name and CENTER/ROTATE/SCALE that the grammar requires:
    // the next object's words are read in their place (Tachyon itself reports syntax errors
    // and goes on), so even --lenient refuses it.
    {"texture.dat", "expected ROTATE in TEXTURE, got 'NORMAL'", false},
};

const Refused* refused(const std::string& name) {
    for (const Refused& r : kRefused) {
        if (name == r.file) return &r;
    }
    return nullptr;
}

TEST(TachyonExamples, EverySupportedSceneParses) {
    if (!fs::is_directory(kExamples)) GTEST_SKIP() << kExamples << " missing (tachyon-doc)";
    int parsed = 0;
    for (const auto& entry : fs::directory_iterator(kExamples)) {
        if (entry.path().extension() != ".dat") continue;
        const std::string name = entry.path().filename().string();
        const Refused* r = refused(name);
        SCOPED_TRACE(name);
        if (r == nullptr) {
            try {
                const Scene s = load_scene_file(entry.path().string());
                // fastrt-mpi broadcasts the encoded scene: it must survive the codec.
                const std::vector<std::uint8_t> bytes = encode_scene(s);
                EXPECT_EQ(encode_scene(decode_scene(bytes)), bytes);
                EXPECT_LT(s.materials.size(), 10000u);
                ++parsed;
            } catch (const SceneError& e) {
                ADD_FAILURE() << e.what();
            }
            continue;
        }
        try {
            load_scene_file(entry.path().string());
            ADD_FAILURE() << "expected a refusal naming " << r->keyword;
        } catch (const SceneError& e) {
            EXPECT_NE(std::string(e.what()).find(r->keyword), std::string::npos) << e.what();
        }
        if (r->lenient_parses) {
            SceneLoadOptions lenient;
            lenient.lenient = true;
            try {
                load_scene_file(entry.path().string(), lenient);
            } catch (const SceneError& e) {
                ADD_FAILURE() << "with --lenient: " << e.what();
            }
        }
    }
    EXPECT_GT(parsed, 10);
}

}  // namespace
}  // namespace fastrt

namespace fastrt {
namespace {

TEST(TachyonLoader, ImageSizeOverrideKeepsPixelsSquare) {
    // Tachyon's -res recomputes the window from the new aspect; --width/--height do the same.
    Scene s = parse(
        "CAMERA ZOOM 1 ASPECTRATIO 1 ANTIALIASING 0 RAYDEPTH 4\n"
        "CENTER 0 0 -5 VIEWDIR 0 0 1 UPDIR 0 1 0 END_CAMERA\n");  // 200x100: window 2 x 1
    ASSERT_TRUE(s.camera.use_frustum);
    CliOptions options;
    options.width = 100;  // now 100x100
    apply_image_size(s, options);
    EXPECT_FLOAT_EQ(s.camera.frustum_left, -0.5f);
    EXPECT_FLOAT_EQ(s.camera.frustum_right, 0.5f);
    EXPECT_FLOAT_EQ(s.camera.frustum_bottom, -0.5f);
    EXPECT_FLOAT_EQ(s.camera.frustum_top, 0.5f);
}

}  // namespace
}  // namespace fastrt
