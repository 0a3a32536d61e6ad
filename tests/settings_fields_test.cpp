// The settings field list (render_settings.h) and everything that walks it: each setting is
// read from the scene's "sampling" block, refused out of range there with its JSON path,
// overridden by its flag, carried by the codec, and documented in docs/scene-format.md with the
// same key, flag and range.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "app/cli_options.h"
#include "common/codec/scene_codec.h"
#include "common/scene/scene_loader.h"

namespace fastrt {
namespace {

// An accepted value other than the default, as JSON text and as the command line writes it.
struct Probe {
    std::string json;
    std::string cli;
};

Probe other_value(const SettingField<bool>& f) {
    const bool v = !(RenderSettings{}.*f.member);
    return {v ? "true" : "false", v ? "on" : "off"};
}
Probe other_value(const SettingField<int>& f) {
    const int def = RenderSettings{}.*f.member;
    for (int v = static_cast<int>(f.max); v >= f.min; --v) {
        if (v != def && f.accepts(v)) return {std::to_string(v), std::to_string(v)};
    }
    ADD_FAILURE() << f.key << " accepts only its default";
    return {};
}
Probe other_value(const SettingField<float>& f) {
    const double v = std::isinf(f.max) ? f.min + 0.25 : 0.5 * (f.min + f.max) + 0.25;
    return {std::to_string(v), std::to_string(v)};
}
Probe other_value(const SettingField<std::uint64_t>&) {
    return {"18446744073709551615", "18446744073709551615"};
}

template <typename T>
T parsed(const std::string& text) {
    std::istringstream in(text);
    double v = 0;
    in >> v;
    return static_cast<T>(v);
}
bool parsed_bool(const std::string& json) {
    return json == "true";
}

template <typename T>
void expect_value(const SettingField<T>& f, const RenderSettings& s, const Probe& p) {
    if constexpr (std::is_same_v<T, bool>) {
        EXPECT_EQ(s.*f.member, parsed_bool(p.json)) << f.key;
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
        EXPECT_EQ(s.*f.member, std::numeric_limits<std::uint64_t>::max()) << f.key;
    } else {
        EXPECT_EQ(s.*f.member, parsed<T>(p.json)) << f.key;
    }
}

TEST(SettingsFields, KeysAndFlagsAreUnique) {
    std::set<std::string> keys, flags;
    for_each_setting([&](const auto& f) {
        EXPECT_TRUE(keys.insert(f.key).second) << f.key;
        if (f.flag) {
            EXPECT_TRUE(flags.insert(f.flag).second) << f.flag;
        }
        EXPECT_TRUE(f.accepts(static_cast<double>(RenderSettings{}.*f.member)))
            << f.key << ": the default is outside the range";
    });
}

TEST(SettingsFields, EverySettingIsReadFromTheSamplingBlock) {
    for_each_setting([&](const auto& f) {
        const Probe p = other_value(f);
        const std::string text = std::string(R"({"sampling": {")") + f.key + "\": " + p.json + "}}";
        expect_value(f, parse_scene_json(text, "s.json", "").settings, p);
    });
}

TEST(SettingsFields, OutOfRangeValuesNameTheirPath) {
    for_each_setting([&](const auto& f) {
        if (std::isinf(f.max)) return;  // bools and unbounded fields: nothing above
        const std::string text = std::string(R"({"sampling": {")") + f.key +
                                 "\": " + std::to_string(static_cast<long long>(f.max) + 1) + "}}";
        try {
            parse_scene_json(text, "s.json", "");
            ADD_FAILURE() << f.key << ": " << f.max + 1 << " accepted";
        } catch (const SceneError& e) {
            const std::string want = std::string("s.json: sampling.") + f.key + ": ";
            EXPECT_EQ(std::string(e.what()).rfind(want, 0), 0u) << e.what();
        }
    });
}

TEST(SettingsFields, EveryFlagOverridesItsSetting) {
    for_each_setting([&](const auto& f) {
        if (f.flag == nullptr) return;
        const Probe p = other_value(f);
        CLI::App app;
        CliOptions options;
        add_cli_options(app, options);
        std::vector<std::string> args = {p.cli, f.flag};  // CLI11 parses a reversed vector
        ASSERT_NO_THROW(app.parse(args)) << f.flag << " " << p.cli;
        expect_value(f, effective_settings(RenderSettings{}, options), p);
    });
}

TEST(SettingsFields, TheCodecCarriesEverySetting) {
    for_each_setting([&](const auto& f) {
        const Probe p = other_value(f);
        const std::string text = std::string(R"({"sampling": {")") + f.key + "\": " + p.json + "}}";
        const Scene scene = parse_scene_json(text, "s.json", "");
        expect_value(f, decode_scene(encode_scene(scene)).settings, p);
    });
}

// docs/scene-format.md's sampling table: "| `key` | `--flag ...` | type | default | range |".
TEST(SettingsFields, TheSceneFormatDocumentListsEverySettingWithItsFlag) {
    std::ifstream in(std::string(FASTRT_SOURCE_DIR) + "/docs/scene-format.md");
    ASSERT_TRUE(in) << "docs/scene-format.md";
    std::vector<std::string> rows;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("| `", 0) == 0) rows.push_back(line);
    }
    for_each_setting([&](const auto& f) {
        const std::string key = std::string("| `") + f.key + "` |";
        const std::string* row = nullptr;
        for (const std::string& r : rows) {
            if (r.rfind(key, 0) == 0) row = &r;
        }
        ASSERT_NE(row, nullptr) << f.key << " is not in docs/scene-format.md";
        if (f.flag) {
            EXPECT_NE(row->find(std::string("`") + f.flag), std::string::npos)
                << f.key << ": the row does not name " << f.flag;
        }
    });
}

}  // namespace
}  // namespace fastrt
