// Named sets of existing settings (--quality, the sampling block's "quality"): a coarse knob
// for users who do not want to pick sample counts. A preset only writes sample counts, so any
// setting given explicitly afterwards wins, and images stay as deterministic as the settings
// they stand for. docs/choosing-settings.md has each preset's time and error.
#pragma once

#include <array>
#include <cstddef>

#include "common/scene/render_settings.h"

namespace fastrt {

struct QualityPreset {
    const char* name;
    int aa_samples;
    int shadow_samples;
};

// Draft: a quick look (3.5-5.5 dB below the defaults on the measured scenes, for 55-80% of
// their rays); default: the settings' own defaults; final: 16 x 16 (2.5-3 dB above them, for
// about 1.6x the rays).
inline constexpr std::array<QualityPreset, 3> kQualityPresets{{
    {"draft", 4, 4},
    {"default", 9, 9},
    {"final", 16, 16},
}};

inline void apply_quality_preset(RenderSettings& settings, std::size_t preset) {
    settings.aa_samples = kQualityPresets[preset].aa_samples;
    settings.shadow_samples = kQualityPresets[preset].shadow_samples;
}

}  // namespace fastrt
