// Every bad Tachyon scene in tests/bad_tachyon/, run through the real fastrt program: exit code
// 2, exactly one line on stderr naming file:line:col, nothing on stdout, no output file. And
// --lenient: a skippable keyword becomes a warning line and the render goes on.
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "bad_input_cli.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

using testing::BadInput;
using testing::slurp;

// clang-format off
const BadInput kBadTachyon[] = {
    {"binary_garbage.dat",
     "binary_garbage.dat:1:1: expected BEGIN_SCENE, got '\\x89PNG'"},
    {"nul_byte.dat",
     "nul_byte.dat:3:18: NUL byte in the file"},
    {"gradient_equal_values.dat",
     "gradient_equal_values.dat:3:63: BOTTOMVAL must differ from TOPVAL, both are 1"},
    {"bad_number.dat",
     "bad_number.dat:4:12: expected a number after CENTER, got 'abc'"},
    {"camera_unknown_keyword.dat",
     "camera_unknown_keyword.dat:4:10: unknown keyword 'FOV' in CAMERA"},
    {"camera_up_parallel.dat",
     "camera_up_parallel.dat:5:36: CAMERA UPDIR must not be parallel to VIEWDIR"},
    {"clipgroup_no_planes.dat",
     "clipgroup_no_planes.dat:3:27: NUMPLANES must be in [1, 64], got 0"},
    {"clipgroup_too_many_planes.dat",
     "clipgroup_too_many_planes.dat:3:27: NUMPLANES must be in [1, 64], got 65"},
    {"clipgroup_zero_normal.dat",
     "clipgroup_zero_normal.dat:5:3: START_CLIPGROUP plane normal must be non-zero"},
    {"clipgroup_nested.dat",
     "clipgroup_nested.dat:4:1: START_CLIPGROUP inside an open clip group (END_CLIPGROUP the open one first)"},
    {"clipgroup_end_without_start.dat",
     "clipgroup_end_without_start.dat:4:1: END_CLIPGROUP without START_CLIPGROUP"},
    {"clipgroup_unended.dat",
     "clipgroup_unended.dat:5:1: END_SCENE inside the clip group started at clipgroup_unended.dat:3:1 (END_CLIPGROUP missing)"},
    {"clipgroup_end_in_include.dat",
     "clipgroup_end_in_include.inc:2:1: END_CLIPGROUP of a clip group started in another file"},
    {"clipgroup_unended_include.dat",
     "clipgroup_unended_include.inc:3:1: end of file inside the clip group started at clipgroup_unended_include.inc:1:1 (END_CLIPGROUP missing)"},
    {"clipgroup_truncated.dat",
     "clipgroup_truncated.dat:4:1: expected a number after NUMPLANES, got 'END_SCENE'"},
    {"directory_include.dat",
     "directory_include.dat:3:9: INCLUDE '.': is not a regular file"},
    {"dof_aperture_negative.dat",
     "dof_aperture_negative.dat:4:53: APERTURE must be in [0, 1e+17], got -0.5"},
    {"dof_focaldist_zero.dat",
     "dof_focaldist_zero.dat:4:40: FOCALDIST must be in (0, 1e+17], got 0"},
    {"empty.dat",
     "empty.dat:1:1: unexpected end of file, expected BEGIN_SCENE"},
    {"fisheye.dat",
     "fisheye.dat:3:19: unsupported keyword 'FISHEYE' (fisheye projection is outside the subset; --lenient renders it as PERSPECTIVE)"},
    {"float_overflow.dat",
     "float_overflow.dat:3:25: number after RAD is too large for single precision, got '1e39'"},
    {"include_cycle.dat",
     "include_cycle_b.inc:2:9: include cycle: 'include_cycle.dat' is already being read"},
    {"include_missing.dat",
     "include_missing.dat:3:9: INCLUDE 'no_such_file.dat': cannot open (No such file or directory)"},
    {"inf_number.dat",
     "inf_number.dat:3:16: expected a finite number after CENTER, got 'inf'"},
    {"missing_end_scene.dat",
     "missing_end_scene.dat:4:1: unexpected end of file, expected END_SCENE"},
    {"nan_number.dat",
     "nan_number.dat:3:14: expected a finite number after BACKGROUND, got 'nan'"},
    {"negative_resolution.dat",
     "negative_resolution.dat:2:12: RESOLUTION must be in [1, 65536], got -64"},
    {"no_begin_scene.dat",
     "no_begin_scene.dat:1:1: expected BEGIN_SCENE, got 'RESOLUTION'"},
    {"opacity_out_of_range.dat",
     "opacity_out_of_range.dat:3:57: OPACITY must be in [0, 1], got 1.5"},
    {"outline_out_of_range.dat",
     "outline_out_of_range.dat:3:64: OUTLINE must be in [0, 4], got 5"},
    {"outline_width_out_of_range.dat",
     "outline_width_out_of_range.dat:3:82: OUTLINE_WIDTH must be in [0, 1], got 2"},
    {"trans_max_surfaces_negative.dat",
     "trans_max_surfaces_negative.dat:3:39: TRANS_MAX_SURFACES must be in [0, 1073741824], got -1"},
    {"scalarvol.dat",
     "scalarvol.dat:3:1: unsupported keyword 'SCALARVOL' (volume rendering is outside the subset; --lenient skips it)"},
    {"imagedef_bad_hex.dat",
     "imagedef_bad_hex.dat:4:10: expected a colour of 3, 6, 9 or 12 hexadecimal digits in IMAGEDEF, got 'fffxff'"},
    {"imagedef_short_data.dat",
     "imagedef_short_data.dat:3:53: IMAGEDEF RESOLUTION gives 262144 texels, but only 27 bytes of the file follow (at least 4 a texel)"},
    {"texfunc_marble.dat",
     "texfunc_marble.dat:5:11: unsupported TEXFUNC 3 (marble texture; only TEXFUNC 0 and 10 are in the subset; --lenient uses the plain COLOR)"},
    {"truncated.dat",
     "truncated.dat:3:24: unexpected end of file, expected a number after RAD"},
    {"unknown_keyword.dat",
     "unknown_keyword.dat:3:1: unknown keyword 'SPHER'"},
    {"unknown_texture.dat",
     "unknown_texture.dat:4:27: unknown texture name 'Red'"},
    {"vertexarray_bad_index.dat",
     "vertexarray_bad_index.dat:6:15: TRIMESH index 3 out of range; the array has 3 vertices"},
    {"zero_normal_plane.dat",
     "zero_normal_plane.dat:3:27: PLANE NORMAL must be non-zero"},
    {"begin_scene_with_esc.dat",
     "begin_scene_with_esc.dat:1:1: expected BEGIN_SCENE, got '\\x1B[2JBEGIN_SCENE'"},
    {"include_name_with_esc.dat",
     "include_name_with_esc.dat:3:9: INCLUDE '\\x1B[31mno_such_file.dat': cannot open (No such file or directory)"},
    {"keyword_ill_formed_utf8.dat",
     "keyword_ill_formed_utf8.dat:3:1: unknown keyword 'SPH\\xC3ERE'"},
    {"keyword_long.dat",
     "keyword_long.dat:3:1: unknown keyword 'SPHEREXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXX...'"},
    {"keyword_with_bel.dat",
     "keyword_with_bel.dat:3:1: unknown keyword 'SPHERE\\x07'"},
    {"keyword_with_c1_csi.dat",
     "keyword_with_c1_csi.dat:3:1: unknown keyword '\\xC2\\x9B2J'"},
    {"keyword_with_esc.dat",
     "keyword_with_esc.dat:3:1: unknown keyword '\\x1B[31mSPHERE'"},
    {"keyword_with_osc.dat",
     "keyword_with_osc.dat:3:1: unknown keyword '\\x1B]0;title\\x07'"},
    {"light_keyword_with_esc.dat",
     "light_keyword_with_esc.dat:3:28: expected COLOR or ATTENUATION in LIGHT, got '\\x1B[31mCOLOR'"},
    {"nul_after_end_scene.dat",
     "nul_after_end_scene.dat:6:1: NUL byte in the file"},
    {"nul_in_comment.dat",
     "nul_in_comment.dat:3:13: NUL byte in the file"},
    {"nul_in_include.dat",
     "nul_in_include.inc:4:1: NUL byte in the file"},
    {"nul_in_include_body.dat",
     "nul_in_include_body.inc:2:6: NUL byte in the file"},
    {"nul_in_keyword.dat",
     "nul_in_keyword.dat:3:4: NUL byte in the file"},
    {"number_with_del.dat",
     "number_with_del.dat:3:17: expected a number after CENTER, got '0\\x7F'"},
    {"projection_with_esc.dat",
     "projection_with_esc.dat:3:19: unknown projection '\\x1B[31mPERSPECTIVE' (PERSPECTIVE, ORTHOGRAPHIC, PERSPECTIVE_DOF, FISHEYE)"},
    {"texture_name_with_esc.dat",
     "texture_name_with_esc.dat:3:27: unknown texture name '\\x1B[31mred'"},
    {"value_ao_color.dat",
     "value_ao_color.dat:3:50: AMBIENT_COLOR must be in [0, 1000000], got 3e+38 3e+38 3e+38"},
    {"value_ao_rescale.dat",
     "value_ao_rescale.dat:3:71: RESCALE_DIRECT must be in [0, 10], got 1e+30"},
    {"value_background.dat",
     "value_background.dat:3:12: BACKGROUND must be in [0, 1000000], got 3.4e+38 0 0"},
    {"value_directional_light_color.dat",
     "value_directional_light_color.dat:3:42: COLOR must be in [0, 1000000], got 2000000 1 1"},
    {"value_fog_color.dat",
     "value_fog_color.dat:3:43: COLOR must be in [0, 1000000], got 1e+30 1 1"},
    {"value_gradient_color.dat",
     "value_gradient_color.dat:3:75: TOPCOLOR must be in [0, 1000000], got 3e+38 1 1"},
    {"value_light_color.dat",
     "value_light_color.dat:3:32: COLOR must be in [0, 1000000], got 3e+38 3e+38 3e+38"},
    {"value_phong_metal_product.dat",
     "value_phong_metal_product.dat:3:114: COLOR times AMBIENT, DIFFUSE or PHONG must be <= 10, got 12"},
    {"value_skylight_color.dat",
     "value_skylight_color.dat:3:30: COLOR must be in [0, 1000000], got 10000000 1 1"},
    {"value_texture_color.dat",
     "value_texture_color.dat:3:86: COLOR must be in [0, 10], got 3e+38 1 1"},
    {"value_texture_diffuse.dat",
     "value_texture_diffuse.dat:3:55: DIFFUSE must be in [0, 10], got 3e+38"},
    {"value_texture_product.dat",
     "value_texture_product.dat:3:84: COLOR times AMBIENT, DIFFUSE or PHONG must be <= 10, got 25"},
    {"value_too_many_lights.dat",
     "value_too_many_lights.dat:1027:32: LIGHT: too many lights (max 1024)"},
    {"value_vcstri_color.dat",
     "value_vcstri_color.dat:3:74: C1 must be in [0, 10], got 3e+38 1 1"},
    {"value_vertexarray_colors.dat",
     "value_vertexarray_colors.dat:3:75: COLORS must be in [0, 10], got 20 1 1"},
    {"range_camera_center.dat",
     "range_camera_center.dat:3:66: CENTER must be in [-1e+17, 1e+17], got -2e+17"},
    {"range_cylinder_apex.dat",
     "range_cylinder_apex.dat:3:29: APEX must be in [-1e+17, 1e+17], got 1e+20"},
    {"range_cylinder_radius.dat",
     "range_cylinder_radius.dat:3:37: RAD must be in [0, 1e+17], got 1e+18"},
    {"range_light_center.dat",
     "range_light_center.dat:3:16: CENTER must be in [-1e+17, 1e+17], got 1e+19"},
    {"range_plane_center.dat",
     "range_plane_center.dat:3:16: CENTER must be in [-1e+17, 1e+17], got -3e+38"},
    {"range_ring_center.dat",
     "range_ring_center.dat:3:17: CENTER must be in [-1e+17, 1e+17], got 1e+18"},
    {"range_ring_outer.dat",
     "range_ring_outer.dat:3:46: OUTER must be in [0, 1e+17], got 1e+20"},
    {"range_sphere_center.dat",
     "range_sphere_center.dat:3:17: CENTER must be in [-1e+17, 1e+17], got -1e+20"},
    {"range_sphere_radius.dat",
     "range_sphere_radius.dat:3:25: RAD must be in [0, 1e+17], got 1e+20"},
    {"range_spotlight_center.dat",
     "range_spotlight_center.dat:3:18: CENTER must be in [-1e+17, 1e+17], got 1e+18"},
    {"range_triangle_vertex.dat",
     "range_triangle_vertex.dat:3:17: V1 must be in [-1e+17, 1e+17], got 1e+20"},
    {"range_vertexarray_coords.dat",
     "range_vertexarray_coords.dat:3:45: COORDS must be in [-1e+17, 1e+17], got 1e+20"},
    {"range_camera_zoom.dat",
     "range_camera_zoom.dat:3:13: ZOOM must be >= 1e-06, got 1e-30"},
    {"range_camera_aspectratio.dat",
     "range_camera_aspectratio.dat:3:51: ASPECTRATIO must be >= 1e-06, got 1e-07"},
    {"range_camera_frustum.dat",
     "range_camera_frustum.dat:3:103: FRUSTUM must be in [-1e+17, 1e+17], got -3.4e+38"},
};
// clang-format on

