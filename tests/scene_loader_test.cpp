// The JSON scene loader: values of a full scene, defaults, transforms, OBJ loading, and the
// exact one-line error message for each class of bad input (tests/scenes/bad/).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "common/scene/default_scene.h"
#include "common/scene/json_reader.h"
#include "common/scene/scene_loader.h"
#include "expect_vec.h"
#include "scene_errors.h"

namespace fastrt {
namespace {

using testing::load_error;
using testing::parse_error;

const std::string kScenes = std::string(FASTRT_SOURCE_DIR) + "/tests/scenes";

std::string good_path(const std::string& name) {
    return kScenes + "/good/" + name;
}
std::string bad_path(const std::string& name) {
    return kScenes + "/bad/" + name;
}

// Loading tests/scenes/bad/<name> fails with "<path><suffix>".
void expect_bad_file(const std::string& name, const std::string& suffix) {
    EXPECT_EQ(load_error(bad_path(name)), bad_path(name) + suffix);
}

// ---- valid scenes ----

TEST(SceneLoader, FullSceneValues) {
    const Scene s = load_scene_file(good_path("full.json"));
    EXPECT_EQ(s.width, 320);
    EXPECT_EQ(s.height, 240);
    expect_vec(s.camera.position, Vec3(0, 2, -6));
    expect_vec(s.camera.look_at, Vec3(0, 0.5f, 0));
    EXPECT_FLOAT_EQ(s.camera.fov_deg, 50.0f);
    expect_vec(s.background, Vec3(0.1f, 0.2f, 0.3f));
    expect_vec(s.ambient, Vec3(0.05f));

    // "mode": "naive" turns both off; "adaptive_shadows" then overrides one of them.
    EXPECT_FALSE(s.settings.adaptive_aa);
    EXPECT_TRUE(s.settings.adaptive_shadows);
    EXPECT_EQ(s.settings.aa_samples, 16);
    EXPECT_FLOAT_EQ(s.settings.aa_threshold, 0.02f);
    EXPECT_EQ(s.settings.shadow_samples, 25);
    EXPECT_EQ(s.settings.max_depth, 3);
    EXPECT_EQ(s.settings.seed, 42u);
}

TEST(SceneLoader, MaterialsKeepFileOrderAfterDefault) {
    const Scene s = load_scene_file(good_path("full.json"));
    ASSERT_EQ(s.materials.size(), 4u);
    // The user's "default" replaces the built-in one at index 0; the others keep file order.
    EXPECT_EQ(s.materials[0].name, "default");
    expect_vec(s.materials[0].diffuse, Vec3(0.5f));
    EXPECT_EQ(s.materials[1].name, "red");
    EXPECT_EQ(s.materials[2].name, "glass");
    EXPECT_EQ(s.materials[3].name, "mirror");
    expect_vec(s.materials[1].specular, Vec3(0.3f));  // a number means grey
    EXPECT_FLOAT_EQ(s.materials[1].shininess, 40.0f);
    expect_vec(s.materials[2].specular, Vec3(1, 0.9f, 0.8f));
    EXPECT_FLOAT_EQ(s.materials[2].transmit, 0.9f);
    EXPECT_FLOAT_EQ(s.materials[2].ior, 1.33f);
    EXPECT_FLOAT_EQ(s.materials[3].reflect, 1.0f);
    // Fields left out take the Material defaults.
    const Material defaults;
    expect_vec(s.materials[3].diffuse, defaults.diffuse);
    EXPECT_FLOAT_EQ(s.materials[3].ior, defaults.ior);
}

TEST(SceneLoader, Lights) {
    const Scene s = load_scene_file(good_path("full.json"));
    ASSERT_EQ(s.lights.size(), 4u);
    EXPECT_EQ(s.lights[0].type, LightType::Point);
    expect_vec(s.lights[0].position, Vec3(4, 8, -4));
    expect_vec(s.lights[0].color, Vec3(0.5f));  // intensity multiplies color
    EXPECT_EQ(s.lights[1].type, LightType::Directional);
    expect_vec(s.lights[1].direction, Vec3(0, -1, 0));  // normalised
    expect_vec(s.lights[1].color, Vec3(0.25f));
    EXPECT_EQ(s.lights[2].type, LightType::Rect);
    expect_vec(s.lights[2].corner, Vec3(-1, 5, -1));
    expect_vec(s.lights[2].edge_u, Vec3(2, 0, 0));
    expect_vec(s.lights[2].edge_v, Vec3(0, 0, 2));
    expect_vec(s.lights[2].color, Vec3(1.0f));  // default color
    EXPECT_EQ(s.lights[3].type, LightType::Sphere);
    expect_vec(s.lights[3].position, Vec3(3, 5, 0));
    EXPECT_FLOAT_EQ(s.lights[3].radius, 0.5f);
}

TEST(SceneLoader, ShapesAndTransforms) {
    const Scene s = load_scene_file(good_path("full.json"));
    ASSERT_EQ(s.spheres.size(), 2u);
    EXPECT_EQ(s.spheres[0].material, 1u);
    // Uniform scale 2 then translate: centre (1,0,0) -> (2,3,0), radius 0.5 -> 1.
    expect_vec(s.spheres[1].center, Vec3(2, 3, 0));
    EXPECT_FLOAT_EQ(s.spheres[1].radius, 1.0f);
    EXPECT_EQ(s.spheres[1].material, 2u);

    ASSERT_EQ(s.planes.size(), 1u);
    expect_vec(s.planes[0].normal, Vec3(0, 1, 0));
    EXPECT_EQ(s.planes[0].material, 0u);  // no "material": the default

    ASSERT_EQ(s.meshes.size(), 4u);
    // The triangle, rotated 90 degrees about Z then moved by (5,0,0): (1,0,0) -> (5,1,0).
    const Mesh& tri = s.meshes[0];
    EXPECT_EQ(tri.material, 3u);
    ASSERT_EQ(tri.positions.size(), 3u);
    expect_vec(tri.positions[1], Vec3(5, 1, 0));
    expect_vec(tri.positions[2], Vec3(4, 0, 0));
}

TEST(SceneLoader, ObjFileWithoutNormals) {
    const Scene s = load_scene_file(good_path("full.json"));
    const Mesh& pyramid = s.meshes[1];
    EXPECT_EQ(pyramid.material, 1u);
    EXPECT_EQ(pyramid.positions.size(), 5u);
    EXPECT_EQ(pyramid.triangles.size(), 6u);  // the quad base becomes two triangles
    EXPECT_TRUE(pyramid.normals.empty());
    // Scale [1,2,1] then translate (0,0,3): the apex (0,2,0) -> (0,4,3).
    expect_vec(pyramid.positions[4], Vec3(0, 4, 3));
    for (const UVec3& t : pyramid.triangles) {
        EXPECT_LT(std::max({t.x, t.y, t.z}), 5u);
    }
}

TEST(SceneLoader, ObjFileWithNormals) {
    const Scene s = load_scene_file(good_path("full.json"));
    const Mesh& smooth = s.meshes[2];
    ASSERT_EQ(smooth.positions.size(), 3u);
    ASSERT_EQ(smooth.normals.size(), 3u);
    ASSERT_EQ(smooth.triangles.size(), 1u);
    expect_vec(smooth.normals[0], Vec3(0, 0, 1));  // normalised
    expect_vec(smooth.normals[2], Vec3(0, 0, -1));
}

TEST(SceneLoader, InlineMeshMirroredFlipsWindingAndNormals) {
    const Scene s = load_scene_file(good_path("full.json"));
    const Mesh& quad = s.meshes[3];
    ASSERT_EQ(quad.positions.size(), 4u);
    ASSERT_EQ(quad.triangles.size(), 2u);  // flat index list
    expect_vec(quad.positions[1], Vec3(-1, 0, 0));
    // A mirror reverses the winding so that the geometric normal keeps facing the same way as
    // the (transformed) shading normals.
    EXPECT_EQ(quad.triangles[0], UVec3(0, 2, 1));
    expect_vec(quad.normals[0], Vec3(0, 0, 1));
    const DVec3 a = quad.positions[quad.triangles[0].x];
    const DVec3 b = quad.positions[quad.triangles[0].y];
    const DVec3 c = quad.positions[quad.triangles[0].z];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), DVec3(quad.normals[0])), 0.0);
}

