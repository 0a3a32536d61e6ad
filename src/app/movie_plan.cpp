#include "app/movie_plan.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "app/frame_list.h"
#include "app/frame_range.h"
#include "app/output_pattern.h"
#include "common/base/message_text.h"

namespace fastrt {
namespace {

// The bundled default scene's name in a list.
constexpr const char* kDefaultSceneEntry = "-";

struct PatternOption {
    const char* option;
    std::string CliOptions::*member;
};
constexpr PatternOption kPatternOptions[] = {{"-o", &CliOptions::output},
                                             {"--exr", &CliOptions::exr_path},
                                             {"--heatmap", &CliOptions::heatmap_path},
                                             {"--checkpoint", &CliOptions::checkpoint_path}};

}  // namespace

MoviePlan plan_movie(const CliOptions& opt) {
    MoviePlan plan;
    std::vector<std::string> scenes;
    if (!opt.frames_list.empty()) {
        scenes = read_frame_list(opt.frames_list);
        plan.movie = true;
    } else {
        scenes = opt.scene_paths;
        if (scenes.empty()) scenes.push_back(kDefaultSceneEntry);
        plan.movie = scenes.size() > 1;
    }
    plan.list_size = static_cast<int>(scenes.size());
    for (const int number : parse_frame_range(opt.frame_range, plan.list_size)) {
        const std::string& scene = scenes[static_cast<std::size_t>(number - 1)];
        plan.frames.push_back({number, scene == kDefaultSceneEntry ? std::string() : scene});
    }
    const bool several = plan.frames.size() > 1;
    const std::string count = std::to_string(plan.frames.size());
    for (const PatternOption& p : kPatternOptions) {
        const std::string& text = opt.*p.member;
        if (text.empty()) {
            if (several && p.member == &CliOptions::output) {
                throw std::invalid_argument("-o: " + count +
                                            " frames need an output pattern with the frame "
                                            "number, e.g. -o 'frame-%04d.png'");
            }
            continue;
        }
        const OutputPattern pattern(text, p.option);
        if (several && !pattern.has_conversion()) {
            throw std::invalid_argument(
                std::string(p.option) + ": " + quote_text(text, kMaxQuotedPathChars) +
                " names one file for " + count + " frames; give it the frame number, e.g. %04d");
        }
    }
    if (several && !opt.reference_path.empty()) {
        throw std::invalid_argument("--reference: one reference image cannot match " + count +
                                    " frames; compare one frame at a time");
    }
    return plan;
}

CliOptions frame_options(const CliOptions& opt, const MovieFrame& frame) {
    CliOptions f = opt;
    f.scene_path = frame.scene;
    for (const PatternOption& p : kPatternOptions) {
        std::string& text = f.*p.member;
        if (!text.empty()) text = OutputPattern(text, p.option).name(frame.number);
    }
    return f;
}

bool frame_is_finished(const CliOptions& frame) {
    std::error_code ec;
    const bool png = std::filesystem::exists(output_png_path(frame), ec);
    const bool checkpoint =
        !frame.checkpoint_path.empty() && std::filesystem::exists(frame.checkpoint_path, ec);
    return png && !checkpoint;
}

void remove_frame_leftovers(const CliOptions& frame) {
    std::error_code ec;
    if (!frame.checkpoint_path.empty()) std::filesystem::remove(frame.checkpoint_path, ec);
    std::filesystem::remove(preview_png_path(frame), ec);
}

std::string frame_label(const MoviePlan& plan, const MovieFrame& frame) {
    return "frame " + std::to_string(frame.number) + " of " + std::to_string(plan.list_size) +
           " (" +
           (frame.scene.empty() ? std::string("the default scene")
                                : quote_text(frame.scene, kMaxQuotedPathChars)) +
           ")";
}

}  // namespace fastrt
