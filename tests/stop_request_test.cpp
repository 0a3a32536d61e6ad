// The stop request (common/base/stop_request.h) as each long stage sees it: with a request
// pending, loading (JSON, OBJ, Tachyon), encoding, decoding, the BVH build and a tile all end
// with StopRequested instead of running to their end. Also the two bounds on what a small
// input can ask for: the ray-tree budget per camera ray and the INCLUDE expansion limit.
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "ray_tree_bomb.h"

#include "common/base/stop_request.h"
#include "common/codec/scene_codec.h"
#include "common/render/accel.h"
#include "common/render/integrator.h"
#include "common/scene/obj_mesh.h"
#include "common/scene/scene_loader.h"
#include "common/scene/tachyon/tachyon_loader.h"
#include "temp_folder_test.h"
#include "test_render.h"

namespace fastrt {
namespace {

double time_scale() {
    const char* scale = std::getenv("FASTRT_TIME_SCALE");
    return scale != nullptr && std::atof(scale) > 0 ? std::atof(scale) : 1.0;
}

// An OBJ grid of n x n vertices and 2 (n-1)^2 triangles.
std::string obj_grid(int n) {
    std::ostringstream out;
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) out << "v " << x << " " << y << " 0\n";
    }
    for (int y = 0; y + 1 < n; ++y) {
        for (int x = 0; x + 1 < n; ++x) {
            const int i = y * n + x + 1;
            out << "f " << i << " " << i + 1 << " " << i + n << "\n";
            out << "f " << i + 1 << " " << i + n + 1 << " " << i + n << "\n";
        }
    }
    return out.str();
}

// A JSON scene with an inline mesh of n x n vertices.
std::string json_grid_scene(int n) {
    std::ostringstream out;
    out << R"({"image": {"width": 8, "height": 8},
  "camera": {"position": [0, 0, -10], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 50},
  "lights": [{"type": "point", "position": [0, 5, -5]}],
  "objects": [{"type": "mesh", "positions": [)";
    for (int i = 0; i < n * n; ++i) out << (i ? "," : "") << "[" << i % n << "," << i / n << ",0]";
    out << R"(], "indices": [)";
    for (int y = 0; y + 1 < n; ++y) {
        for (int x = 0; x + 1 < n; ++x) {
            const int i = y * n + x;
            out << (y || x ? "," : "") << i << "," << i + 1 << "," << i + n;
        }
    }
    out << "]}]}";
    return out.str();
}

Scene grid_scene(int n) {
    std::istringstream in(obj_grid(n));
    Scene scene = parse_scene_json(json_grid_scene(2), "grid.json", "");
    scene.meshes[0] = read_obj_mesh(in);
    return scene;
}

// Every case leaves the process without a pending request, whatever it asserted.
class StopRequest : public ::testing::Test {
  protected:
    void TearDown() override { clear_stop_request(); }
};

TEST_F(StopRequest, KeepsTheFirstSignal) {
    EXPECT_FALSE(stop_requested());
    request_stop(SIGUSR1);
    request_stop(SIGTERM);
    EXPECT_TRUE(stop_requested());
    EXPECT_EQ(stop_request_signal(), SIGUSR1);
    try {
        throw_if_stop_requested();
        ADD_FAILURE() << "no StopRequested";
    } catch (const StopRequested& e) {
        EXPECT_EQ(e.signal(), SIGUSR1);
    }
}

TEST_F(StopRequest, EndsTheJsonLoad) {
    const std::string text = json_grid_scene(100);
    request_stop(SIGTERM);
    EXPECT_THROW(parse_scene_json(text, "grid.json", ""), StopRequested);
}

TEST_F(StopRequest, EndsTheObjLoad) {
    std::istringstream in(obj_grid(100));
    request_stop(SIGINT);
    EXPECT_THROW(read_obj_mesh(in), StopRequested);
}

TEST_F(StopRequest, EndsTheTachyonLoad) {
    std::string text = "BEGIN_SCENE\nRESOLUTION 8 8\n";
    for (int i = 0; i < 100; ++i) {
        text += "SPHERE CENTER " + std::to_string(i) +
                " 0 0 RAD 0.5 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 COLOR 1 1 1 "
                "TEXFUNC 0\n";
    }
    text += "END_SCENE\n";
    request_stop(SIGTERM);
    EXPECT_THROW(parse_scene_tachyon(text, "t.dat", "", {}), StopRequested);
}

TEST_F(StopRequest, EndsTheSceneEncoding) {
    const Scene scene = grid_scene(100);
    request_stop(SIGTERM);
    EXPECT_THROW(encode_scene(scene), StopRequested);
}

TEST_F(StopRequest, EndsTheSceneDecoding) {
    const std::vector<std::uint8_t> bytes = encode_scene(grid_scene(100));
    request_stop(SIGTERM);
    EXPECT_THROW(decode_scene(bytes), StopRequested);
}

TEST_F(StopRequest, CancelsTheBvhBuild) {
    const Scene scene = grid_scene(150);
    request_stop(SIGTERM);
    EXPECT_THROW(Accel accel(scene), StopRequested);
}

TEST_F(StopRequest, EndsATileBetweenPixels) {
    const Scene scene = grid_scene(10);
    const RenderContext context(scene, scene.settings);
    TileRenderer renderer(context, 2);
    request_stop(SIGUSR1);
    EXPECT_THROW(renderer.render(Tile{0, 0, 8, 8}), StopRequested);
}

TEST(RayTreeBudget, BoundsTheRaysOfEveryCameraRay) {
    const Scene scene = parse_scene_json(testing::kRayTreeBomb, "bomb.json", "");
    const auto t0 = std::chrono::steady_clock::now();
    const testing::Render r = testing::render(scene, scene.settings, 1, 1);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(seconds, 2.0 * time_scale());
    EXPECT_GT(r.stats.secondary, 0u);
    EXPECT_LE(r.stats.secondary,
              r.stats.primary() * static_cast<std::uint64_t>(kMaxSecondaryRaysPerCameraRay));
    const Vec3 c = r.image.at(0, 0);
    EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z));
}

