// Tachyon scenes with values fastrt cannot honour as written (tests/tachyon_accepted/), run
// through the real fastrt program. Tachyon renders every one of them, so fastrt must too: exit
// code 0, an image, and on stderr a warning at the value's file:line:col that says what is
// used instead (the value clamped into fastrt's range, a degenerate object left out, a
// substituted camera axis or texture), once per keyword however often the file repeats it.
#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bad_input_cli.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

using testing::BadInput;
using testing::slurp;

// The file and the first warning line it must give.
// clang-format off
const BadInput kAccepted[] = {
    {"camera_up_parallel.dat",
     "camera_up_parallel.dat:5:36: warning: CAMERA UPDIR must not be parallel to VIEWDIR: 0 1 0 is used"},
    {"clipgroup_zero_normal.dat",
     "clipgroup_zero_normal.dat:5:3: warning: START_CLIPGROUP plane normal must be non-zero; skipped (one warning for all such objects)"},
    {"dof_aperture_negative.dat",
     "dof_aperture_negative.dat:4:53: warning: APERTURE must be in [0, 1e+17], got -0.5: 0 is used (one warning for all APERTURE values)"},
    {"dof_focaldist_zero.dat",
     "dof_focaldist_zero.dat:4:40: warning: FOCALDIST must be in [1e-06, 1e+17], got 0: 1e-06 is used (one warning for all FOCALDIST values)"},
    {"float_overflow.dat",
     "float_overflow.dat:3:25: warning: RAD must be in [-1e+17, 1e+17], got inf: 1e+17 is used (one warning for all RAD values)"},
    {"inf_number.dat",
     "inf_number.dat:3:16: warning: CENTER must be in [-1e+17, 1e+17], got inf: 1e+17 is used (one warning for all CENTER values)"},
    {"outline_out_of_range.dat",
     "outline_out_of_range.dat:3:64: warning: OUTLINE must be in [0, 4], got 5: 4 is used (one warning for all OUTLINE values)"},
    {"outline_width_out_of_range.dat",
     "outline_width_out_of_range.dat:3:82: warning: OUTLINE_WIDTH must be in [0, 1], got 2: 1 is used (one warning for all OUTLINE_WIDTH values)"},
    {"range_camera_aspectratio.dat",
     "range_camera_aspectratio.dat:3:51: warning: ASPECTRATIO must be >= 1e-06, got 1e-07: 1e-06 is used (one warning for all ASPECTRATIO values)"},
    {"range_camera_frustum.dat",
     "range_camera_frustum.dat:3:103: warning: FRUSTUM must be in [-1e+17, 1e+17], got -3.4e+38: -1e+17 is used (one warning for all FRUSTUM values)"},
    {"range_camera_zoom.dat",
     "range_camera_zoom.dat:3:13: warning: ZOOM must be >= 1e-06, got 1e-30: 1e-06 is used (one warning for all ZOOM values)"},
    {"range_cylinder_apex.dat",
     "range_cylinder_apex.dat:3:29: warning: APEX must be in [-1e+17, 1e+17], got 1e+20: 1e+17 is used (one warning for all APEX values)"},
    {"range_cylinder_radius.dat",
     "range_cylinder_radius.dat:3:37: warning: RAD must be in [-1e+17, 1e+17], got 1e+18: 1e+17 is used (one warning for all RAD values)"},
    {"range_light_center.dat",
     "range_light_center.dat:3:16: warning: CENTER must be in [-1e+17, 1e+17], got 1e+19: 1e+17 is used (one warning for all CENTER values)"},
    {"range_plane_center.dat",
     "range_plane_center.dat:3:16: warning: CENTER must be in [-1e+17, 1e+17], got -3e+38: -1e+17 is used (one warning for all CENTER values)"},
    {"range_ring_center.dat",
     "range_ring_center.dat:3:17: warning: CENTER must be in [-1e+17, 1e+17], got 1e+18: 1e+17 is used (one warning for all CENTER values)"},
    {"range_ring_outer.dat",
     "range_ring_outer.dat:3:46: warning: OUTER must be in [-1e+17, 1e+17], got 1e+20: 1e+17 is used (one warning for all OUTER values)"},
    {"range_sphere_center.dat",
     "range_sphere_center.dat:3:17: warning: CENTER must be in [-1e+17, 1e+17], got -1e+20: -1e+17 is used (one warning for all CENTER values)"},
    {"range_sphere_radius.dat",
     "range_sphere_radius.dat:3:25: warning: RAD must be in [-1e+17, 1e+17], got 1e+20: 1e+17 is used (one warning for all RAD values)"},
    {"range_spotlight_center.dat",
     "range_spotlight_center.dat:3:18: warning: CENTER must be in [-1e+17, 1e+17], got 1e+18: 1e+17 is used (one warning for all CENTER values)"},
    {"range_triangle_vertex.dat",
     "range_triangle_vertex.dat:3:17: warning: V1 must be in [-1e+17, 1e+17], got 1e+20: 1e+17 is used (one warning for all V1 values)"},
    {"range_vertexarray_coords.dat",
     "range_vertexarray_coords.dat:3:45: warning: COORDS must be in [-1e+17, 1e+17], got 1e+20: 1e+17 is used (one warning for all COORDS values)"},
    {"texture_name_with_esc.dat",
     "texture_name_with_esc.dat:3:27: warning: unknown texture name '\\x1B[31mred': Tachyon's default texture is used (one warning for this name)"},
    {"trans_max_surfaces_negative.dat",
     "trans_max_surfaces_negative.dat:3:39: warning: TRANS_MAX_SURFACES must be in [0, 1073741824], got -1: 0 is used (one warning for all TRANS_MAX_SURFACES values)"},
    {"unknown_texture.dat",
     "unknown_texture.dat:4:27: warning: unknown texture name 'Red': Tachyon's default texture is used (one warning for this name)"},
    {"value_ao_color.dat",
     "value_ao_color.dat:3:50: warning: AMBIENT_COLOR must be in [0, 1000000], got 3e+38 3e+38 3e+38: 1000000 1000000 1000000 is used (one warning for all AMBIENT_COLOR values)"},
    {"value_ao_rescale.dat",
     "value_ao_rescale.dat:3:71: warning: RESCALE_DIRECT must be in [0, 10], got 1e+30: 10 is used (one warning for all RESCALE_DIRECT values)"},
    {"value_background.dat",
     "value_background.dat:3:12: warning: BACKGROUND must be in [0, 1000000], got 3.4e+38 0 0: 1000000 0 0 is used (one warning for all BACKGROUND values)"},
    {"value_directional_light_color.dat",
     "value_directional_light_color.dat:3:42: warning: COLOR must be in [0, 1000000], got 2000000 1 1: 1000000 1 1 is used (one warning for all COLOR values)"},
    {"value_fog_color.dat",
     "value_fog_color.dat:3:43: warning: COLOR must be in [0, 1000000], got 1e+30 1 1: 1000000 1 1 is used (one warning for all COLOR values)"},
    {"value_gradient_color.dat",
     "value_gradient_color.dat:3:75: warning: TOPCOLOR must be in [0, 1000000], got 3e+38 1 1: 1000000 1 1 is used (one warning for all TOPCOLOR values)"},
    {"value_light_color.dat",
     "value_light_color.dat:3:32: warning: COLOR must be in [0, 1000000], got 3e+38 3e+38 3e+38: 1000000 1000000 1000000 is used (one warning for all COLOR values)"},
    {"value_phong_metal_product.dat",
     "value_phong_metal_product.dat:3:114: warning: COLOR times AMBIENT, DIFFUSE or PHONG must be <= 10, got 12: COLOR is scaled down to that (one warning for all textures)"},
    {"value_skylight_color.dat",
     "value_skylight_color.dat:3:30: warning: COLOR must be in [0, 1000000], got 10000000 1 1: 1000000 1 1 is used (one warning for all COLOR values)"},
    {"value_texture_color.dat",
     "value_texture_color.dat:3:86: warning: COLOR must be in [0, 10], got 3e+38 1 1: 10 1 1 is used (one warning for all COLOR values)"},
    {"value_texture_diffuse.dat",
     "value_texture_diffuse.dat:3:55: warning: DIFFUSE must be in [0, 10], got 3e+38: 10 is used (one warning for all DIFFUSE values)"},
    {"value_texture_product.dat",
     "value_texture_product.dat:3:84: warning: COLOR times AMBIENT, DIFFUSE or PHONG must be <= 10, got 25: COLOR is scaled down to that (one warning for all textures)"},
    {"value_vcstri_color.dat",
     "value_vcstri_color.dat:3:74: warning: C1 must be in [0, 10], got 3e+38 1 1: 10 1 1 is used (one warning for all C1 values)"},
    {"value_vertexarray_colors.dat",
     "value_vertexarray_colors.dat:3:75: warning: COLORS must be in [0, 10], got 20 1 1: each is clamped into that range (one warning for all)"},
    {"zero_normal_plane.dat",
     "zero_normal_plane.dat:3:27: warning: PLANE NORMAL must be non-zero; skipped (one warning for all such objects)"},
};
// clang-format on

