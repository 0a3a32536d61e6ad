// Every hostile scene file in tests/scenes/bad/, run through the real fastrt program: exit code
// 2, exactly one line on stderr that is the expected message (beginning with the path as given
// on the command line), nothing on stdout, no output file, and quickly (docs/robustness.md).
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "bad_input_cli.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

using BadFile = testing::BadInput;

// clang-format off
const BadFile kBadFiles[] = {
    {"bad_sampling_mode.json",
     "bad_sampling_mode.json: sampling.mode: unknown sampling mode \"adaptiv\"; did you mean \"adaptive\"?"},
    {"zero_corner_sample_factor.json",
     "zero_corner_sample_factor.json: sampling.corner_sample_factor: must be in [1, 16], got 0"},
    {"negative_noise_sigmas.json",
     "negative_noise_sigmas.json: sampling.aa_noise_sigmas: must be in [0, 16], got -0.5"},
    {"huge_corner_weight.json",
     "huge_corner_weight.json: sampling.aa_corner_weight: must be in [0, 64], got 100"},
    {"binary_garbage.json",
     "binary_garbage.json:1:1: syntax error while parsing value - invalid literal; last read: '\211'"},
    {"camera_position_is_look_at.json",
     "camera_position_is_look_at.json: camera: position and look_at must differ, both are [1, 2, 3]"},
    {"camera_up_parallel.json",
     "camera_up_parallel.json: camera.up: must not be parallel to the view direction"},
    {"comment_in_json.json",
     "comment_in_json.json:2:3: syntax error while parsing object key - invalid literal; last read: '{<U+000A>  /'; expected string literal"},
    {"cylinder_zero_axis.json",
     "cylinder_zero_axis.json: objects[0].axis: must be non-zero, got [0, 0, 0]"},
    {"deep_nesting.json",
     "deep_nesting.json:1:76: nesting deeper than 64 levels"},
    {"deep_nesting_100k.json",
     "deep_nesting_100k.json:1:76: nesting deeper than 64 levels"},
    {"direction_without_spot.json",
     "direction_without_spot.json: lights[0].direction: only a spotlight has a direction; add \"spot\""},
    {"duplicate_key.json",
     "duplicate_key.json: camera.fov_deg: duplicate key"},
    {"empty_file.json",
     "empty_file.json:1:1: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal"},
    {"empty_mesh.json",
     "empty_mesh.json: objects[0].positions: must not be empty"},
    {"flat_background_gradient.json",
     "flat_background_gradient.json: background_gradient.top_value: must differ from bottom_value, both are 1"},
    {"float_overflow.json",
     "float_overflow.json: objects[0].radius: too large for single precision, got 1e+39"},
    {"fractional_integer.json",
     "fractional_integer.json: sampling.max_depth: expected an integer, got 2.5"},
    {"frustum_inverted.json",
     "frustum_inverted.json: camera.frustum[1]: right must be > left (1), got -1"},
    {"frustum_three_numbers.json",
     "frustum_three_numbers.json: camera.frustum: expected an array of 4 numbers [left, right, bottom, top], got 3 elements"},
    {"huge_integer.json",
     "huge_integer.json: sampling.seed: too large, got 1.2345678901234568e+29"},
    {"inf_number.json",
     "inf_number.json: camera.position[1]: must be finite"},
    {"infinity_token.json",
     "infinity_token.json:2:22: syntax error while parsing value - invalid number; expected digit after '-'; last read: '-I'"},
    {"inline_index_out_of_range.json",
     "inline_index_out_of_range.json: objects[0].indices[1][2]: index 3 out of range; the mesh has 3 positions"},
    {"invalid_utf8_string.json",
     "invalid_utf8_string.json:2:19: syntax error while parsing value - invalid string: ill-formed UTF-8 byte; last read: '\"caf\303('"},
    {"linear_fog_end_before_start.json",
     "linear_fog_end_before_start.json: fog.end: linear fog needs end > start (10), got 5"},
    {"lone_surrogate.json",
     "lone_surrogate.json:2:21: syntax error while parsing value - invalid string: surrogate U+D800..U+DBFF must be followed by U+DC00..U+DFFF; last read: '\"\\ud800\"'"},
    {"material_not_object.json",
     "material_not_object.json: materials.red: expected an object, got array"},
    {"mesh_file_is_device.json",
     "mesh_file_is_device.json: objects[0].file: \"/dev/zero\" is not a regular file"},
    {"mesh_file_is_directory.json",
     "mesh_file_is_directory.json: objects[0].file: \".\" is not a regular file"},
    {"mesh_file_wrong_type.json",
     "mesh_file_wrong_type.json: objects[0].file: expected a string, got number"},
    {"million_square_image.json",
     "million_square_image.json: image.width: too large, got 1000000 (max 65536)"},
    {"missing_field.json",
     "missing_field.json: objects[0]: missing required field \"radius\""},
    {"missing_mesh_file.json",
     "missing_mesh_file.json: objects[2].file: cannot open \"model.obj\""},
    {"nan_token.json",
     "nan_token.json:2:25: syntax error while parsing value - invalid literal; last read: '\"fov_deg\": N'"},
    {"negative_ao_samples.json",
     "negative_ao_samples.json: ambient_occlusion.samples: must be in [0, 1024], got -1"},
    {"negative_color.json",
     "negative_color.json: background[1]: must be in [0, 1000000], got -0.5"},
    {"negative_image_side.json",
     "negative_image_side.json: image.height: must be >= 1, got -48"},
    {"negative_radius.json",
     "negative_radius.json: objects[3].radius: must be in [0, 1e+17], got -1"},
    {"non_uniform_sphere_scale.json",
     "non_uniform_sphere_scale.json: objects[0].transform.scale: spheres take a uniform scale only, got [1, 2, 1]"},
    {"nul_byte.json",
     "nul_byte.json:1:27: syntax error while parsing object - unexpected end of input; expected '}'"},
    {"obj_garbage.json",
     "obj_garbage.json: objects[0].file: \"garbage.obj\": no triangles in the file"},
    {"obj_huge_index.json",
     "obj_huge_index.json: objects[0].file: \"huge_index.obj\": line 4: index 99999999999999999999 is too large"},
    {"obj_index_out_of_range.json",
     "obj_index_out_of_range.json: objects[0].file: \"bad_index.obj\": triangle 2 refers to vertex 4, but the file has 3 vertices"},
    {"obj_negative_index.json",
     "obj_negative_index.json: objects[0].file: \"negative_index.obj\": triangle 2 refers to vertex -1, but the file has 3 vertices"},
    {"obj_overflow_vertex.json",
     "obj_overflow_vertex.json: objects[0].file: \"overflow_vertex.obj\": vertex 2 is not finite"},
    {"obj_two_vertex_face.json",
     "obj_two_vertex_face.json: objects[0].file: \"two_vertex_face.obj\": no triangles in the file"},
    {"obj_zero_index.json",
     "obj_zero_index.json: objects[0].file: \"zero_index.obj\": Failed parse `f' line(e.g. zero value for face index. line 5.)"},
    {"objects_not_array.json",
     "objects_not_array.json: objects: expected an array, got object"},
    {"parallel_rect_edges.json",
     "parallel_rect_edges.json: lights[0].edge_v: must not be parallel to edge_u"},
    {"reflect_out_of_range.json",
     "reflect_out_of_range.json: materials.chrome.reflect: must be in [0, 1], got 1.5"},
    {"ring_outer_below_inner.json",
     "ring_outer_below_inner.json: objects[0].outer: must be >= inner (2), got 1"},
    {"root_not_object.json",
     "root_not_object.json: expected an object, got array"},
    {"root_string.json",
     "root_string.json: expected an object, got string"},
    {"seed_negative.json",
     "seed_negative.json: sampling.seed: must be >= 0, got -1"},
    {"single_quotes.json",
     "single_quotes.json:2:3: syntax error while parsing object key - invalid literal; last read: '{<U+000A>  ''; expected string literal"},
    {"spot_start_after_end.json",
     "spot_start_after_end.json: lights[0].spot.falloff_start: must be <= falloff_end (20), got 30"},
    {"spot_without_direction.json",
     "spot_without_direction.json: lights[0]: missing required field \"direction\""},
    {"syntax_error.json",
     "syntax_error.json:4:57: syntax error while parsing object key - unexpected '}'; expected string literal"},
    {"too_large_image.json",
     "too_large_image.json: image: too large, 30000x20000 = 600000000 pixels (max 268435456)"},
    {"too_many_samples.json",
     "too_many_samples.json: sampling.aa_samples: must be in [1, 1024], got 5000"},
    {"too_wide_image.json",
     "too_wide_image.json: image.width: too large, got 70000 (max 65536)"},
    {"trailing_garbage.json",
     "trailing_garbage.json:2:1: syntax error while parsing value - unexpected '{'; expected end of input"},
    {"truncated.json",
     "truncated.json:4:49: syntax error while parsing object key - invalid string: missing closing quote; last read: '\"rad'; expected string literal"},
    {"truncated_after_value.json",
     "truncated_after_value.json:2:36: syntax error while parsing object - unexpected end of input; expected '}'"},
    {"unknown_fog_mode.json",
     "unknown_fog_mode.json: fog.mode: unknown fog mode \"exp3\"; did you mean \"exp\"?"},
    {"unknown_key.json",
     "unknown_key.json: objects[0].radus: unknown key; did you mean \"radius\"?"},
    {"unknown_light_type.json",
     "unknown_light_type.json: lights[0].type: unknown light type \"spot\" (expected one of: point, directional, rect, sphere)"},
    {"unknown_material.json",
     "unknown_material.json: objects[0].material: unknown material \"rde\"; did you mean \"red\"?"},
    {"unknown_object_type.json",
     "unknown_object_type.json: objects[0].type: unknown object type \"sphre\"; did you mean \"sphere\"?"},
    {"unknown_projection.json",
     "unknown_projection.json: camera.projection: unknown projection \"orthograhpic\"; did you mean \"orthographic\"?"},
    {"unknown_top_level_key.json",
     "unknown_top_level_key.json: lihgts: unknown key; did you mean \"lights\"?"},
    {"vec3_string_component.json",
     "vec3_string_component.json: lights[0].position[1]: expected a number, got string"},
    {"vec3_two_elements.json",
     "vec3_two_elements.json: camera.position: expected an array of 3 numbers, got 2 elements"},
    {"wrong_type.json",
     "wrong_type.json: camera.fov_deg: expected a number, got string"},
    {"zero_attenuation.json",
     "zero_attenuation.json: lights[0].attenuation: must not be all zero (the light would be infinite)"},
    {"zero_normal.json",
     "zero_normal.json: objects[0].normal: must be non-zero, got [0, 0, 0]"},
    {"zero_pixel_image.json",
     "zero_pixel_image.json: image.width: must be >= 1, got 0"},
    {"value_ambient_reflectance_huge.json",
     "value_ambient_reflectance_huge.json: materials.m.ambient[0]: must be in [0, 10], got 11"},
    {"value_ao_color_huge.json",
     "value_ao_color_huge.json: ambient_occlusion.color: must be in [0, 1000000], got 3e+38"},
    {"value_ao_rescale_huge.json",
     "value_ao_rescale_huge.json: ambient_occlusion.rescale_direct: must be in [0, 10], got 1e+30"},
    {"value_background_huge.json",
     "value_background_huge.json: background[0]: must be in [0, 1000000], got 3.4e+38"},
    {"value_diffuse_huge.json",
     "value_diffuse_huge.json: materials.m.diffuse[0]: must be in [0, 10], got 3e+38"},
    {"value_fog_color_huge.json",
     "value_fog_color_huge.json: fog.color[0]: must be in [0, 1000000], got 10000000"},
    {"value_gradient_color_huge.json",
     "value_gradient_color_huge.json: background_gradient.top_color[2]: must be in [0, 1000000], got 3e+38"},
    {"value_light_color_huge.json",
     "value_light_color_huge.json: lights[0].color[0]: must be in [0, 1000000], got 3e+38"},
    {"value_light_color_times_intensity.json",
     "value_light_color_times_intensity.json: lights[0].intensity: color times intensity must be <= 1000000, got 10000000"},
    {"value_light_intensity_huge.json",
     "value_light_intensity_huge.json: lights[0].intensity: must be in [0, 1000000], got 3e+38"},
    {"value_mesh_colors_huge.json",
     "value_mesh_colors_huge.json: objects[1].colors[1][0]: must be in [0, 10], got 3e+38"},
    {"value_scene_ambient_huge.json",
     "value_scene_ambient_huge.json: ambient[0]: must be in [0, 1000000], got 2000000"},
    {"value_specular_huge.json",
     "value_specular_huge.json: materials.m.specular: must be in [0, 10], got 100"},
    {"value_too_many_lights.json",
     "value_too_many_lights.json: lights: too many lights, got 1025 (max 1024)"},
    {"range_camera_look_at.json",
     "range_camera_look_at.json: camera.look_at[2]: must be in [-1e+17, 1e+17], got 2e+17"},
    {"range_camera_position.json",
     "range_camera_position.json: camera.position[1]: must be in [-1e+17, 1e+17], got 1e+18"},
    {"range_cylinder_axis.json",
     "range_cylinder_axis.json: objects[1].axis[1]: must be in [-1e+17, 1e+17], got 1e+20"},
    {"range_cylinder_radius.json",
     "range_cylinder_radius.json: objects[1].radius: must be in [0, 1e+17], got 1e+18"},
    {"range_infinite_cylinder_point.json",
     "range_infinite_cylinder_point.json: objects[1].point[0]: must be in [-1e+17, 1e+17], got 1e+20"},
    {"range_light_position.json",
     "range_light_position.json: lights[0].position[1]: must be in [-1e+17, 1e+17], got 1e+19"},
    {"range_mesh_position.json",
     "range_mesh_position.json: objects[1].positions[2][1]: must be in [-1e+17, 1e+17], got -3e+38"},
    {"range_obj_vertex.json",
     "range_obj_vertex.json: objects[1].file: \"huge_vertex.obj\": vertex 3 lies at [0, 2e+20, 0], beyond the usable range [-1e+17, 1e+17]"},
    {"range_plane_point.json",
     "range_plane_point.json: objects[1].point[1]: must be in [-1e+17, 1e+17], got -1e+20"},
    {"range_rect_light_edge.json",
     "range_rect_light_edge.json: lights[0].edge_u[0]: must be in [-1e+17, 1e+17], got 1e+18"},
    {"range_ring_outer.json",
     "range_ring_outer.json: objects[1].outer: must be in [0, 1e+17], got 1e+20"},
    {"range_sphere_center.json",
     "range_sphere_center.json: objects[0].center[1]: must be in [-1e+17, 1e+17], got -1e+20"},
    {"range_sphere_light_radius.json",
     "range_sphere_light_radius.json: lights[0].radius: must be in [0, 1e+17], got 1e+30"},
    {"range_sphere_radius.json",
     "range_sphere_radius.json: objects[0].radius: must be in [0, 1e+17], got 1e+20"},
    {"range_transform_scale_mesh.json",
     "range_transform_scale_mesh.json: objects[1].transform: vertex 2 lies at [1.00000005e+18, 0, 0], beyond the usable range [-1e+17, 1e+17]"},
    {"range_transform_scale_sphere.json",
     "range_transform_scale_sphere.json: objects[0].transform: makes the radius 1.00000005e+18, beyond the usable range [0, 1e+17]"},
    {"range_transform_translate.json",
     "range_transform_translate.json: objects[0].transform.translate[2]: must be in [-1e+17, 1e+17], got 1e+18"},
    {"range_triangle_vertex.json",
     "range_triangle_vertex.json: objects[1].vertices[1][0]: must be in [-1e+17, 1e+17], got 1e+20"},
    {"range_camera_frustum.json",
     "range_camera_frustum.json: camera.frustum[0]: must be in [-1e+17, 1e+17], got -3.4e+38"},
    {"range_orthographic_frustum.json",
     "range_orthographic_frustum.json: camera.frustum[2]: must be in [-1e+17, 1e+17], got -1e+18"},
    {"range_transform_sphere_centre.json",
     "range_transform_sphere_centre.json: objects[0].transform: puts the centre at [0, 1.8e+17, 0], beyond the usable range [-1e+17, 1e+17]"},
    {"range_transform_translate_mesh.json",
     "range_transform_translate_mesh.json: objects[1].transform: vertex 3 lies at [1.8e+17, 1, 0], beyond the usable range [-1e+17, 1e+17]"},
};
// clang-format on

