// SCAPE and TPOLYFILE (src/common/scene/tachyon/landscape.h, polygon_file.h and
// grammar_mesh_sources.cpp): Tachyon's random sequence and terrain, the polygon files'
// transform, and what the scene reader makes of both.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/codec/scene_codec.h"
#include "common/scene/tachyon/landscape.h"
#include "common/scene/tachyon/polygon_file.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "expect_vec.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;
using tachyon::landscape_heights;
using tachyon::landscape_mesh;
using tachyon::PolygonFileTransform;
using tachyon::TachyonRandom;

const std::string kWhite =
    "TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 COLOR 1 1 1 TEXFUNC 0\n";

Scene parse(const std::string& body, std::vector<std::string>* warnings = nullptr,
            const std::string& base_dir = "") {
    SceneLoadOptions options;
    if (warnings) options.warn = [warnings](const std::string& w) { warnings->push_back(w); };
    return parse_scene_tachyon("BEGIN_SCENE\nRESOLUTION 64 64\n" + body + "END_SCENE\n", "t.dat",
                               base_dir, options);
}

std::string error_of(const std::string& body, const std::string& base_dir = "") {
    try {
        parse(body, nullptr, base_dir);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

// A folder of its own for files a scene names, removed afterwards.
class TempFolder {
  public:
    TempFolder()
        : path_(fs::temp_directory_path() /
                ("fastrt_mesh_sources_" + std::to_string(getpid()) + "_" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
        fs::create_directories(path_ / "tpoly");
    }
    ~TempFolder() { fs::remove_all(path_); }
    const fs::path& path() const { return path_; }
    void write(const std::string& name, const std::string& text) const {
        std::ofstream(path_ / name) << text;
    }

  private:
    fs::path path_;
};

// ---- Tachyon's random numbers and terrain ----

TEST(TachyonRandom, IsTachyonsMultiplicativeGenerator) {
    // tachyon-nox 0.99b6's rt_rand multiplies by 1099087573 modulo 2^32 (its imul constant
    // 0x4182bed5); the values below are that product worked out independently.
    TachyonRandom r(1);
    EXPECT_EQ(r.next(), 1099087573u);
    EXPECT_EQ(r.next(), 2291457337u);
    EXPECT_EQ(r.next(), 4026424941u);
    TachyonRandom u(9);
    EXPECT_DOUBLE_EQ(u.next_unit(), 1301853565.0 / 4294967296.0);
}

TEST(Landscape, CornersAreTheFirstFourNumbersSeededByTheGridSize) {
    const int m = 3;
    const int n = 3;
    const std::vector<double> h = landscape_heights(m, n, 10.0, 10.0);
    ASSERT_EQ(h.size(), 9u);
    TachyonRandom r(static_cast<std::uint32_t>(m * n));
    EXPECT_DOUBLE_EQ(h[0], r.next_unit());
    EXPECT_DOUBLE_EQ(h[m - 1], r.next_unit());
    EXPECT_DOUBLE_EQ(h[m * (n - 1)], r.next_unit());
    EXPECT_DOUBLE_EQ(h[m * n - 1], r.next_unit());
}

TEST(Landscape, HeightsAreDeterministicAndBounded) {
    const std::vector<double> a = landscape_heights(35, 21, 40.0, 40.0);
    EXPECT_EQ(a, landscape_heights(35, 21, 40.0, 40.0));
    EXPECT_NE(a, landscape_heights(35, 22, 40.0, 40.0));  // the seed is m x n
    for (double v : a) {
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 35.0 + 21.0);
    }
    // A few points end at height 0 (clamped there, or not reached by the subdivision of a grid
    // that is not 2^k + 1 wide), as in Tachyon; most are above it.
    EXPECT_LT(std::count(a.begin(), a.end(), 0.0), 35 * 21 / 10);
}

TEST(Landscape, MeshCoversTheAreaWithUpwardTriangles) {
    const DVec3 center(1.0f, -4.0f, 20.0f);
    const tachyon::LandscapeMesh mesh = landscape_mesh(11, 7, center, 50.0, 30.0);
    ASSERT_EQ(mesh.positions.size(), 77u);
    ASSERT_EQ(mesh.triangles.size(), 10u * 6u * 2u * 3u);
    expect_vec(mesh.positions.front(), Vec3(1.0f - 25.0f, mesh.positions.front().y, 5.0f));
    expect_vec(mesh.positions.back(), Vec3(1.0f + 25.0f, mesh.positions.back().y, 35.0f));
    for (const DVec3& p : mesh.positions) EXPECT_GE(p.y, center.y);
    for (std::size_t k = 0; k < mesh.triangles.size(); k += 3) {
        const DVec3 a = mesh.positions[mesh.triangles[k]];
        const DVec3 b = mesh.positions[mesh.triangles[k + 1]];
        const DVec3 c = mesh.positions[mesh.triangles[k + 2]];
        EXPECT_GT(glm::cross(b - a, c - a).y, 0.0) << "triangle " << k / 3;
    }
    for (const Vec3& nrm : mesh.normals) {
        EXPECT_NEAR(glm::length(nrm), 1.0f, 1e-5f);
        EXPECT_GT(nrm.y, 0.0f);
    }
    expect_vec(mesh.normals[3], Vec3(0.0f, 1.0f, 0.0f));  // the border
    EXPECT_TRUE(landscape_mesh(1, 9, center, 5.0, 5.0).triangles.empty());
}

TEST(Landscape, ScapeBecomesOneSmoothMesh) {
    const Scene s = parse("SCAPE RES 5 4 SCALE 8 6 CENTER 0 -1 2 " + kWhite);
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    EXPECT_EQ(m.positions.size(), 20u);
    EXPECT_EQ(m.triangles.size(), 4u * 3u * 2u);
    EXPECT_EQ(m.normals.size(), m.positions.size());
    EXPECT_TRUE(m.normals_follow_winding);
    const std::vector<std::uint8_t> bytes = encode_scene(s);
    EXPECT_EQ(encode_scene(decode_scene(bytes)), bytes);

    std::vector<std::string> warnings;
    const Scene empty = parse("SCAPE RES 1 6 SCALE 8 6 CENTER 0 0 0 " + kWhite, &warnings);
    EXPECT_TRUE(empty.meshes.empty());
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("nothing is drawn"), std::string::npos) << warnings[0];
}

// ---- polygon files ----

TEST(PolygonFileTransform, ScalesThenRotatesThenMoves) {
    const PolygonFileTransform identity(Vec3(1.0f), Vec3(0.0f), DVec3(0.0f));
    expect_vec(identity.apply(DVec3(1.0f, 2.0f, 3.0f)), Vec3(1.0f, 2.0f, 3.0f));
    const PolygonFileTransform moved(Vec3(2.0f, 3.0f, -1.0f), Vec3(0.0f), DVec3(10.0f, 0.0f, 1.0f));
    expect_vec(moved.apply(DVec3(1.0f, 1.0f, 1.0f)), Vec3(12.0f, 3.0f, 0.0f));
    // 90 degrees about z turns +x into +y (Tachyon's pi is 3.1415926, hence the tolerance).
    const PolygonFileTransform about_z(Vec3(1.0f), Vec3(0.0f, 0.0f, 90.0f), DVec3(0.0f));
    expect_vec(about_z.apply(DVec3(1.0f, 0.0f, 0.0f)), Vec3(0.0f, 1.0f, 0.0f));
    const PolygonFileTransform about_x(Vec3(1.0f), Vec3(90.0f, 0.0f, 0.0f), DVec3(0.0f));
    expect_vec(about_x.apply(DVec3(0.0f, 1.0f, 0.0f)), Vec3(0.0f, 0.0f, 1.0f));
    // Tachyon's matrix has +sin(y) in its last row: 90 degrees about y swaps x and z (a mirror),
    // where a rotation would send +x to -z.
    const PolygonFileTransform about_y(Vec3(1.0f), Vec3(0.0f, 90.0f, 0.0f), DVec3(0.0f));
    expect_vec(about_y.apply(DVec3(1.0f, 0.0f, 0.0f)), Vec3(0.0f, 0.0f, 1.0f));
    expect_vec(about_y.apply(DVec3(0.0f, 0.0f, 1.0f)), Vec3(1.0f, 0.0f, 0.0f));
}

TEST(PolygonFile, TrianglesLandTransformedWithTachyonsWinding) {
    const TempFolder dir;
    dir.write("tpoly/two.tpoly", "3\n0 0 0\n1 0 0\n0 1 0\n3\n0 0 1\n1 0 1\n0 1 1\n");
    std::vector<std::string> warnings;
    const Scene s =
        parse("TPOLYFILE SCALE 2 2 2 ROT 0 0 0 CENTER 0 0 5 FILE tpoly/two.tpoly " + kWhite,
              &warnings, dir.path().string());
    EXPECT_TRUE(warnings.empty());
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_TRUE(m.normals.empty());  // flat
    // Tachyon's rt_tri(v1, v0, v2).
    const glm::uvec3 t = m.triangles[0];
    expect_vec(m.positions[t.x], Vec3(2.0f, 0.0f, 5.0f));
    expect_vec(m.positions[t.y], Vec3(0.0f, 0.0f, 5.0f));
    expect_vec(m.positions[t.z], Vec3(0.0f, 2.0f, 5.0f));
}

TEST(PolygonFile, StopsWithAWarningAtAPolygonThatIsNotATriangle) {
    const TempFolder dir;
    dir.write("quad.tpoly",
              "3\n0 0 0\n1 0 0\n0 1 0\n4\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n3\n0 0 2\n"
              "1 0 2\n0 1 2\n");
    std::vector<std::string> warnings;
    const Scene s = parse("TPOLYFILE SCALE 1 1 1 ROT 0 0 0 CENTER 0 0 0 FILE quad.tpoly " + kWhite,
                          &warnings, dir.path().string());
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].triangles.size(), 1u);  // as tachyon-nox, which stops there too
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("quad.tpoly:5:1: warning: a polygon of 4 vertices"),
              std::string::npos)
        << warnings[0];
}