TEST(SceneLoader, RotatedMeshNormals) {
    const Scene s = parse_scene_json(R"({"objects": [{"type": "mesh",
        "positions": [[0, 0, 0], [1, 0, 0], [0, 0, 1]], "indices": [[0, 1, 2]],
        "normals": [[0, 1, 0], [0, 1, 0], [0, 1, 0]],
        "transform": {"scale": [1, 4, 1], "rotate_deg": [90, 0, 0]}}]})",
                                     "scene.json", "");
    ASSERT_EQ(s.meshes.size(), 1u);
    // Scaling by 4 along Y keeps the Y normal; rotating 90 degrees about X takes +Y to +Z.
    expect_vec(s.meshes[0].normals[0], Vec3(0, 0, 1), 1e-5f);
    expect_vec(s.meshes[0].positions[2], Vec3(0, -1, 0), 1e-5f);
}

TEST(SceneLoader, EmptySceneTakesDefaults) {
    const Scene s = parse_scene_json("{}", "scene.json", "");
    const Scene defaults;
    EXPECT_EQ(s.width, 800);
    EXPECT_EQ(s.height, 600);
    expect_vec(s.camera.position, defaults.camera.position);
    EXPECT_FLOAT_EQ(s.camera.fov_deg, defaults.camera.fov_deg);
    expect_vec(s.background, Vec3(0.0f));
    expect_vec(s.ambient, Vec3(0.1f));
    EXPECT_TRUE(s.settings.adaptive_aa);
    EXPECT_TRUE(s.settings.adaptive_shadows);
    EXPECT_EQ(s.settings.aa_samples, 9);
    EXPECT_FLOAT_EQ(s.settings.aa_threshold, 0.01f);
    EXPECT_EQ(s.settings.seed, 1u);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "default");
    EXPECT_TRUE(s.lights.empty());
    EXPECT_TRUE(s.spheres.empty() && s.planes.empty() && s.meshes.empty());
}

