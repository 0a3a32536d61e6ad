// Quality presets (--quality, the sampling block's "quality"): each is a set of existing sample
// counts; a count given explicitly wins over the preset, on the command line and in JSON.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/cli_options.h"
#include "common/scene/quality_presets.h"
#include "common/scene/scene_loader.h"

namespace fastrt {
namespace {

// The settings `args` give over `scene` (CLI11 parses a reversed vector).
RenderSettings with_args(const RenderSettings& scene, std::vector<std::string> args) {
    CLI::App app;
    CliOptions options;
    add_cli_options(app, options);
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
    return effective_settings(scene, options);
}

TEST(QualityPresets, EachPresetSetsItsSampleCounts) {
    RenderSettings scene;
    scene.aa_samples = 1;  // a Tachyon scene's, say
    scene.shadow_samples = 2;
    EXPECT_EQ(with_args(scene, {"--quality", "draft"}).aa_samples, 4);
    EXPECT_EQ(with_args(scene, {"--quality", "draft"}).shadow_samples, 4);
    EXPECT_EQ(with_args(scene, {"--quality", "default"}).aa_samples, RenderSettings{}.aa_samples);
    EXPECT_EQ(with_args(scene, {"--quality", "default"}).shadow_samples,
              RenderSettings{}.shadow_samples);
    const RenderSettings final_settings = with_args(scene, {"--quality", "final"});
    EXPECT_EQ(final_settings.aa_samples, 16);
    EXPECT_EQ(final_settings.shadow_samples, 16);
    // Nothing else changes.
    RenderSettings expected = scene;
    expected.aa_samples = 16;
    expected.shadow_samples = 16;
    EXPECT_EQ(final_settings.aa_threshold, expected.aa_threshold);
    EXPECT_EQ(final_settings.corner_sample_factor, expected.corner_sample_factor);
    EXPECT_EQ(final_settings.seed, expected.seed);
    // No preset: the scene's own.
    EXPECT_EQ(with_args(scene, {}).aa_samples, 1);
}

TEST(QualityPresets, ExplicitOptionsWinWhereverTheyStand) {
    const RenderSettings scene;
    for (const auto& args : {std::vector<std::string>{"--quality", "final", "--spp", "5"},
                             std::vector<std::string>{"--spp", "5", "--quality", "final"}}) {
        const RenderSettings s = with_args(scene, args);
        EXPECT_EQ(s.aa_samples, 5);
        EXPECT_EQ(s.shadow_samples, 16);
    }
}

TEST(QualityPresets, UnknownPresetIsRefused) {
    try {
        with_args(RenderSettings{}, {"--quality", "best"});
        ADD_FAILURE() << "accepted";
    } catch (const CLI::ParseError& e) {
        EXPECT_NE(std::string(e.what()).find("expected draft, default or final, got \"best\""),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(parse_scene_json(R"({"sampling": {"quality": "best"}})", "s.json", ""),
                 SceneError);
    try {
        parse_scene_json(R"({"sampling": {"quality": "fina"}})", "s.json", "");
        ADD_FAILURE() << "accepted";
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("s.json: sampling.quality: ", 0), 0u) << e.what();
    }
}

TEST(QualityPresets, JsonKeysOfTheBlockOverrideItsPreset) {
    const Scene a =
        parse_scene_json(R"({"sampling": {"aa_samples": 7, "quality": "final"}})", "s.json", "");
    EXPECT_EQ(a.settings.aa_samples, 7);
    EXPECT_EQ(a.settings.shadow_samples, 16);
    const Scene b = parse_scene_json(R"({"sampling": {"quality": "draft"}})", "s.json", "");
    EXPECT_EQ(b.settings.aa_samples, 4);
    EXPECT_EQ(b.settings.shadow_samples, 4);
    // The command line's preset overrides the scene's counts, its own counts the preset.
    EXPECT_EQ(with_args(a.settings, {"--quality", "draft"}).aa_samples, 4);
}

}  // namespace
}  // namespace fastrt