const fs::path kDir = fs::path(FASTRT_SOURCE_DIR) / "tests" / "tachyon_accepted";

class AcceptedTachyonCli : public testing::BadInputCli {};

TEST_P(AcceptedTachyonCli, RendersWithAWarningAtTheValue) {
    const BadInput& accepted = GetParam();
    const int status = run(kDir, accepted.file, "--width 8 --height 8");
    ASSERT_TRUE(WIFEXITED(status)) << accepted.file;
    const std::string err = slurp(dir_ / "stderr");
    EXPECT_EQ(WEXITSTATUS(status), 0) << err;
    EXPECT_TRUE(fs::exists(dir_ / "out" / "o.png")) << accepted.file;
    std::istringstream lines(err);
    std::string line;
    std::vector<std::string> warnings;
    while (std::getline(lines, line)) {
        if (line.find(": warning: ") != std::string::npos) warnings.push_back(line);
    }
    ASSERT_FALSE(warnings.empty()) << err;
    EXPECT_EQ(warnings.front(), accepted.message);
    EXPECT_TRUE(testing::is_one_printable_line(warnings.front()));
}

INSTANTIATE_TEST_SUITE_P(File, AcceptedTachyonCli, ::testing::ValuesIn(kAccepted),
                         testing::bad_input_test_name);