TEST(PolygonFile, BadContentsAreErrorsAtTheirPlace) {
    const TempFolder dir;
    dir.write("word.tpoly", "3\n0 0 0\n1 zero 0\n0 1 0\n");
    dir.write("short.tpoly", "3\n0 0 0\n1 0 0\n");
    dir.write("empty.tpoly", "");
    const std::string head = "TPOLYFILE SCALE 1 1 1 ROT 0 0 0 CENTER 0 0 0 FILE ";
    const std::string base = dir.path().string();
    EXPECT_NE(error_of(head + "word.tpoly " + kWhite, base)
                  .find("word.tpoly:3:3: expected a number after a polygon vertex, got 'zero'"),
              std::string::npos)
        << error_of(head + "word.tpoly " + kWhite, base);
    EXPECT_NE(error_of(head + "short.tpoly " + kWhite, base)
                  .find("short.tpoly:4:1: unexpected end of file, expected a number"),
              std::string::npos)
        << error_of(head + "short.tpoly " + kWhite, base);
    EXPECT_EQ(error_of(head + "empty.tpoly " + kWhite, base), "(no error)");
    EXPECT_NE(error_of(head + "none.tpoly " + kWhite, base)
                  .find("t.dat:3:51: TPOLYFILE 'none.tpoly': cannot open"),
              std::string::npos)
        << error_of(head + "none.tpoly " + kWhite, base);
}

