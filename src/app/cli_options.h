// The command line shared by fastrt and (later) fastrt-mpi: one options struct, defaults in
// the struct, bound to CLI11 in one place.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/scene/render_settings.h"
#include "common/scene/scene.h"
#include "master/progress_bar.h"

namespace fastrt {

// The environment variable that sets CliOptions::progress_log_seconds.
inline constexpr const char* kProgressSecondsVariable = "FASTRT_PROGRESS_SECONDS";

// The most --threads may ask for.
inline constexpr int kMaxThreadsOption = 4096;

struct CliOptions {
    std::string scene_path;  // this frame's scene; empty: the bundled default scene
    // A movie (app/movie_plan.h): the scenes on the command line (one: scene_path too), or a
    // list file of them; the frames chosen; whether existing frames are rendered again; whether
    // a bad frame is skipped rather than ending the job.
    std::vector<std::string> scene_paths;
    std::string frames_list;
    std::string frame_range;
    bool overwrite = false;
    bool keep_going = false;
    // Not from the command line: set for each frame of a movie by its frame loop.
    MovieProgress movie_progress;
    std::string output;          // PNG; empty: <scene stem>.png in the current folder
    std::string exr_path;        // linear float image, optional
    std::string stats_path;      // JSON run report, optional
    std::string heatmap_path;    // refined pixels in red (the paper's Figure 1), optional
    std::string reference_path;  // .exr (compared linear) or .png (compared as 8-bit sRGB)
    int width = 0;               // 0: the scene's
    int height = 0;
    int threads = 0;    // 0: every core this process may run on
    int tile_rows = 0;  // 0: the default tile geometry (master/tile_scheduler.h)
    int tile_cols = 0;  // 0: full-width bands (when --tile-rows is given)
    bool verbose = false;
    bool lenient = false;  // Tachyon scenes: skip unsupported keywords with a warning
    bool quiet = false;

    // Resumable rendering (invariant 6, docs/architecture.md).
    std::string checkpoint_path;       // append each finished tile here
    bool resume = false;               // render only the tiles the checkpoint lacks
    bool hard_shadows = false;         // --hard-shadows: area lights act as points
    bool soft_shadows = false;         // --soft-shadows: area lights sampled (a .dat's are not)
    double preview_every_seconds = 0;  // rewrite <output>.preview.png this often (0: never)
    // Least seconds between plain progress lines where stderr is not a terminal; from the
    // environment (kProgressSecondsVariable), as it is a matter of the log, not the render.
    double progress_log_seconds = 10.0;

    // Sampling overrides; unset means "as the scene says". --sampling first, then each
    // setting given by its flag (render_settings.h), in the order of the field list.
    std::string sampling;  // "naive" | "adaptive"
    int quality = -1;      // --quality: an index of kQualityPresets; -1 = none given
    RenderSettings setting_values;
    std::vector<std::string> settings_given;  // the keys of the settings given on the line
};

void add_cli_options(CLI::App& app, CliOptions& options);

// Parses argv into the options bound to `app`. Returns the exit code when the program ends
// here: 0 after --help, kExitBadInput after a parse error. Only a `speaking` process prints
// (the help, or "<program>: <error>"): fastrt-mpi's ranks all parse the same argv and fail
// alike, and rank 0 speaks for them.
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const char* program,
                                      bool speaking = true);

// The scene's settings with the command line's overrides applied, in that order:
// --sampling and --quality first, then the individual switches.
RenderSettings effective_settings(const RenderSettings& scene_settings, const CliOptions& options);

// Applies --width/--height to the scene (the loader's size limits apply to the result).
// Throws std::invalid_argument with a one-line message when out of range.
void apply_image_size(Scene& scene, const CliOptions& options);

// Output PNG path: --output, else the scene file's stem (or "default") + ".png".
std::string output_png_path(const CliOptions& options);

// Where previews go: the output PNG's name with ".preview.png" for ".png".
std::string preview_png_path(const CliOptions& options);

}  // namespace fastrt
