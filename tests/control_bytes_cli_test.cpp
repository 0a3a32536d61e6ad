// Hostile bytes that the corpus folders cannot hold well (file names with newlines or ESC,
// megabyte names, command-line values, the environment), generated per test in a temporary
// folder and run through the real fastrt: exit code 2, one printable line on stderr that shows
// the hostile text escaped (and cut where it is long), nothing on stdout, no output file
// (docs/robustness.md, "Class 6" and "Class 7").
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "bad_input_cli.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

using testing::is_one_printable_line;
using testing::shell_quoted;
using testing::slurp;

struct GeneratedCase {
    std::string name;                                        // the test's name
    std::vector<std::pair<std::string, std::string>> files;  // written into the input folder
    std::vector<std::string> args;                           // fastrt's arguments
    std::string expected;        // a part of the message, escaped as it must appear
    std::string env = "";        // a prefix for the command ("env -i A=b")
    bool default_output = true;  // add "-o <empty folder>/o.png"
};

// GoogleTest would print a failing case's megabyte of bytes.
void PrintTo(const GeneratedCase& c, std::ostream* os) {
    *os << c.name;
}

// The long texts stand in the cases as markers that the test expands: every process that runs
// any test registers every case, and megabyte copies made 0.1 s of each one's start.
const std::string kMegabyte = "<megabyte of k>";
// One argument may hold at most 128 KiB (MAX_ARG_STRLEN), and the shell's command line with it.
const std::string kLongArgument = "<100000 k>";

std::string expanded(std::string text) {
    for (const auto& [marker, size] : {std::pair{kMegabyte, std::size_t{1} << 20},
                                       std::pair{kLongArgument, std::size_t{100000}}}) {
        for (std::size_t at = text.find(marker); at != std::string::npos;
             at = text.find(marker, at + size)) {
            text.replace(at, marker.size(), std::string(size, 'k'));
        }
    }
    return text;
}
const std::string kSphere = R"({"type": "sphere", "center": [0, 0, 0], "radius": 1)";
const std::string kTexture =
    "TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1 COLOR 1 0 0 TEXFUNC 0";
const std::string kTachyonHead = "BEGIN_SCENE\nRESOLUTION 8 8\n";
const std::string kNul(1, '\0');

