// How to sample and how deep to trace. Defaults here are the documented defaults; the scene's
// "sampling" block and then the command line override them.
//
// Every setting is one row of for_each_setting below: its JSON key, its command-line flag, its
// range and its help. The JSON loader, the command line, the scene codec (which writes the
// rows in this order), the run report and the tests' comparator all walk that list, so a new
// setting is a field here, a row there, and the code that uses it.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "common/scene/value_bounds.h"

namespace fastrt {

struct RenderSettings {
    bool adaptive_aa = true;       // corner grid + refinement; off = aa_samples per pixel
    bool adaptive_shadows = true;  // probe shadow rays first; off = shadow_samples always
    bool hard_shadows = false;     // area lights act as points at their centre (Tachyon's look)
    int aa_samples = 9;            // jittered samples per refined (or naive) pixel
    float aa_threshold = 0.01f;    // max corner contrast (sRGB-encoded, per channel) unrefined
    int shadow_samples = 9;        // random points on an area light when sampled
    int shadow_probes = 5;         // visibility probes of the adaptive test: 4, 5 or 9
    // Pixel corners decide refinement and are shared by 4 pixels, so their sampled estimates
    // (area lights, ambient occlusion) take this many times the samples (docs/sampling.md).
    int corner_sample_factor = 4;
    // Corner differences within this many standard deviations of the corners' own sampling
    // noise do not refine a pixel; 0 = the paper's plain contrast test.
    float aa_noise_sigmas = 2.0f;
    // A pixel whose corners lie on straight runs of their neighbouring corners (a smooth
    // gradient, which the corner mean already averages well) is not refined; off = the
    // paper's contrast test alone.
    bool aa_curvature_test = true;
    // A refined pixel's value also counts its 4 corner rays, together worth this many
    // stratified samples (AdaptiveSampler::corner_share); 0 = the paper's, jittered alone.
    float aa_corner_weight = 2.0f;
    int max_depth = 5;       // reflection/refraction bounces after the camera ray
    std::uint64_t seed = 1;  // keys the counter-based random numbers
};

// Tripwire: a field added above needs its row in for_each_setting below (then update the size;
// the sizes are those of the x86-64 and AArch64 ABIs).
static_assert(sizeof(RenderSettings) == 48, "RenderSettings changed: add its for_each_setting row");

// Bounds shared with the Tachyon reader, which maps its own keywords onto these fields.
inline constexpr int kSampleCountLimit = 1024;  // aa_samples, shadow_samples
inline constexpr int kBounceLimit = 64;         // max_depth

// One setting: where it lives and what values it accepts. Bools take 0..1; seed any uint64.
template <typename T>
struct SettingField {
    T RenderSettings::*member;
    const char* key;   // in the scene's "sampling" block, the codec's errors and the report
    const char* flag;  // command-line option; nullptr where the CLI spells it otherwise
    double min;
    double max;  // infinity: unbounded above
    // Where only some values in [min, max] are allowed (shadow_probes: 4, 5, 9); 0 = all.
    int choice_count = 0;
    std::array<int, 3> choices{};
    const char* help = "";

    // [min, max], or >= min where max is infinite: the interval the readers check.
    Bounds bounds() const {
        return max == Bounds::kInf ? Bounds::at_least(min) : Bounds::closed(min, max);
    }

    bool accepts(double v) const {
        if (!bounds().contains(v)) return false;
        if (choice_count == 0) return true;
        for (int i = 0; i < choice_count; ++i) {
            if (v == choices[static_cast<std::size_t>(i)]) return true;
        }
        return false;
    }

    // "[1, 16]", ">= 0" or "4, 5 or 9", for messages.
    std::string range_text() const {
        if (choice_count == 0 && max == Bounds::kInf) return ">= " + format_number(min);
        if (choice_count == 0) return "[" + format_number(min) + ", " + format_number(max) + "]";
        std::string text;
        for (int i = 0; i < choice_count; ++i) {
            if (i > 0) text += i + 1 == choice_count ? " or " : ", ";
            text += std::to_string(choices[static_cast<std::size_t>(i)]);
        }
        return text;
    }
};

// Calls visit(field) for every setting, in the codec's order (the struct's).
template <typename Visit>
void for_each_setting(Visit&& visit) {
    using S = RenderSettings;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    visit(SettingField<bool>{&S::adaptive_aa,
                             "adaptive_aa",
                             "--adaptive-aa",
                             0,
                             1,
                             0,
                             {},
                             "Corner-grid anti-aliasing with refinement"});
    visit(SettingField<bool>{&S::adaptive_shadows,
                             "adaptive_shadows",
                             "--adaptive-shadows",
                             0,
                             1,
                             0,
                             {},
                             "Probe each area light with --shadow-probes shadow rays first; "
                             "sample it only where they disagree (a penumbra)"});
    visit(SettingField<bool>{&S::hard_shadows, "hard_shadows", nullptr, 0, 1});
    visit(SettingField<int>{&S::aa_samples,
                            "aa_samples",
                            "--spp",
                            1,
                            kSampleCountLimit,
                            0,
                            {},
                            "Jittered samples per refined (or naive) pixel"});
    visit(SettingField<float>{&S::aa_threshold,
                              "aa_threshold",
                              "--aa-threshold",
                              0,
                              kInf,
                              0,
                              {},
                              "Corner contrast (sRGB-encoded, per channel) above which a pixel "
                              "is refined"});
    visit(SettingField<int>{&S::shadow_samples,
                            "shadow_samples",
                            "--shadow-samples",
                            1,
                            kSampleCountLimit,
                            0,
                            {},
                            "Random points per sampled area light"});
    visit(SettingField<int>{&S::shadow_probes,
                            "shadow_probes",
                            "--shadow-probes",
                            4,
                            9,
                            3,
                            {4, 5, 9},
                            "Visibility probes of the adaptive shadow test: 4 (corners), 5 (+ "
                            "centre), 9 (3x3)"});
    visit(SettingField<int>{&S::corner_sample_factor,
                            "corner_sample_factor",
                            "--corner-sample-factor",
                            1,
                            16,
                            0,
                            {},
                            "Pixel corners take this many times the area-light and AO samples"});
    visit(SettingField<float>{&S::aa_noise_sigmas,
                              "aa_noise_sigmas",
                              "--aa-noise-sigmas",
                              0,
                              16,
                              0,
                              {},
                              "Corner differences within this many standard deviations of the "
                              "corners' sampling noise do not refine (0: plain contrast test)"});
    visit(SettingField<bool>{&S::aa_curvature_test,
                             "aa_curvature_test",
                             "--aa-curvature-test",
                             0,
                             1,
                             0,
                             {},
                             "Refine only where the corners also curve against their neighbours, "
                             "not on smooth gradients (off: contrast test alone)"});
    visit(SettingField<float>{&S::aa_corner_weight,
                              "aa_corner_weight",
                              "--aa-corner-weight",
                              0,
                              64,
                              0,
                              {},
                              "A refined pixel also averages its 4 corner rays, together worth "
                              "this many jittered samples (0: the jittered samples alone)"});
    visit(SettingField<int>{&S::max_depth,
                            "max_depth",
                            "--max-depth",
                            0,
                            kBounceLimit,
                            0,
                            {},
                            "Reflection/refraction bounces"});
    visit(SettingField<std::uint64_t>{
        &S::seed, "seed", "--seed", 0, kInf, 0, {}, "Seed of the counter-based random numbers"});
}

}  // namespace fastrt