TEST(SceneLoader, ZeroAreaTrianglesAreKept) {
    const Scene s = parse_scene_json(
        R"({"objects": [{"type": "triangle", "vertices": [[0, 0, 0], [1, 0, 0], [2, 0, 0]]}]})",
        "scene.json", "");
    ASSERT_EQ(s.meshes.size(), 1u);
    EXPECT_EQ(s.meshes[0].triangles.size(), 1u);
}

TEST(SceneLoader, DocumentationExample) {
    // tests/scenes/good/doc_example.json is the complete example of docs/scene-format.md.
    const Scene s = load_scene_file(good_path("doc_example.json"));
    EXPECT_EQ(s.materials.size(), 5u);
    EXPECT_EQ(s.lights.size(), 4u);
    EXPECT_EQ(s.spheres.size(), 2u);
    EXPECT_EQ(s.planes.size(), 1u);
    EXPECT_EQ(s.meshes.size(), 3u);
}

TEST(SceneLoader, DefaultScene) {
    if (default_scene_json().empty()) GTEST_SKIP() << "scenes/default.json is empty";
    const Scene s = load_default_scene();
    EXPECT_GE(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].name, "default");
    EXPECT_GT(s.spheres.size() + s.planes.size() + s.meshes.size(), 0u);
}

// ---- one test per class of error, with the exact message ----

TEST(SceneLoaderErrors, SyntaxErrorHasLineAndColumn) {
    expect_bad_file("syntax_error.json",
                    ":4:57: syntax error while parsing object key - unexpected '}'; expected "
                    "string literal");
}

TEST(SceneLoaderErrors, EmptyFile) {
    expect_bad_file("empty_file.json",
                    ":1:1: syntax error while parsing value - unexpected end of input; expected "
                    "'[', '{', or a literal");
}

TEST(SceneLoaderErrors, WrongType) {
    expect_bad_file("wrong_type.json", ": camera.fov_deg: expected a number, got string");
}

TEST(SceneLoaderErrors, RootMustBeAnObject) {
    expect_bad_file("root_not_object.json", ": expected an object, got array");
}

TEST(SceneLoaderErrors, MissingRequiredField) {
    expect_bad_file("missing_field.json", ": objects[0]: missing required field \"radius\"");
}