const fs::path kDir = fs::path(FASTRT_SOURCE_DIR) / "tests" / "bad_tachyon";

class BadTachyonCli : public testing::BadInputCli {
  protected:
    int run(const std::string& file, const std::string& extra) {
        return BadInputCli::run(kDir, file, extra);
    }
};

TEST_P(BadTachyonCli, ExitsWithTheOneLineMessageAndWritesNothing) {
    expect_refused_with_one_line(run(GetParam().file, ""), GetParam());
}

INSTANTIATE_TEST_SUITE_P(File, BadTachyonCli, ::testing::ValuesIn(kBadTachyon),
                         testing::bad_input_test_name);

TEST(BadTachyonFolder, EveryDatFileIsListed) {
    std::set<std::string> listed;
    for (const BadInput& b : kBadTachyon) listed.insert(b.file);
    for (const auto& entry : fs::directory_iterator(kDir)) {
        if (entry.path().extension() == ".dat") {
            EXPECT_EQ(listed.count(entry.path().filename().string()), 1u)
                << entry.path() << " is not in kBadTachyon";
        }
    }
}

class LenientCli : public BadTachyonCli {};

TEST_F(LenientCli, SkipsAnUnsupportedObjectWithAWarningAndRenders) {
    const int status = run("scalarvol.dat", "--lenient");
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << slurp(dir_ / "stderr");
    const std::string err = slurp(dir_ / "stderr");
    EXPECT_EQ(err.rfind("scalarvol.dat:3:1: warning: unsupported keyword 'SCALARVOL'", 0), 0u)
        << err;
    EXPECT_TRUE(fs::exists(dir_ / "out" / "o.png"));

    // --quiet prints nothing but errors: the skip still happens, silently.
    fs::remove(dir_ / "out" / "o.png");
    const int quiet = run("scalarvol.dat", "--lenient --quiet");
    ASSERT_TRUE(WIFEXITED(quiet));
    EXPECT_EQ(WEXITSTATUS(quiet), 0);
    EXPECT_EQ(slurp(dir_ / "stderr"), "");
    EXPECT_TRUE(fs::exists(dir_ / "out" / "o.png"));
}

TEST_F(LenientCli, StillRefusesWhatItCannotSkip) {
    const int status = run("bad_number.dat", "--lenient");
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
    EXPECT_TRUE(fs::is_empty(dir_ / "out"));
}

}  // namespace
}  // namespace fastrt