// The feature scene's JSON sibling writes the three placements out as meshes: the same
// triangles, vertex for vertex, as the TPOLYFILE blocks make.
TEST(PolygonFile, FeatureSceneSiblingHasTheSameTriangles) {
    const std::string dir = std::string(FASTRT_SOURCE_DIR) + "/tests/scenes/tachyon_features/";
    const Scene dat = load_scene_file(dir + "tpoly_gem.dat");
    const Scene json = load_scene_file(dir + "tpoly_gem.json");
    ASSERT_EQ(dat.meshes.size(), 4u);  // three gems and the floor
    ASSERT_EQ(json.meshes.size(), dat.meshes.size());
    for (std::size_t i = 0; i < 3; ++i) {
        SCOPED_TRACE(i);
        const Mesh& a = dat.meshes[i];
        const Mesh& b = json.meshes[i];
        ASSERT_EQ(a.triangles.size(), 32u);
        ASSERT_EQ(b.triangles.size(), a.triangles.size());
        for (std::size_t t = 0; t < a.triangles.size(); ++t) {
            for (int k = 0; k < 3; ++k) {
                expect_vec(a.positions[a.triangles[t][k]], b.positions[b.triangles[t][k]]);
            }
        }
        expect_vec(json.materials[b.material].diffuse, dat.materials[a.material].diffuse);
    }
}

}  // namespace
}  // namespace fastrt
