// The AC3D reader (src/common/scene/ac3d/) on small inline texts: Tachyon's fixed camera and
// light, MATERIAL lines as Tachyon maps them, OBJECT nesting with loc and rot, polygons as
// fans, SURF flags, warnings, and errors that name file:line:col.
#include "common/scene/ac3d/ac3d_loader.h"
#include "expect_vec.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace fastrt {
namespace {

const std::string kHead = "AC3Db\n";
const std::string kRed =
    "MATERIAL \"red\" rgb 0.9 0.3 0.3  amb 0.2 0.4 0.6  emis 0 0 0  spec 0.3 0.6 0.9  shi 20  "
    "trans 0.25\n";

// An OBJECT poly with the given vertices and SURF blocks (each "SURF flags\nmat m\nrefs n ...").
std::string poly(const std::vector<std::string>& vertices, const std::vector<std::string>& surfs,
                 const std::string& header = "") {
    std::string s = "OBJECT poly\n" + header + "numvert " + std::to_string(vertices.size()) + "\n";
    for (const std::string& v : vertices) s += v + "\n";
    s += "numsurf " + std::to_string(surfs.size()) + "\n";
    for (const std::string& f : surfs) s += f;
    return s + "kids 0\n";
}

std::string surf(const std::string& flags, int mat, const std::vector<int>& refs) {
    std::string s = "SURF " + flags + "\nmat " + std::to_string(mat) + "\nrefs " +
                    std::to_string(refs.size()) + "\n";
    for (int r : refs) s += std::to_string(r) + " 0.5 0.5\n";
    return s;
}

Scene parse(const std::string& body, std::vector<std::string>* warnings = nullptr) {
    SceneLoadOptions options;
    if (warnings) options.warn = [warnings](const std::string& w) { warnings->push_back(w); };
    return parse_scene_ac3d(kHead + body, "m.ac", options);
}

std::string error_of(const std::string& text) {
    try {
        parse_scene_ac3d(text, "m.ac");
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

std::size_t triangle_count(const Scene& s) {
    std::size_t n = 0;
    for (const Mesh& m : s.meshes) n += m.triangles.size();
    return n;
}

const std::vector<std::string> kTriangle = {"0 0 0", "1 0 0", "0 1 0"};

TEST(Ac3dLoader, TachyonsCameraLightAndImage) {
    const Scene s = parse(kRed);
    EXPECT_EQ(s.width, 512);
    EXPECT_EQ(s.height, 512);
    expect_vec(s.camera.position, Vec3(0.0f, 0.0f, -5.0f));
    expect_vec(s.camera.look_at, Vec3(0.0f, 0.0f, -4.0f));
    expect_vec(s.camera.up, Vec3(0.0f, 1.0f, 0.0f));
    ASSERT_TRUE(s.camera.use_frustum);
    EXPECT_FLOAT_EQ(s.camera.frustum_top, 0.5f);  // zoom 1: a window 1 high at distance 1
    EXPECT_FLOAT_EQ(s.camera.frustum_right, 0.5f);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].type, LightType::Sphere);
    expect_vec(s.lights[0].position, Vec3(0.0f, 0.0f, -100.0f));
    EXPECT_FLOAT_EQ(s.lights[0].radius, 1.0f);
    expect_vec(s.lights[0].color, Vec3(1.0f));
    expect_vec(s.background, Vec3(0.0f));
    EXPECT_TRUE(s.settings.hard_shadows);
    EXPECT_EQ(s.settings.max_depth, 5);
    EXPECT_EQ(s.settings.aa_samples, 1);
}

TEST(Ac3dLoader, MaterialsMapAsTachyonsTextures) {
    const Scene s = parse(kRed + poly(kTriangle, {surf("0x0", 0, {0, 1, 2})}));
    ASSERT_EQ(s.meshes.size(), 1u);
    const Material& m = s.materials[s.meshes[0].material];
    EXPECT_EQ(m.name, "red");
    const float kd = (0.9f + 0.3f + 0.3f) / 3.0f;  // the mean of rgb scales rgb
    expect_vec(m.diffuse, kd * Vec3(0.9f, 0.3f, 0.3f));
    expect_vec(m.ambient, 0.4f * Vec3(0.9f, 0.3f, 0.3f));  // the mean of amb
    EXPECT_NEAR(m.reflect, 0.6f, 1e-6f);                   // the mean of spec: a mirror term
    EXPECT_NEAR(m.transmit, 0.25f, 1e-6f);
    expect_vec(m.specular, Vec3(0.0f));  // shi makes no highlight in Tachyon
}

TEST(Ac3dLoader, AlmostClearMaterialsAreFullyClear) {
    const std::string glass =
        "MATERIAL \"\" rgb 1 1 1 amb 0 0 0 emis 0 0 0 spec 0 0 0 shi 0 trans 0.995\n";
    const Scene s = parse(glass + poly(kTriangle, {surf("0x0", 0, {0, 1, 2})}));
    EXPECT_FLOAT_EQ(s.materials[s.meshes[0].material].transmit, 1.0f);
}

TEST(Ac3dLoader, PolygonsBecomeFansInTachyonsOrder) {
    const Scene s = parse(kRed + poly({"0 0 0", "1 0 0", "1 1 0", "0 1 0", "-1 0.5 0"},
                                      {surf("0x0", 0, {0, 1, 2, 3, 4})}));
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.triangles.size(), 3u);
    EXPECT_TRUE(m.normals.empty());  // flat
    // (r[i-1], r[0], r[i]) for i = 2, 3, 4
    const Vec3 want[3][3] = {{{1, 0, 0}, {0, 0, 0}, {1, 1, 0}},
                             {{1, 1, 0}, {0, 0, 0}, {0, 1, 0}},
                             {{0, 1, 0}, {0, 0, 0}, {-1, 0.5f, 0}}};
    for (int t = 0; t < 3; ++t) {
        for (int k = 0; k < 3; ++k) expect_vec(m.positions[m.triangles[t][k]], want[t][k]);
    }
}