std::vector<GeneratedCase> generated_cases() {
    return {
        // ---- scene file names ----
        {"SceneNameWithNewline", {{"a\nb.json", "{"}}, {"a\nb.json"}, "a\\nb.json:1:2: "},
        {"SceneNameWithCrLf",
         {{"a\r\nb.json", R"({"lihgts": []})"}},
         {"a\r\nb.json"},
         "a\\r\\nb.json: lihgts: unknown key"},
        {"SceneNameWithEscHoldingNul",
         {{"\x1b[31mred.json", "{}" + kNul}},
         {"\x1b[31mred.json"},
         "\\x1B[31mred.json:1:3: NUL byte in the file"},
        {"MissingSceneNameWithBel",
         {},
         {"\x07.json"},
         "\\x07.json: cannot open scene file (No such file or directory)"},
        {"SceneNameWithOscUnknownFormat",
         {},
         {"\x1b]0;title\x07.txt"},
         "\\x1B]0;title\\x07.txt: unknown scene format"},
        {"SceneNameIllFormedUtf8",
         {{"\xff.json", "[]"}},
         {"\xff.json"},
         "\\xFF.json: expected an object"},
        {"TachyonNameWithEsc",
         {{"\x1b[2J.dat", "BEGIN"}},
         {"\x1b[2J.dat"},
         "\\x1B[2J.dat:1:1: expected BEGIN_SCENE, got 'BEGIN'"},
        {"TachyonNameWithC1Csi",
         {{"\xc2\x9b"
           "2J.dat",
           kTachyonHead + "SPHERE" + kNul}},
         {"\xc2\x9b"
          "2J.dat"},
         "\\xC2\\x9B2J.dat:3:7: NUL byte in the file"},
        // ---- mesh and include files ----
        {"MeshNameWithNewlineHoldingNul",
         {{"m\n.obj", "v 0 0 0" + kNul + "\n"},
          {"s.json", R"({"objects": [{"type": "mesh", "file": "m\n.obj"}]})"}},
         {"s.json"},
         "s.json: objects[0].file: \"m\\n.obj\": line 1, column 8: NUL byte in the file"},
        {"ObjNulAtStart",
         {{"m.obj", kNul + "v 0 0 0\n"},
          {"s.json", R"({"objects": [{"type": "mesh", "file": "m.obj"}]})"}},
         {"s.json"},
         "s.json: objects[0].file: \"m.obj\": line 1, column 1: NUL byte in the file"},
        {"IncludeNameWithEscHoldingNul",
         {{"\x1b[31mi.inc", kNul}, {"s.dat", kTachyonHead + "INCLUDE \x1b[31mi.inc\nEND_SCENE\n"}},
         {"s.dat"},
         "\\x1B[31mi.inc:1:1: NUL byte in the file"},
        {"IncludeProcSelfEnviron",
         {{"s.dat", kTachyonHead + "INCLUDE /proc/self/environ\nEND_SCENE\n"}},
         {"s.dat"},
         "/proc/self/environ:1:4: NUL byte in the file",
         "env -i A=b"},
        // ---- megabyte names: escaped and cut ----
        {"MegabyteKey",
         {{"s.json", "{\"\\u001b" + kMegabyte + "\": 1}"}},
         {"s.json"},
         "s.json: \\x1Bkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk...: unknown "
         "key"},
        {"MegabyteMaterialName",
         {{"s.json", R"({"objects": [)" + kSphere + R"(, "material": ")" + kMegabyte + "\"}]}"}},
         {"s.json"},
         "unknown material "
         "\"kkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk...\""},
        {"MegabyteObjectType",
         {{"s.json", R"({"objects": [{"type": "\u001b)" + kMegabyte + "\"}]}"}},
         {"s.json"},
         "unknown object type "
         "\"\\x1Bkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk...\""},
        {"MegabyteMeshFileName",
         {{"s.json", R"({"objects": [{"type": "mesh", "file": ")" + kMegabyte + "\"}]}"}},
         {"s.json"},
         "s.json: objects[0].file: cannot open \"kkkk"},
        {"MegabyteStringTokenInSyntaxError",
         {{"s.json", "{\"a\": \"" + kMegabyte + "\x01\"}"}},
         {"s.json"},
         "s.json:1:1048584: syntax error while parsing value - invalid string: control character "
         "U+0001 (SOH) must be escaped to \\u0001; last read: '\"kkkkkkkk"},
        {"MegabyteTachyonKeyword",
         {{"s.dat", kTachyonHead + "\x1b" + kMegabyte + "\nEND_SCENE\n"}},
         {"s.dat"},
         "s.dat:3:1: unknown keyword '\\x1Bkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk...'"},
        // ---- command-line values ----
        {"SamplingWithEraseScreen",
         {},
         {"--sampling", "ad\x1b[2Japtive"},
         "fastrt: --sampling: expected naive or adaptive, got \"ad\\x1B[2Japtive\""},
        {"LongSamplingValue",
         {},
         {"--sampling", "\x1b" + kLongArgument},
         "fastrt: --sampling: expected naive or adaptive, got "
         "\"\\x1Bkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkkk...\""},
        {"WidthWithBel",
         {},
         {"--width", "1\x07"},
         "fastrt: --width: expected a decimal integer, got \"1\\x07\""},
        {"ThreadsWithCrLf",
         {},
         {"--threads", "2\r\n"},
         "fastrt: --threads: expected a decimal integer, got \"2\\r\\n\""},
        {"UnknownOptionWithOsc",
         {},
         {"--\x1b]0;title\x07"},
         "fastrt: --\\x1B]0;title\\x07: unknown option"},
        // A second scene makes a movie; the bad frame's line names it escaped.
        {"MovieSceneWithC1Csi",
         {{"s.json", "{}"}},
         {"b\xc2\x9b", "s.json", "-o", "out/f%d.png"},
         "fastrt: frame 1 of 2 (\"b\\xC2\\x9B\"): b\\xC2\\x9B: unknown scene format",
         "",
         false},
        {"OutputWithEscAndBadExtension",
         {},
         {"-o", "out/a\x1b.txt"},
         "out/a\\x1B.txt: unsupported output format (expected .png)",
         "",
         false},
        {"ExrWithNewlineAndBadExtension",
         {},
         {"--exr", "x\n.png"},
         "x\\n.png: unsupported output format (expected .exr)"},
        {"HeatmapWithCrLfAndBadExtension",
         {},
         {"--heatmap", "h\r\n.exr"},
         "h\\r\\n.exr: unsupported output format (expected .png)"},
        {"MissingReferenceWithEsc",
         {},
         {"--reference", "r\x1b[31m.png"},
         "r\\x1B[31m.png: cannot read"},
    };
}

