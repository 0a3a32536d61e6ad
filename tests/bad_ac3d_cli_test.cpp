// Every bad AC3D file in tests/bad_ac3d/, run through the real fastrt program: exit code 2,
// exactly one line on stderr naming file:line:col, nothing on stdout, no output file. Hostile
// counts (negative, larger than the file, nested without end) are among them.
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "bad_input_cli.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

using testing::BadInput;

// clang-format off
const BadInput kBadAc3d[] = {
    {"bad_surf_flags.ac",
     "bad_surf_flags.ac:9:6: expected hexadecimal flags (such as 0x10) for SURF, got \"zz\""},
    {"binary_garbage.ac",
     "binary_garbage.ac:1:1: expected the AC3D header AC3Db, got \"\\x89PNG\""},
    {"data_past_end.ac",
     "data_past_end.ac:4:6: data of 50 bytes runs past the end of the file"},
    {"deep_nesting.ac",
     "deep_nesting.ac:515:8: OBJECT nested deeper than 256 levels"},
    {"empty.ac",
     "empty.ac:1:1: empty file, expected the AC3D header AC3Db"},
    {"float_overflow_loc.ac",
     "float_overflow_loc.ac:4:9: loc \"1e39\" is out of single precision"},
    {"huge_numvert.ac",
     "huge_numvert.ac:4:9: numvert 2000000000 is more than the rest of the file can hold (7 bytes)"},
    {"huge_refs.ac",
     "huge_refs.ac:11:6: refs 900000000 is more than the rest of the file can hold (7 bytes)"},
    {"keyword_with_esc.ac",
     "keyword_with_esc.ac:5:1: expected MATERIAL or OBJECT, got \"\\x1B[31mOBJECT\""},
    {"kid_not_object.ac",
     "kid_not_object.ac:5:1: expected OBJECT (kid 1 of 1), got \"MATERIAL\""},
    {"material_bad_number.ac",
     "material_bad_number.ac:2:20: expected a number for rgb, got \"x\""},
    {"material_missing_emis.ac",
     "material_missing_emis.ac:2:40: expected emis in MATERIAL, got \"spec\""},
    {"material_out_of_range.ac",
     "material_out_of_range.ac:10:5: material 1 is not defined (this OBJECT follows 1 MATERIAL line)"},
    {"missing_kids.ac",
     "missing_kids.ac:4:1: unexpected end of file, expected kids at the end of the OBJECT"},
    {"nan_vertex.ac",
     "nan_vertex.ac:5:5: expected a finite number for a vertex, got \"nan\""},
    {"negative_kids.ac",
     "negative_kids.ac:4:6: kids must be in [0, 2147483647], got -1"},
    {"negative_numvert.ac",
     "negative_numvert.ac:4:9: numvert must be in [0, 2147483647], got -3"},
    {"no_material.ac",
     "no_material.ac:8:1: material 0 is not defined (this OBJECT follows 0 MATERIAL lines)"},
    {"nul_byte.ac",
     "nul_byte.ac:4:11: NUL byte in the file"},
    {"numvert_twice.ac",
     "numvert_twice.ac:8:1: numvert twice in one OBJECT"},
    {"range_after_rot.ac",
     "range_after_rot.ac:17:1: a vertex of this OBJECT must be in [-1e+17, 1e+17] once the loc and rot of it and its parents apply"},
    {"range_vertex.ac",
     "range_vertex.ac:5:5: a vertex must be in [-1e+17, 1e+17], got 1e+20"},
    {"ref_out_of_range.ac",
     "ref_out_of_range.ac:14:1: ref 3 names no vertex: the OBJECT has 3 vertices"},
    {"surf_without_refs.ac",
     "surf_without_refs.ac:11:1: expected refs in SURF, got \"0\""},
    {"truncated.ac",
     "truncated.ac:11:6: refs 3 is more than the rest of the file can hold (10 bytes)"},
    {"truncated_material.ac",
     "truncated_material.ac:2:31: unexpected end of file, expected a number for amb"},
    {"unknown_object_line.ac",
     "unknown_object_line.ac:4:1: unknown OBJECT line \"frobnicate\" (expected name, data, texture, texrep, rot, loc, url, crease, numvert, numsurf or kids)"},
    {"unknown_top_level.ac",
     "unknown_top_level.ac:3:1: expected MATERIAL or OBJECT, got \"SPHERE\""},
    {"unterminated_name.ac",
     "unterminated_name.ac:4:6: string without its closing quote"},
    {"wrong_header.ac",
     "wrong_header.ac:1:1: expected the AC3D header AC3Db, got \"AC3Dc\""},
};
// clang-format on

const fs::path kDir = fs::path(FASTRT_SOURCE_DIR) / "tests" / "bad_ac3d";

class BadAc3dCli : public testing::BadInputCli {};

TEST_P(BadAc3dCli, ExitsWithTheOneLineMessageAndWritesNothing) {
    expect_refused_with_one_line(run(kDir, GetParam().file), GetParam());
}

INSTANTIATE_TEST_SUITE_P(File, BadAc3dCli, ::testing::ValuesIn(kBadAc3d),
                         testing::bad_input_test_name);

TEST(BadAc3dFolder, EveryAcFileIsListed) {
    std::set<std::string> listed;
    for (const BadInput& b : kBadAc3d) listed.insert(b.file);
    for (const auto& entry : fs::directory_iterator(kDir)) {
        if (entry.path().extension() == ".ac") {
            EXPECT_EQ(listed.count(entry.path().filename().string()), 1u)
                << entry.path() << " is not in kBadAc3d";
        }
    }
}

}  // namespace
}  // namespace fastrt