TEST(Ac3dLoader, SmoothSurfacesAverageTheFaceNormalsOfTheObject) {
    // Two faces folded along the y axis: the shared edge's normal is their mean.
    const Scene s = parse(kRed + poly({"0 0 0", "0 1 0", "1 0 1", "-1 0 1"},
                                      {surf("0x10", 0, {0, 1, 2}), surf("0x10", 0, {1, 0, 3})}));
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.triangles.size(), 2u);
    ASSERT_EQ(m.normals.size(), m.positions.size());
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        const DVec3 p = m.positions[v];
        if (p.x == 0.0f) {
            expect_vec(m.normals[v], Vec3(0.0f, 0.0f, 1.0f));  // on the fold
        } else {
            EXPECT_NEAR(std::abs(m.normals[v].x), std::sqrt(0.5f), 1e-5f);
        }
    }
}

TEST(Ac3dLoader, SurfFlagsPickFlatSmoothAndSkipLines) {
    std::vector<std::string> warnings;
    const Scene s = parse(
        kRed + poly({"0 0 0", "1 0 0", "0 1 0", "1 1 0"},
                    {surf("0x0", 0, {0, 1, 2}), surf("0x30", 0, {1, 3, 2}),
                     surf("0x1", 0, {0, 1, 3}), surf("0x2", 0, {0, 3}), surf("0x22", 0, {1, 2})}),
        &warnings);
    EXPECT_EQ(triangle_count(s), 2u);  // the closed line and the lines are not drawn
    ASSERT_EQ(s.meshes.size(), 2u);
    const bool first_smooth = !s.meshes[0].normals.empty();
    EXPECT_NE(first_smooth, !s.meshes[1].normals.empty());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].rfind("m.ac:", 0), 0u);
    EXPECT_NE(warnings[0].find("SURF lines"), std::string::npos) << warnings[0];
}

TEST(Ac3dLoader, NestedLocAndRotCompose) {
    // The group turns 90 degrees about z (x -> y) and moves by (10, 0, 0); its kid moves by
    // (1, 0, 0) in the group's frame, that is by (0, 1, 0) in the world.
    const std::string kid =
        poly({"1 0 0", "0 0 0", "0 0 1"}, {surf("0x0", 0, {0, 1, 2})}, "name \"kid\"\nloc 1 0 0\n");
    const Scene s = parse(kRed + "OBJECT world\nkids 1\nOBJECT group\nname \"g\"\n" +
                          "rot 0 -1 0  1 0 0  0 0 1\nloc 10 0 0\nkids 1\n" + kid);
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.triangles.size(), 1u);
    std::vector<Vec3> got(m.positions.begin(), m.positions.end());
    auto has = [&got](Vec3 p) {
        return std::any_of(got.begin(), got.end(),
                           [p](Vec3 q) { return glm::length(q - p) < 1e-5f; });
    };
    EXPECT_TRUE(has(Vec3(10, 2, 0)));  // (1, 0, 0) + loc -> (2, 0, 0) -> rot (0, 2, 0) -> + loc
    EXPECT_TRUE(has(Vec3(10, 1, 0)));
    EXPECT_TRUE(has(Vec3(10, 1, 1)));
}

TEST(Ac3dLoader, RotBeforeOrAfterLocIsTheSame) {
    const std::string a =
        poly(kTriangle, {surf("0x0", 0, {0, 1, 2})}, "rot 0 -1 0 1 0 0 0 0 1\nloc 5 0 0\n");
    const std::string b =
        poly(kTriangle, {surf("0x0", 0, {0, 1, 2})}, "loc 5 0 0\nrot 0 -1 0 1 0 0 0 0 1\n");
    const Scene sa = parse(kRed + a);
    const Scene sb = parse(kRed + b);
    ASSERT_EQ(sa.meshes.size(), 1u);
    ASSERT_EQ(sb.meshes.size(), 1u);
    EXPECT_EQ(sa.meshes[0].positions, sb.meshes[0].positions);
    expect_vec(sa.meshes[0].positions[sa.meshes[0].triangles[0][0]], Vec3(5, 1, 0));  // r1
}

