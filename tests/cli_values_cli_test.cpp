// Command-line values are read strictly (src/app/option_values.h, docs/robustness.md "Class
// 8"): every numeric option is decimal only, finite and in the scene loader's range, an empty
// file name is an error, and each refusal is exit 2 with one line "fastrt: <option>: ..." and no
// output. The accepted forms mean what they say in decimal ("0100" is 100, not 64), and a
// legal long output name (up to NAME_MAX) renders.
#include <cctype>
#include <fstream>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bad_input_cli.h"
#include "common/image/image_io.h"

namespace fastrt::testing {
namespace {

// One refused command line: the arguments (shell words, before -o) and the whole stderr.
struct BadValue {
    std::string name;
    std::string args;
    std::string message;
};

std::string test_name(const ::testing::TestParamInfo<BadValue>& info) {
    return info.param.name;
}

// A test name from text: letters and digits kept, everything else '_'.
std::string name_part(const std::string& text) {
    std::string out;
    for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return out;
}

struct NumericOption {
    const char* flag;
    bool integer;
    const char* range;  // Bounds::describe() of its range, as messages write it
};

// Every numeric option: the settings (render_settings.h's field list, the JSON loader's ranges)
// and the others (image size, threads, tiles, preview period).
const std::vector<NumericOption>& numeric_options() {
    static const std::vector<NumericOption> options = {
        {"--width", true, "in [1, 65536]"},
        {"--height", true, "in [1, 65536]"},
        {"--threads", true, "in [1, 4096]"},
        {"--tile-rows", true, "in [1, 65536]"},
        {"--tile-cols", true, "in [1, 65536]"},
        {"--spp", true, "in [1, 1024]"},
        {"--shadow-samples", true, "in [1, 1024]"},
        {"--shadow-probes", true, "in [4, 9]"},
        {"--corner-sample-factor", true, "in [1, 16]"},
        {"--max-depth", true, "in [0, 64]"},
        {"--seed", true, ">= 0"},
        {"--aa-threshold", false, ">= 0"},
        {"--aa-noise-sigmas", false, "in [0, 16]"},
        {"--aa-corner-weight", false, "in [0, 64]"},
        {"--preview-every", false, ">= 0"},
    };
    return options;
}

// Values that are not decimal numbers at all, for either kind, and for integers also the
// fraction and exponent forms. Each is refused as text, quoted. (The label names the test.)
std::vector<BadValue> not_numbers() {
    const std::vector<std::pair<std::string, std::string>> either = {{"0x40", "hex"},
                                                                     {"nan", "nan"},
                                                                     {"inf", "inf"},
                                                                     {"-inf", "minus_inf"},
                                                                     {"", "empty"},
                                                                     {" 4", "leading_space"},
                                                                     {"4 ", "trailing_space"},
                                                                     {"4px", "trailing_garbage"},
                                                                     {"+4", "plus_sign"},
                                                                     {"1e", "bare_exponent"},
                                                                     {"٤", "arabic_indic_digit"}};
    const std::vector<std::pair<std::string, std::string>> integer_only = {{"1e3", "exponent"},
                                                                           {"1.5", "fraction"},
                                                                           {"4.", "trailing_dot"},
                                                                           {".5", "leading_dot"},
                                                                           {"1.0", "point_zero"}};
    std::vector<BadValue> cases;
    for (const NumericOption& o : numeric_options()) {
        auto values = either;
        if (o.integer) values.insert(values.end(), integer_only.begin(), integer_only.end());
        for (const auto& [value, label] : values) {
            const std::string what = o.integer ? "a decimal integer" : "a decimal number";
            cases.push_back({name_part(std::string(o.flag + 2)) + "_" + label,
                             std::string(o.flag) + " " + shell_quoted(value),
                             "fastrt: " + std::string(o.flag) + ": expected " + what + ", got \"" +
                                 value + "\""});
        }
    }
    return cases;
}

// Numbers outside the option's range: negative, overflowing 64 bits, non-finite after
// reading, too large for the float a setting is.
std::vector<BadValue> out_of_range() {
    std::vector<BadValue> cases;
    for (const NumericOption& o : numeric_options()) {
        const std::string flag = o.flag;
        const std::string base = name_part(flag.substr(2));
        cases.push_back({base + "_negative", flag + " -1",
                         "fastrt: " + flag + ": must be " + o.range + ", got -1"});
        if (o.integer) {
            const std::string huge = "18446744073709551616";  // 2^64
            const std::string message =
                flag == "--seed" ? "too large (at most 18446744073709551615), got " + huge
                                 : "must be " + std::string(o.range) + ", got " + huge;
            cases.push_back(
                {base + "_2_to_the_64", flag + " " + huge, "fastrt: " + flag + ": " + message});
        } else {
            cases.push_back({base + "_1e400", flag + " 1e400",
                             "fastrt: " + flag + ": must be finite, got 1e400"});
        }
    }
    const std::vector<BadValue> more = {
        {"width_octal_looking_too_large", "--width 070000",
         "fastrt: --width: must be in [1, 65536], got 070000"},
        {"width_zero", "--width 0", "fastrt: --width: must be in [1, 65536], got 0"},
        {"shadow_probes_not_a_choice", "--shadow-probes 6",
         "fastrt: --shadow-probes: must be 4, 5 or 9, got 6"},
        {"aa_threshold_beyond_float", "--aa-threshold 1e39",
         "fastrt: --aa-threshold: too large for single precision, got 1e39"},
        {"aa_corner_weight_beyond_range", "--aa-corner-weight 64.5",
         "fastrt: --aa-corner-weight: must be in [0, 64], got 64.5"},
        {"seed_minus_zero_point", "--seed -0.0",
         "fastrt: --seed: expected a decimal integer, got \"-0.0\""},
        // A very long number is cut in the message.
        {"spp_100_digits", "--spp " + std::string(100, '9'),
         "fastrt: --spp: must be in [1, 1024], got " + std::string(64, '9') + "..."},
    };
    cases.insert(cases.end(), more.begin(), more.end());
    return cases;
}

// Words, escaping, and the empty file names that used to mean "the default".
std::vector<BadValue> words_and_names() {
    return std::vector<BadValue>{
        {"adaptive_aa_capitalised", "--adaptive-aa On",
         "fastrt: --adaptive-aa: expected on or off, got \"On\""},
        {"adaptive_shadows_empty", "--adaptive-shadows ''",
         "fastrt: --adaptive-shadows: expected on or off, got \"\""},
        {"sampling_unknown", "--sampling sometimes",
         "fastrt: --sampling: expected naive or adaptive, got \"sometimes\""},
        {"width_with_escape_sequence", "--width $'1\\e]0;owned\\a'",
         "fastrt: --width: expected a decimal integer, got \"1\\x1B]0;owned\\x07\""},
        {"seed_with_newline", "--seed $'1\\n2'",
         "fastrt: --seed: expected a decimal integer, got \"1\\n2\""},
        {"empty_output", "-o ''", "fastrt: -o: empty file name"},
        {"empty_scene", "''", "fastrt: scene: empty file name"},
        {"empty_exr", "--exr ''", "fastrt: --exr: empty file name"},
        {"empty_stats", "--stats ''", "fastrt: --stats: empty file name"},
        {"empty_heatmap", "--heatmap ''", "fastrt: --heatmap: empty file name"},
        {"empty_checkpoint", "--checkpoint ''", "fastrt: --checkpoint: empty file name"},
        {"empty_reference", "--reference ''", "fastrt: --reference: empty file name"},
        // A legal 252-byte output whose preview name (260 bytes) cannot exist, with previews
        // asked for.
        {"preview_name_too_long", "-o " + std::string(248, 'p') + ".png --preview-every 1",
         std::string(248, 'p') +
             ".preview.png: file name is 260 bytes, longer than the 255 its folder allows"},
    };
}

void PrintTo(const BadValue& v, std::ostream* os) {
    *os << v.args;
}

// fastrt with `args` on an 8x8 scene, in out/ (which stays empty on a refusal); the scene and
// -o come from the case itself where they are what the case is about.
class CliValues : public BadInputFolder {
  protected:
    void SetUp() override {
        BadInputFolder::SetUp();
        std::ofstream(dir_ / "tiny.json") << R"({"image": {"width": 8, "height": 8}})";
    }

