// Every value that can be given both on the command line and in a JSON scene has one range and
// one message: the same value is refused both ways with the same reason, only the place in
// front differs ("fastrt: --spp: " against "s.json: sampling.aa_samples: "). The cases come
// from the settings' field list (render_settings.h), so a new setting is covered when it is
// added, and from the image size, whose limits live in scene_limits.h.
#include <cmath>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bad_input_cli.h"
#include "common/scene/render_settings.h"
#include "common/scene/value_bounds.h"

namespace fastrt::testing {
namespace {

struct RangePair {
    std::string name;
    std::string cli_args;    // after the scene
    std::string cli_place;   // "--spp"
    std::string json;        // the scene's text
    std::string json_place;  // "sampling.aa_samples"
    std::string reason;      // what both say after the place
};

void PrintTo(const RangePair& p, std::ostream* os) {
    *os << p.cli_args;
}

std::string sampling_scene(const std::string& key, const std::string& value) {
    return R"({"image": {"width": 8, "height": 8}, "sampling": {")" + key + "\": " + value + "}}";
}

// A value just outside the setting's range (or between its choices), as both readers write it.
template <typename T>
std::vector<std::string> outside_values(const SettingField<T>& f) {
    std::vector<std::string> values;
    if (f.choice_count > 0) {
        for (int v = static_cast<int>(f.min); v <= static_cast<int>(f.max); ++v) {
            if (!f.accepts(v)) {
                values.push_back(std::to_string(v));  // in the interval, not a choice
                break;
            }
        }
    }
    if (f.min > 0) values.push_back(format_number(f.min - 1));
    if (f.min == 0) values.push_back(std::is_same_v<T, float> ? "-0.5" : "-1");
    if (std::isfinite(f.max)) {
        values.push_back(format_number(f.max + (std::is_same_v<T, float> ? 0.5 : 1)));
    }
    return values;
}

std::vector<RangePair> pairs() {
    std::vector<RangePair> out;
    for_each_setting([&](const auto& f) {
        using T = std::remove_cv_t<std::remove_reference_t<decltype(RenderSettings{}.*f.member)>>;
        // A bool is on|off on the line and true|false in JSON: a type, not a range.
        if constexpr (!std::is_same_v<T, bool>) {
            if (f.flag == nullptr) return;
            for (const std::string& v : outside_values(f)) {
                std::string name = std::string(f.key) + "_" + v;
                for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                // Outside the interval, both say the interval; inside it but not a choice,
                // the choices.
                const bool inside = f.bounds().contains(std::stod(v));
                const std::string reason =
                    "must be " + (inside ? f.range_text() : f.bounds().describe()) + ", got " + v;
                out.push_back({name, std::string(f.flag) + " " + v, f.flag,
                               sampling_scene(f.key, v), std::string("sampling.") + f.key, reason});
            }
        }
    });
    for (const char* side : {"width", "height"}) {
        for (const char* v : {"0", "65537"}) {
            const std::string other = std::string(side) == "width" ? "height" : "width";
            out.push_back(
                {std::string("image_") + side + "_" + v, std::string("--") + side + " " + v,
                 std::string("--") + side,
                 std::string(R"({"image": {")") + side + "\": " + v + ", \"" + other + "\": 8}}",
                 std::string("image.") + side, std::string("must be in [1, 65536], got ") + v});
        }
    }
    out.push_back({"image_area", "--width 30000 --height 20000", "--width, --height",
                   R"({"image": {"width": 30000, "height": 20000}})", "image",
                   "too large, 30000x20000 = 600000000 pixels (max 268435456)"});
    return out;
}

class OneRange : public BadInputFolder, public ::testing::WithParamInterface<RangePair> {
  protected:
    int run_fastrt(const std::string& args) {
        const std::string cmd = "cd " + shell_quoted(dir_.string()) + " && " +
                                shell_quoted(FASTRT_BINARY) + " " + args + " -q -o out/o.png >" +
                                shell_quoted((dir_ / "stdout").string()) + " 2>" +
                                shell_quoted((dir_ / "stderr").string());
        return std::system(cmd.c_str());
    }
};

TEST_P(OneRange, CommandLineRefusesAsTheSceneDoes) {
    const RangePair& p = GetParam();
    std::ofstream(dir_ / "tiny.json") << R"({"image": {"width": 8, "height": 8}})";
    const std::string message = "fastrt: " + p.cli_place + ": " + p.reason;
    expect_refused_with_one_line(run_fastrt("tiny.json " + p.cli_args),
                                 BadInput{p.cli_args.c_str(), message.c_str()});
}

TEST_P(OneRange, SceneRefusesAsTheCommandLineDoes) {
    const RangePair& p = GetParam();
    std::ofstream(dir_ / "s.json") << p.json;
    const std::string message = "s.json: " + p.json_place + ": " + p.reason;
    expect_refused_with_one_line(run_fastrt("s.json"), BadInput{p.json.c_str(), message.c_str()});
}

INSTANTIATE_TEST_SUITE_P(Pairs, OneRange, ::testing::ValuesIn(pairs()),
                         [](const ::testing::TestParamInfo<RangePair>& i) { return i.param.name; });

}  // namespace
}  // namespace fastrt::testing