TEST(Ac3dLoader, ObjectLinesTachyonIgnoresAreReadWithWarnings) {
    std::vector<std::string> warnings;
    const Scene s =
        parse("MATERIAL \"glow\" rgb 1 1 1 amb 0 0 0 emis 1 0 0 spec 0 0 0 shi 0 trans 0\n" +
                  poly(kTriangle, {surf("0x0", 0, {0, 1, 2})},
                       "name \"with spaces # and a hash\"\ndata 7\nab\ncde\ntexture \"a b.png\"\n"
                       "texrep 1 1\nurl http://x\ncrease 30\n") +
                  poly(kTriangle, {surf("0x0", 0, {0, 1, 2})}, "texture \"c.png\"\n"),
              &warnings);
    EXPECT_EQ(triangle_count(s), 2u);
    ASSERT_EQ(warnings.size(), 3u);  // emis, texture, crease: each once
    EXPECT_NE(warnings[0].find("emis is not honoured"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[1].find("texture \"a b.png\" is not applied"), std::string::npos)
        << warnings[1];
    EXPECT_NE(warnings[2].find("crease"), std::string::npos) << warnings[2];
}

TEST(Ac3dLoader, OutOfRangeMaterialValuesAreClampedWithAWarning) {
    std::vector<std::string> warnings;
    const Scene s =
        parse("MATERIAL \"\" rgb 1 -1 1 amb 0 0 0 emis 0 0 0 spec 0 0 0 shi 0 trans 2\n" +
                  poly(kTriangle, {surf("0x0", 0, {0, 1, 2})}),
              &warnings);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0],
              "m.ac:2:17: warning: MATERIAL rgb components must be in [0, 10] for "
              "fastrt: clamped");
    EXPECT_EQ(warnings[1],
              "m.ac:2:68: warning: MATERIAL trans must be in [0, 1], got 2 for "
              "fastrt: clamped");
    EXPECT_FLOAT_EQ(s.materials[s.meshes[0].material].transmit, 1.0f);
}

TEST(Ac3dLoader, DegeneratePolygonsAddNoNaN) {
    std::vector<std::string> warnings;
    const Scene s = parse(kRed + poly({"0 0 0", "1 0 0", "2 0 0", "0 1 0"},
                                      {surf("0x10", 0, {0, 1, 2}), surf("0x10", 0, {0, 1}),
                                       surf("0x10", 0, {0, 1, 3})}),
                          &warnings);
    for (const Mesh& m : s.meshes) {
        for (const Vec3& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    }
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("fewer than 3 refs"), std::string::npos) << warnings[0];
}

TEST(Ac3dLoader, KeywordsAreCaseInsensitiveAndLinesFree) {
    const Scene s = parse(
        "material \"m\" RGB 1 1 1 AMB 0 0 0 EMIS 0 0 0 SPEC 0 0 0 SHI 1 TRANS 0 object POLY "
        "NUMVERT 3 0 0 0 1 0 0 0 1 0 NUMSURF 1 surf 0X10 MAT 0 REFS 3 0 0 0 1 0 0 2 0 0 KIDS 0");
    EXPECT_EQ(triangle_count(s), 1u);
}

struct BadText {
    const char* text;
    const char* message;
};

const BadText kBad[] = {
    {"", "m.ac:1:1: empty file, expected the AC3D header AC3Db"},
    {"AC3Dc\n", "m.ac:1:1: expected the AC3D header AC3Db, got \"AC3Dc\""},
    {"AC3Db\nOBJECT poly\nnumvert 1\n0      0\n",
     "m.ac:5:1: unexpected end of file, expected a number for a vertex"},
    {"AC3Db\nOBJECT poly\nnumvert 1\n0 0\n",
     "m.ac:3:9: numvert 1 is more than the rest of the file can hold (5 bytes)"},
    {"AC3Db\nOBJECT poly\nnumsurf 1\nSURF 0x0\nrefs 1\n0 0 0\nkids 0\n",
     "m.ac:4:1: material 0 is not defined (this OBJECT follows 0 MATERIAL lines)"},
    {"AC3Db\nOBJECT world\nkids 2\nOBJECT poly\nkids 0\n",
     "m.ac:3:6: kids 2 is more than the rest of the file can hold (20 bytes)"},
};

TEST(Ac3dLoader, ErrorsNameTheirPlace) {
    for (const BadText& b : kBad) EXPECT_EQ(error_of(b.text), b.message) << b.text;
}

TEST(Ac3dLoader, TheExtensionInAnyCaseChoosesTheFormat) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("fastrt_ac3d_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / "Model.AC";
    std::ofstream(file) << kHead << kRed << poly(kTriangle, {surf("0x0", 0, {0, 1, 2})});
    std::vector<std::string> read;
    SceneLoadOptions options;
    options.files_read = &read;
    const Scene s = load_scene_file(file.string(), options);
    EXPECT_EQ(triangle_count(s), 1u);
    EXPECT_EQ(read, std::vector<std::string>{file.string()});
    fs::remove_all(dir);
}

}  // namespace
}  // namespace fastrt