const fs::path kBadDir = fs::path(FASTRT_SOURCE_DIR) / "tests" / "scenes" / "bad";

// Slower builds (sanitizers) scale the time limit: FASTRT_TIME_SCALE=5.
double time_scale() {
    const char* scale = std::getenv("FASTRT_TIME_SCALE");
    return scale != nullptr && std::atof(scale) > 0 ? std::atof(scale) : 1.0;
}

class BadSceneCli : public testing::BadInputCli {};

TEST_P(BadSceneCli, ExitsWithTheOneLineMessageAndWritesNothing) {
    const BadFile& bad = GetParam();
    const auto t0 = std::chrono::steady_clock::now();
    const int status = run(kBadDir, bad.file);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    expect_refused_with_one_line(status, bad);
    EXPECT_LT(seconds, 1.0 * time_scale()) << bad.file;
}

INSTANTIATE_TEST_SUITE_P(File, BadSceneCli, ::testing::ValuesIn(kBadFiles),
                         testing::bad_input_test_name);

// The table names every scene file in the folder (an .obj is reached through a .json), once.
TEST(BadSceneCliTable, CoversTheFolder) {
    std::set<std::string> in_folder;
    for (const auto& entry : fs::directory_iterator(kBadDir)) {
        if (entry.path().extension() == ".json") in_folder.insert(entry.path().filename().string());
    }
    std::set<std::string> in_table;
    for (const BadFile& bad : kBadFiles) {
        EXPECT_TRUE(in_table.insert(bad.file).second) << bad.file << " is listed twice";
    }
    EXPECT_EQ(in_table, in_folder);
    EXPECT_GE(in_table.size(), 30u);
}

}  // namespace
}  // namespace fastrt