class GeneratedControlBytesCli : public ::testing::TestWithParam<GeneratedCase> {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("fastrt_control_" + std::to_string(::getpid()) + "_" + GetParam().name);
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "in" / "out");
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path dir_;
};

TEST_P(GeneratedControlBytesCli, OnePrintableLineShowsTheBytesEscapedAndNothingIsWritten) {
    const GeneratedCase& c = GetParam();
    for (const auto& [name, content] : c.files) {
        std::ofstream(dir_ / "in" / expanded(name), std::ios::binary) << expanded(content);
    }
    std::string cmd = "cd " + shell_quoted((dir_ / "in").string()) + " && " + expanded(c.env) +
                      " " + shell_quoted(FASTRT_BINARY);
    for (const std::string& arg : c.args) cmd += " " + shell_quoted(expanded(arg));
    if (c.default_output) cmd += " -o out/o.png";
    cmd += " >" + shell_quoted((dir_ / "stdout").string()) + " 2>" +
           shell_quoted((dir_ / "stderr").string());
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << status;
    EXPECT_EQ(WEXITSTATUS(status), 2);
    const std::string err = slurp(dir_ / "stderr");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err.substr(0, 300);
    EXPECT_TRUE(is_one_printable_line(err));
    EXPECT_NE(err.find(c.expected), std::string::npos) << err.substr(0, 300);
    // A long name is cut: the line stays short (a path is shown up to PATH_MAX).
    EXPECT_LT(err.size(), 4400u);
    EXPECT_EQ(slurp(dir_ / "stdout"), "");
    EXPECT_TRUE(fs::is_empty(dir_ / "in" / "out"));
    std::size_t entries = 0;
    for (const auto& entry : fs::directory_iterator(dir_ / "in")) entries += entry.exists() ? 1 : 0;
    EXPECT_EQ(entries, c.files.size() + 1) << "a file was left in the input folder";
}

INSTANTIATE_TEST_SUITE_P(Case, GeneratedControlBytesCli, ::testing::ValuesIn(generated_cases()),
                         [](const ::testing::TestParamInfo<GeneratedCase>& param) {
                             return param.param.name;
                         });

// What is not an error still prints escaped: an output name with a newline renders under that
// name, and the summary says so on one line.
TEST(ControlBytesRender, OutputNameWithNewlineRendersAndIsShownEscaped) {
    const fs::path dir =
        fs::temp_directory_path() / ("fastrt_control_render_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "s.json") << R"({"image": {"width": 8, "height": 6}})";
    const std::string cmd = "cd " + shell_quoted(dir.string()) + " && " +
                            shell_quoted(FASTRT_BINARY) + " s.json -o " + shell_quoted("a\nb.png") +
                            " 2>stderr >stdout";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    EXPECT_TRUE(fs::is_regular_file(dir / "a\nb.png"));
    const std::string err = slurp(dir / "stderr");
    EXPECT_NE(err.find("fastrt: wrote a\\nb.png (8x6)"), std::string::npos) << err;
    fs::remove_all(dir);
}

// --lenient warnings quote the file's tokens escaped too.
TEST(ControlBytesRender, WarningShowsTheTokenEscaped) {
    const fs::path dir =
        fs::temp_directory_path() / ("fastrt_control_lenient_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "s.dat", std::ios::binary)
        << kTachyonHead << "SPHERE CENTER 0 0 0 RAD 1 \x1b]0;title\x07\nEND_SCENE\n";
    const std::string cmd = "cd " + shell_quoted(dir.string()) + " && " +
                            shell_quoted(FASTRT_BINARY) + " s.dat -o o.png 2>stderr >stdout";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    const std::string err = slurp(dir / "stderr");
    const std::string first_line = err.substr(0, err.find('\n') + 1);
    EXPECT_EQ(first_line,
              "s.dat:3:27: warning: unknown texture name '\\x1B]0;title\\x07': Tachyon's "
              "default texture is used (one warning for this name)\n");
    EXPECT_TRUE(is_one_printable_line(first_line));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace fastrt