TEST(RayTreeBudget, CutsTheSameBranchesForAnyThreadCountAndTileShape) {
    Scene scene = parse_scene_json(testing::kRayTreeBomb, "bomb.json", "");
    scene.width = 4;
    scene.height = 3;
    const testing::Render one = testing::render(scene, scene.settings, 1, 1);
    const testing::Render four = testing::render(scene, scene.settings, 4, 3);
    // (Ray counts differ: tile borders trace their shared pixel corners twice.)
    EXPECT_TRUE(testing::bit_identical(one.image, four.image));
}

class IncludeLimit : public testing::TempFolderTest {
  protected:
    IncludeLimit() : TempFolderTest("fastrt_include_limit_") {}
    void write(const std::string& name, const std::string& text) {
        std::ofstream(file(name), std::ios::binary) << text;
    }
    std::string error_of(const std::string& top) {
        try {
            load_scene_tachyon_file(file(top));
        } catch (const SceneError& e) {
            return e.what();
        }
        return "(no error)";
    }
};

// 40 files that each INCLUDE the next twice: 2^40 expansions if nothing stopped them.
TEST_F(IncludeLimit, StopsAnIncludeBombAtItsPlace) {
    const std::string sphere =
        "SPHERE CENTER 0 0 5 RAD 0.5 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 COLOR "
        "1 1 1 TEXFUNC 0\n";
    for (int i = 0; i < 40; ++i) {
        const std::string next = "f" + std::to_string(i + 1) + ".dat";
        write("f" + std::to_string(i) + ".dat",
              sphere + (i + 1 < 40 ? "INCLUDE " + next + "\nINCLUDE " + next + "\n" : ""));
    }
    write("top.dat", "BEGIN_SCENE\nRESOLUTION 8 8\nINCLUDE f0.dat\nEND_SCENE\n");
    const auto t0 = std::chrono::steady_clock::now();
    const std::string error = error_of("top.dat");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(seconds, 2.0 * time_scale());
    // Depth first, the 4097th expansion is f39 from the first INCLUDE line of an f38.
    EXPECT_EQ(error, file("f38.dat") +
                         ":2:9: INCLUDE 'f39.dat': more than 4096 INCLUDEs expanded in all "
                         "(each file counts every time)");
}

TEST_F(IncludeLimit, AcceptsTheSameFileIncludedOftenWithinTheLimit) {
    write("one.dat",
          "SPHERE CENTER 0 0 5 RAD 0.5 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 "
          "COLOR 1 1 1 TEXFUNC 0\n");
    std::string top = "BEGIN_SCENE\nRESOLUTION 8 8\n";
    for (int i = 0; i < 1000; ++i) top += "INCLUDE one.dat\n";
    write("top.dat", top + "END_SCENE\n");
    EXPECT_EQ(load_scene_tachyon_file(file("top.dat")).spheres.size(), 1000u);
}

}  // namespace
}  // namespace fastrt
