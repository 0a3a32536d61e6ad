// A NUL byte in scene text is an error at its place, and the first problem in the file is the
// one reported: the readers, without the program around them (docs/robustness.md, "Class 6").
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "common/scene/tachyon/tachyon_loader.h"
#include "scene_errors.h"

namespace fastrt {
namespace {

using testing::parse_error;
using testing::scene_error_of;

struct NulCase {
    const char* name;
    std::string text;
    const char* message;
};

void PrintTo(const NulCase& c, std::ostream* os) {
    *os << c.name;
}

const std::string kNul(1, '\0');

std::string tachyon_error(const std::string& text) {
    return scene_error_of([&] { parse_scene_tachyon(text, "scene.dat", "", {}); });
}

class JsonNul : public ::testing::TestWithParam<NulCase> {};

TEST_P(JsonNul, IsReportedAtItsPlaceUnlessAnEarlierProblemIs) {
    EXPECT_EQ(parse_error(GetParam().text), GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Case, JsonNul,
    ::testing::Values(
        NulCase{"AfterAWholeDocument", "{}\n" + kNul, "scene.json:2:1: NUL byte in the file"},
        NulCase{"InAKey", "{\"a" + kNul + "\": 1}", "scene.json:1:4: NUL byte in the file"},
        NulCase{"BetweenTokens", "{\"image\":" + kNul + " {}}",
                "scene.json:1:10: NUL byte in the file"},
        NulCase{"AfterASyntaxError", "{\"image\": x" + kNul,
                "scene.json:1:11: syntax error while parsing value - invalid literal; last read: "
                "'\"image\": x'"},
        NulCase{"AfterADuplicateKey", "{\"a\": 1, \"a\": 2" + kNul,
                "scene.json: a: duplicate key"}),
    [](const ::testing::TestParamInfo<NulCase>& param) { return std::string(param.param.name); });

class TachyonNul : public ::testing::TestWithParam<NulCase> {};

TEST_P(TachyonNul, IsReportedAtItsPlaceUnlessAnEarlierProblemIs) {
    EXPECT_EQ(tachyon_error(GetParam().text), GetParam().message);
}

const std::string kHead = "BEGIN_SCENE\nRESOLUTION 8 8\n";

INSTANTIATE_TEST_SUITE_P(
    Case, TachyonNul,
    ::testing::Values(NulCase{"AfterEndScene", kHead + "END_SCENE" + kNul,
                              "scene.dat:3:10: NUL byte in the file"},
                      NulCase{"InAComment", kHead + "# x" + kNul + "\nEND_SCENE\n",
                              "scene.dat:3:4: NUL byte in the file"},
                      NulCase{"InANumber", kHead + "SPHERE CENTER 0 0 1" + kNul,
                              "scene.dat:3:20: NUL byte in the file"},
                      NulCase{"AfterAnUnknownKeyword", kHead + "SPHER " + kNul,
                              "scene.dat:3:1: unknown keyword 'SPHER'"},
                      NulCase{"BeforeBeginScene", kNul + kHead,
                              "scene.dat:1:1: NUL byte in the file"}),
    [](const ::testing::TestParamInfo<NulCase>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace fastrt