TEST(AcceptedTachyonFolder, EveryDatFileIsListed) {
    std::set<std::string> listed;
    for (const BadInput& b : kAccepted) listed.insert(b.file);
    for (const auto& entry : fs::directory_iterator(kDir)) {
        if (entry.path().extension() == ".dat") {
            EXPECT_EQ(listed.count(entry.path().filename().string()), 1u)
                << entry.path() << " is not in kAccepted";
        }
    }
}

// A value repeated on every object warns once: a VMD file can hold 100 000 spheres.
TEST(AcceptedTachyonRepeats, OneWarningPerKeyword) {
    const fs::path dir =
        fs::temp_directory_path() / ("fastrt_accepted_" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::string scene = "BEGIN_SCENE\nRESOLUTION 8 8\n";
    for (int i = 0; i < 50; ++i) {
        scene += "SPHERE CENTER 0 0 " + std::to_string(5 + i) +
                 " RAD 1 TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 2 OPACITY 1 COLOR 1 1 1 "
                 "TEXFUNC 0\n";
    }
    scene += "END_SCENE\n";
    std::ofstream(dir / "many.dat") << scene;
    const std::string cmd = "cd " + testing::shell_quoted(dir.string()) + " && " +
                            testing::shell_quoted(FASTRT_BINARY) +
                            " many.dat -o o.png 2>stderr >/dev/null";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    const std::string err = slurp(dir / "stderr");
    EXPECT_EQ(err.find(": warning: "), err.rfind(": warning: ")) << err;
    EXPECT_NE(err.find("many.dat:3:68: warning: SPECULAR must be in [0, 1], got 2: 1 is used"),
              std::string::npos)
        << err;
    fs::remove_all(dir);
}

}  // namespace
}  // namespace fastrt