TEST(SceneLoaderErrors, NegativeRadius) {
    expect_bad_file("negative_radius.json", ": objects[3].radius: must be in [0, 1e+17], got -1");
}

TEST(SceneLoaderErrors, ZeroLengthNormal) {
    expect_bad_file("zero_normal.json", ": objects[0].normal: must be non-zero, got [0, 0, 0]");
}

TEST(SceneLoaderErrors, InfiniteNumber) {
    expect_bad_file("inf_number.json", ": camera.position[1]: must be finite");
}

TEST(SceneLoaderErrors, UnknownKeyWithSuggestion) {
    expect_bad_file("unknown_key.json",
                    ": objects[0].radus: unknown key; did you mean \"radius\"?");
    expect_bad_file("unknown_top_level_key.json",
                    ": lihgts: unknown key; did you mean \"lights\"?");
}

TEST(SceneLoaderErrors, UnknownKeyWithoutNearName) {
    EXPECT_EQ(parse_error(R"({"image": {"size": 3}})"),
              "scene.json: image.size: unknown key (expected one of: width, height)");
}

TEST(SceneLoaderErrors, UnknownTypes) {
    expect_bad_file("unknown_object_type.json",
                    ": objects[0].type: unknown object type \"sphre\"; did you mean \"sphere\"?");
    expect_bad_file("unknown_light_type.json",
                    ": lights[0].type: unknown light type \"spot\" (expected one of: point, "
                    "directional, rect, sphere)");
    expect_bad_file("bad_sampling_mode.json",
                    ": sampling.mode: unknown sampling mode \"adaptiv\"; did you mean "
                    "\"adaptive\"?");
}

TEST(SceneLoaderErrors, UnknownMaterialWithSuggestion) {
    expect_bad_file("unknown_material.json",
                    ": objects[0].material: unknown material \"rde\"; did you mean \"red\"?");
}

TEST(SceneLoaderErrors, MissingMeshFile) {
    // The name as written, then the path it was looked for at: beside the scene file.
    expect_bad_file("missing_mesh_file.json", ": objects[2].file: cannot open \"model.obj\" at \"" +
                                                  bad_path("model.obj") +
                                                  "\" (No such file or directory)");
}

TEST(SceneLoaderErrors, ZeroPixelImage) {
    expect_bad_file("zero_pixel_image.json", ": image.width: must be in [1, 65536], got 0");
}

TEST(SceneLoaderErrors, TooLargeImage) {
    expect_bad_file("too_large_image.json",
                    ": image: too large, 30000x20000 = 600000000 pixels (max 268435456)");
    expect_bad_file("too_wide_image.json", ": image.width: must be in [1, 65536], got 70000");
}

TEST(SceneLoaderErrors, IndexOutOfRange) {
    expect_bad_file("inline_index_out_of_range.json",
                    ": objects[0].indices[1][2]: index 3 out of range; the mesh has 3 positions");
    expect_bad_file("obj_index_out_of_range.json",
                    ": objects[0].file: \"bad_index.obj\": triangle 2 refers to vertex 4, but the "
                    "file has 3 vertices");
}

TEST(SceneLoaderErrors, EmptyMesh) {
    expect_bad_file("empty_mesh.json", ": objects[0].positions: must not be empty");
}

TEST(SceneLoaderErrors, DuplicateKey) {
    expect_bad_file("duplicate_key.json", ": camera.fov_deg: duplicate key");
}

TEST(SceneLoaderErrors, DeepNesting) {
    // The root object is level 1, "objects" level 2; the 64th '[' opens level 65.
    expect_bad_file("deep_nesting.json", ":1:76: nesting deeper than 64 levels");
}

TEST(SceneLoaderErrors, CameraGeometry) {
    expect_bad_file("camera_position_is_look_at.json",
                    ": camera: position and look_at must differ, both are [1, 2, 3]");
    expect_bad_file("camera_up_parallel.json",
                    ": camera.up: must not be parallel to the view direction");
}

