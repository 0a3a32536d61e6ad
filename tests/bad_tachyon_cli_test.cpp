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
    {"clipgroup_no_planes.dat",
     "clipgroup_no_planes.dat:3:27: NUMPLANES must be in [1, 64], got 0"},
    {"clipgroup_too_many_planes.dat",
     "clipgroup_too_many_planes.dat:3:27: NUMPLANES must be in [1, 64], got 65"},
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
    {"empty.dat",
     "empty.dat:1:1: unexpected end of file, expected BEGIN_SCENE"},
    {"include_cycle.dat",
     "include_cycle_b.inc:2:9: include cycle: 'include_cycle.dat' is already being read"},
    {"include_missing.dat",
     "include_missing.dat:3:9: INCLUDE 'no_such_file.dat': cannot open (No such file or directory)"},
    {"missing_end_scene.dat",
     "missing_end_scene.dat:4:1: unexpected end of file, expected END_SCENE"},
    {"nan_number.dat",
     "nan_number.dat:3:14: expected a finite number after BACKGROUND, got 'nan'"},
    {"negative_resolution.dat",
     "negative_resolution.dat:2:12: RESOLUTION must be in [1, 65536], got -64"},
    {"no_begin_scene.dat",
     "no_begin_scene.dat:1:1: expected BEGIN_SCENE, got 'RESOLUTION'"},
    {"scape_res_zero.dat",
     "scape_res_zero.dat:3:11: RES must be in [1, 16777216], got 0"},
    {"scape_res_negative.dat",
     "scape_res_negative.dat:3:13: RES must be in [1, 16777216], got -2"},
    {"scape_res_huge.dat",
     "scape_res_huge.dat:3:11: SCAPE RES 100000 100000 is 10000000000 grid points, more than the 16777216 fastrt builds"},
    {"scape_bad_scale.dat",
     "scape_bad_scale.dat:3:23: expected a number after SCALE, got 'abc'"},
    {"tpoly_missing.dat",
     "tpoly_missing.dat:4:8: TPOLYFILE 'no_such_file.tpoly': cannot open (No such file or directory)"},
    {"tpoly_bad_number.dat",
     "tpoly_bad_number.tpoly:7:3: expected a number after a polygon vertex, got 'x'"},
    {"tpoly_bad_count.dat",
     "tpoly_bad_count.tpoly:5:1: expected a polygon's vertex count, got '3.5'"},
    {"tpoly_truncated.dat",
     "tpoly_truncated.tpoly:8:1: unexpected end of file, expected a number after a polygon vertex"},
    {"tpoly_far.dat",
     "tpoly_far.tpoly:2:1: this vertex lies outside the coordinate range once TPOLYFILE's SCALE, ROT and CENTER are applied"},
    {"mgffile.dat",
     "mgffile.dat:3:1: unsupported keyword 'MGFFILE' (MGF files are outside the subset; --lenient skips it)"},
    {"scalarvol_no_file.dat",
     "scalarvol_no_file.dat:3:41: expected FILE in SCALARVOL, got 'vol.raw'"},
    {"imagedef_bad_hex.dat",
     "imagedef_bad_hex.dat:4:10: expected a colour of 3, 6, 9 or 12 hexadecimal digits in IMAGEDEF, got 'fffxff'"},
    {"imagedef_short_data.dat",
     "imagedef_short_data.dat:3:53: IMAGEDEF RESOLUTION gives 262144 texels, but only 27 bytes of the file follow (at least 4 a texel)"},
    {"truncated.dat",
     "truncated.dat:3:24: unexpected end of file, expected a number after RAD"},
    {"unknown_keyword.dat",
     "unknown_keyword.dat:3:1: unknown keyword 'SPHER'"},
    {"vertexarray_bad_index.dat",
     "vertexarray_bad_index.dat:6:15: TRIMESH index 3 out of range; the array has 3 vertices"},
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
    {"value_too_many_lights.dat",
     "value_too_many_lights.dat:1027:32: LIGHT: too many lights (max 1024)"},
    {"range_camera_center.dat",
     "range_camera_center.dat:3:80: CAMERA CENTER is too large for single precision to look along VIEWDIR"},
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
    const int status = run("mgffile.dat", "--lenient");
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << slurp(dir_ / "stderr");
    const std::string err = slurp(dir_ / "stderr");
    EXPECT_EQ(err.rfind("mgffile.dat:3:1: warning: unsupported keyword 'MGFFILE'", 0), 0u) << err;
    EXPECT_TRUE(fs::exists(dir_ / "out" / "o.png"));

    // --quiet prints nothing but errors: the skip still happens, silently.
    fs::remove(dir_ / "out" / "o.png");
    const int quiet = run("mgffile.dat", "--lenient --quiet");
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
