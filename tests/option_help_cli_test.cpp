// What the command line tells a user who asks or slips: --help shows every setting's default
// and says what the adaptive shadow test really does, and a misspelt option gets the usual one
// line, with the nearest known names when some are close (app/option_suggestion.h) and none
// when nothing is.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/option_suggestion.h"
#include "bad_input_cli.h"
#include "common/scene/render_settings.h"
#include "common/scene/value_bounds.h"
#include "run_command.h"

namespace fastrt::testing {
namespace {

std::string help_text() {
    return run_command(shell_quoted(FASTRT_BINARY) + " --help 2>&1").output;
}

// The help line of `flag`, joined with the lines CLI11 wraps it onto, up to the next option.
std::string help_entry(const std::string& help, const std::string& flag) {
    const std::size_t at = help.find("  " + flag + " ");
    if (at == std::string::npos) return "";
    const std::size_t next = help.find("\n  -", at + 1);
    return help.substr(at, next == std::string::npos ? std::string::npos : next - at);
}

TEST(OptionHelp, EverySettingShowsItsDefault) {
    const std::string help = help_text();
    int checked = 0;
    for_each_setting([&](const auto& f) {
        if (f.flag == nullptr) return;
        const auto value = RenderSettings{}.*f.member;
        std::string text;
        if constexpr (std::is_same_v<decltype(value), const bool>) {
            text = value ? "on" : "off";
        } else if constexpr (std::is_same_v<decltype(value), const float>) {
            text = format_float(value);
        } else {
            text = format_number(static_cast<double>(value));
        }
        EXPECT_NE(help_entry(help, f.flag).find("(default " + text + ")"), std::string::npos)
            << f.flag << " in:\n"
            << help_entry(help, f.flag);
        ++checked;
    });
    EXPECT_GE(checked, 10);
}

TEST(OptionHelp, AdaptiveShadowsSaysProbesNotFourCorners) {
    const std::string entry = help_entry(help_text(), "--adaptive-shadows");
    EXPECT_NE(entry.find("--shadow-probes"), std::string::npos) << entry;
    EXPECT_EQ(entry.find("4 corner"), std::string::npos) << entry;
}

TEST(OptionHelp, OtherOptionsSayWhatTheyDefaultTo) {
    const std::string help = help_text();
    for (const char* flag : {"--width", "--height", "--threads", "--tile-rows", "--sampling",
                             "--preview-every", "-o,--output"}) {
        EXPECT_NE(help_entry(help, flag).find("default"), std::string::npos)
            << flag << ":\n"
            << help_entry(help, flag);
    }
}

TEST(OptionSuggestion, EditDistanceCountsASwapAsOne) {
    EXPECT_EQ(option_edit_distance("widht", "width"), 1u);
    EXPECT_EQ(option_edit_distance("spp", "spp"), 0u);
    EXPECT_EQ(option_edit_distance("", "abc"), 3u);
    EXPECT_EQ(option_edit_distance("seed", "sed"), 1u);
    EXPECT_EQ(option_edit_distance("kitten", "sitting"), 3u);
}

TEST(OptionSuggestion, FarNamesAreNotSuggested) {
    const std::vector<KnownOptionName> known = {{"width", "--width"}, {"spp", "--spp"}};
    EXPECT_TRUE(suggest_options("--frobnicate", known).empty());
    EXPECT_TRUE(suggest_options("--", known).empty());
    EXPECT_EQ(suggestion_text({}), "");
}

// fastrt with a misspelt option: exit 2, one line, no output file.
struct Misspelt {
    const char* name;
    const char* args;
    const char* message;
};

class MisspeltOption : public BadInputFolder, public ::testing::WithParamInterface<Misspelt> {};

TEST_P(MisspeltOption, GetsOneLineWithTheNearestNames) {
    const Misspelt& m = GetParam();
    const std::string cmd = "cd " + shell_quoted(dir_.string()) + " && " +
                            shell_quoted(FASTRT_BINARY) + " " + m.args + " -o out/o.png >" +
                            shell_quoted((dir_ / "stdout").string()) + " 2>" +
                            shell_quoted((dir_ / "stderr").string());
    // $'...' needs bash.
    expect_refused_with_one_line(std::system(("bash -c " + shell_quoted(cmd)).c_str()),
                                 BadInput{m.args, m.message});
}

INSTANTIATE_TEST_SUITE_P(
    Table, MisspeltOption,
    ::testing::Values(
        Misspelt{"widht", "--widht 64", "fastrt: --widht: unknown option; did you mean --width?"},
        Misspelt{"sample", "--sample 4",
                 "fastrt: --sample: unknown option; did you mean --shadow-samples, "
                 "--corner-sample-factor or --spp?"},
        Misspelt{"spp_typo_with_equals", "--sp=4",
                 "fastrt: --sp: unknown option; did you mean --spp?"},
        Misspelt{"json_key", "--max_depth 3",
                 "fastrt: --max_depth: unknown option; did you mean --max-depth?"},
        Misspelt{"json_key_of_spp", "--aa-samples 4",
                 "fastrt: --aa-samples: unknown option; did you mean --spp?"},
        Misspelt{"case", "--Seed 3", "fastrt: --Seed: unknown option; did you mean --seed?"},
        Misspelt{"thread", "--thread 2",
                 "fastrt: --thread: unknown option; did you mean --threads?"},
        Misspelt{"verbos", "--verbos", "fastrt: --verbos: unknown option; did you mean --verbose?"},
        Misspelt{"nothing_close", "--frobnicate", "fastrt: --frobnicate: unknown option"},
        Misspelt{"escaped", "$'--widt\\x1b'",
                 "fastrt: --widt\\x1B: unknown option; did you mean --width?"}),
    [](const ::testing::TestParamInfo<Misspelt>& i) { return i.param.name; });

}  // namespace
}  // namespace fastrt::testing