TEST(SceneLoaderErrors, Ranges) {
    expect_bad_file("reflect_out_of_range.json",
                    ": materials.chrome.reflect: must be in [0, 1], got 1.5");
    expect_bad_file("negative_color.json", ": background[1]: must be in [0, 1000000], got -0.5");
    expect_bad_file("too_many_samples.json",
                    ": sampling.aa_samples: must be in [1, 1024], got 5000");
    expect_bad_file("fractional_integer.json",
                    ": sampling.max_depth: expected an integer, got 2.5");
    expect_bad_file("parallel_rect_edges.json",
                    ": lights[0].edge_v: must not be parallel to edge_u");
    expect_bad_file("non_uniform_sphere_scale.json",
                    ": objects[0].transform.scale: spheres take a uniform scale only, got [1, 2, "
                    "1]");
}

TEST(SceneLoaderErrors, Files) {
    EXPECT_EQ(load_error("no/such/scene.json"),
              "no/such/scene.json: cannot open scene file (No such file or directory)");
    EXPECT_EQ(load_error("scene.obj"),
              "scene.obj: unknown scene format (expected .json, .dat or .ac)");
}

TEST(SceneLoaderErrors, InlineSourceName) {
    EXPECT_EQ(
        parse_error(R"({"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": -1}]})"),
        "scene.json: objects[0].radius: must be in [0, 1e+17], got -1");
    EXPECT_EQ(parse_error("{\n  \"a\": 1,\n}"),
              "scene.json:3:1: syntax error while parsing object key - unexpected '}'; expected "
              "string literal");
}

// Every file in tests/scenes/bad/ fails with a SceneError whose message starts with its name.
TEST(SceneLoaderErrors, EveryBadFileFails) {
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(kScenes + "/bad")) {
        if (entry.path().extension() == ".json") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    EXPECT_GE(files.size(), 20u);
    for (const std::string& file : files) {
        const std::string message = load_error(file);
        EXPECT_EQ(message.rfind(file + ":", 0), 0u) << file << " gave: " << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

// ---- the helpers behind the messages ----

TEST(SceneLoaderHelpers, FormatNumber) {
    EXPECT_EQ(format_number(-1), "-1");
    EXPECT_EQ(format_number(0.1), "0.1");
    EXPECT_EQ(format_number(5000), "5000");
    EXPECT_EQ(format_number(1.5e30), "1.5e+30");
    EXPECT_EQ(format_vec3(Vec3(0.1f, -2.0f, 0.5f)), "[0.1, -2, 0.5]");
    EXPECT_EQ(format_number(static_cast<double>(0.1f)), "0.10000000149011612");
}

TEST(SceneLoaderHelpers, NearestName) {
    const std::vector<std::string> keys = {"center", "radius", "material"};
    EXPECT_EQ(nearest_name("radus", keys).value_or(""), "radius");
    EXPECT_EQ(nearest_name("Centre", keys).value_or(""), "center");  // case, transposition
    EXPECT_FALSE(nearest_name("colour", keys).has_value());
}

TEST(SceneLoaderHelpers, LineAndColumn) {
    EXPECT_EQ(line_and_column("ab\ncd", 0), std::make_pair(std::size_t{1}, std::size_t{1}));
    EXPECT_EQ(line_and_column("ab\ncd", 4), std::make_pair(std::size_t{2}, std::size_t{2}));
    EXPECT_EQ(line_and_column("ab\n", 99), std::make_pair(std::size_t{2}, std::size_t{1}));
}

}  // namespace
}  // namespace fastrt

namespace fastrt {
namespace {

TEST(SceneLoaderSampling, ShadowProbesAreFourFiveOrNine) {
    EXPECT_EQ(parse_scene_json(R"({"sampling": {"shadow_probes": 9}})", "s.json", "")
                  .settings.shadow_probes,
              9);
    EXPECT_EQ(parse_scene_json("{}", "s.json", "").settings.shadow_probes, 5);
    try {
        parse_scene_json(R"({"sampling": {"shadow_probes": 6}})", "scene.json", "");
        FAIL() << "6 probes accepted";
    } catch (const SceneError& e) {
        EXPECT_STREQ(e.what(), "scene.json: sampling.shadow_probes: must be 4, 5 or 9, got 6");
    }
}

}  // namespace
}  // namespace fastrt