    int run_args(const std::string& args) {
        const bool has_output = args.rfind("-o ", 0) == 0;
        const bool has_scene = args.rfind("'' ", 0) == 0 || args == "''";
        const std::string scene = has_scene ? "" : " ../tiny.json";
        const std::string cmd = "cd " + shell_quoted((dir_ / "out").string()) + " && " +
                                shell_quoted(FASTRT_BINARY) + scene + " -q " + args +
                                (has_output ? "" : " -o o.png") + " >" +
                                shell_quoted((dir_ / "stdout").string()) + " 2>" +
                                shell_quoted((dir_ / "stderr").string());
        // $'...' needs bash.
        return std::system(("bash -c " + shell_quoted(cmd)).c_str());
    }
};

class CliValueRefused : public CliValues, public ::testing::WithParamInterface<BadValue> {};

TEST_P(CliValueRefused, ExitsTwoWithOneLineAndNoOutput) {
    const BadValue& bad = ::testing::WithParamInterface<BadValue>::GetParam();
    const BadInput expected{bad.args.c_str(), bad.message.c_str()};
    expect_refused_with_one_line(run_args(bad.args), expected);
}

INSTANTIATE_TEST_SUITE_P(NotNumbers, CliValueRefused, ::testing::ValuesIn(not_numbers()),
                         test_name);
INSTANTIATE_TEST_SUITE_P(OutOfRange, CliValueRefused, ::testing::ValuesIn(out_of_range()),
                         test_name);
INSTANTIATE_TEST_SUITE_P(WordsAndNames, CliValueRefused, ::testing::ValuesIn(words_and_names()),
                         test_name);

// Accepted forms, and what they mean: the settings a run used, from its --stats report.
struct GoodValue {
    std::string name;
    std::string args;
    std::string key;       // in the report's "settings", or "width" for the image
    std::string expected;  // the value there, as JSON text
};

class CliValueAccepted : public CliValues, public ::testing::WithParamInterface<GoodValue> {};

TEST_P(CliValueAccepted, MeansItsDecimalValue) {
    const GoodValue& good = ::testing::WithParamInterface<GoodValue>::GetParam();
    const std::string cmd = "cd " + shell_quoted((dir_ / "out").string()) + " && " +
                            shell_quoted(FASTRT_BINARY) + " ../tiny.json -q " + good.args +
                            " -o o.png --stats s.json 2>" +
                            shell_quoted((dir_ / "stderr").string());
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(dir_ / "stderr");
    const nlohmann::json report = nlohmann::json::parse(slurp(dir_ / "out" / "s.json"));
    if (good.key == "width") {
        EXPECT_EQ(read_png((dir_ / "out" / "o.png").string()).width, std::stoi(good.expected));
    } else {
        EXPECT_EQ(report["settings"][good.key].dump(), good.expected) << report.dump();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Forms, CliValueAccepted,
    ::testing::Values(
        GoodValue{"width_leading_zero_is_decimal", "--width 0012", "width", "12"},
        GoodValue{"width_09_is_not_an_octal_error", "--width 09", "width", "9"},
        GoodValue{"seed_leading_zero_is_decimal", "--seed 0123", "seed", "123"},
        GoodValue{"seed_largest", "--seed 18446744073709551615", "seed", "18446744073709551615"},
        GoodValue{"max_depth_minus_zero", "--max-depth -0", "max_depth", "0"},
        GoodValue{"aa_threshold_leading_dot", "--aa-threshold .5", "aa_threshold", "0.5"},
        GoodValue{"aa_threshold_trailing_dot", "--aa-threshold 2.", "aa_threshold", "2.0"},
        GoodValue{"aa_threshold_exponent", "--aa-threshold 25e-2", "aa_threshold", "0.25"},
        GoodValue{"spp_equals_sign", "--spp=016", "aa_samples", "16"}),
    [](const ::testing::TestParamInfo<GoodValue>& i) { return i.param.name; });

// A legal output name of up to 255 bytes renders, streamed and with the film (whose EXR has a
// long name too); 256 bytes is refused before rendering, with the limit in the message.
struct LongName {
    std::size_t bytes;
    bool film;
};

class CliLongOutputName : public CliValues, public ::testing::WithParamInterface<LongName> {};

TEST_P(CliLongOutputName, RendersUpToNameMax) {
    const LongName p = ::testing::WithParamInterface<LongName>::GetParam();
    const std::string png = std::string(p.bytes - 4, 'p') + ".png";
    const std::string exr = std::string(p.bytes - 4, 'e') + ".exr";
    const std::string args = "-o " + png + (p.film ? " --exr " + exr : "");
    const int status = run_args(args);
    ASSERT_TRUE(WIFEXITED(status));
    if (p.bytes <= 255) {
        EXPECT_EQ(WEXITSTATUS(status), 0) << slurp(dir_ / "stderr");
        EXPECT_EQ(read_png((dir_ / "out" / png).string()).width, 8);
        if (p.film) {
            EXPECT_EQ(read_exr((dir_ / "out" / exr).string()).width, 8);
        }
        std::size_t files = 0;
        for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_ / "out")) ++files;
        EXPECT_EQ(files, p.film ? 2u : 1u) << "a temporary or probe file was left";
    } else {
        const std::string message = png + ": file name is " + std::to_string(p.bytes) +
                                    " bytes, longer than the 255 its folder allows";
        expect_refused_with_one_line(status, BadInput{png.c_str(), message.c_str()});
    }
}

INSTANTIATE_TEST_SUITE_P(Names, CliLongOutputName,
                         ::testing::Values(LongName{252, false}, LongName{252, true},
                                           LongName{255, false}, LongName{255, true},
                                           LongName{256, false}),
                         [](const ::testing::TestParamInfo<LongName>& i) {
                             return std::to_string(i.param.bytes) +
                                    (i.param.film ? "_film" : "_streamed");
                         });

}  // namespace
}  // namespace fastrt::testing
