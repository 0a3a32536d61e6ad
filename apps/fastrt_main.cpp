// fastrt: render a scene on this machine's cores (no MPI).
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "cli_options.h"
#include "common/film.h"
#include "common/image_io.h"
#include "common/render_context.h"
#include "common/scene_loader.h"
#include "progress_bar.h"
#include "run_report.h"
#include "worker/tile_renderer.h"

namespace fastrt {
namespace {

// Exit codes: 0 success, 1 internal failure, 2 bad input (scene, options, output paths).
constexpr int kExitBadInput = 2;
constexpr int kExitFailure = 1;

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void write_text_atomically(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp-" + std::to_string(getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out << text;
        if (!out.flush()) {
            std::remove(tmp.c_str());
            throw ImageIoError(path + ": cannot write");
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw ImageIoError(path + ": cannot write");
    }
}

void require_extension(const std::string& path, const char* ext) {
    std::string got = std::filesystem::path(path).extension().string();
    for (char& c : got) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (got != ext) throw ImageIoError(path + ": unsupported output format (expected " + ext + ")");
}

int run(const CliOptions& opt) {
    const auto t_start = std::chrono::steady_clock::now();
    Scene scene = opt.scene_path.empty() ? load_default_scene() : load_scene_file(opt.scene_path);
    apply_image_size(scene, opt);
    const RenderSettings settings = effective_settings(scene.settings, opt);

    // Refuse unwritable outputs before spending time on the render.
    const std::string png_path = output_png_path(opt);
    require_extension(png_path, ".png");
    if (!opt.heatmap_path.empty()) require_extension(opt.heatmap_path, ".png");
    if (!opt.exr_path.empty()) require_extension(opt.exr_path, ".exr");
    check_output_writable(png_path);
    for (const std::string* p : {&opt.exr_path, &opt.stats_path, &opt.heatmap_path}) {
        if (!p->empty()) check_output_writable(*p);
    }

    const int threads = resolve_thread_count(opt);
    const int width = scene.width;
    const int height = scene.height;
    const std::string scene_name = opt.scene_path.empty() ? "(default scene)" : opt.scene_path;
    const RenderContext context(std::move(scene), settings);
    const double load_seconds = seconds_since(t_start);
    if (opt.verbose && !opt.quiet) {
        std::fprintf(stderr, "fastrt: %s, %dx%d, %d thread(s)\n%s\n", scene_name.c_str(), width,
                     height, threads, context.plan().describe().c_str());
        std::fprintf(stderr,
                     "settings: aa %s (%d spp, threshold %g), shadows %s (%d samples), "
                     "max depth %d, seed %llu\n",
                     settings.adaptive_aa ? "adaptive" : "jittered", settings.aa_samples,
                     settings.aa_threshold, settings.adaptive_shadows ? "adaptive" : "sampled",
                     settings.shadow_samples, settings.max_depth,
                     static_cast<unsigned long long>(settings.seed));
    }

    const auto t_render = std::chrono::steady_clock::now();
    TileRenderer renderer(context, threads);
    Film film(width, height);
    RayStats stats;
    {
        ProgressBar bar(static_cast<std::uint64_t>(width) * height, !opt.quiet);
        const int rows = opt.tile_rows > 0 ? opt.tile_rows : height;
        for (const Tile& tile : make_row_tiles(width, height, rows)) {
            const TileResult result =
                renderer.render(tile, [&](std::uint64_t n) { bar.advance(n); });
            stats += result.stats;
            film.add_tile(result);
        }
    }
    const double render_seconds = seconds_since(t_render);

    write_png(film.image(), png_path);
    if (!opt.exr_path.empty()) write_exr(film.image(), opt.exr_path);
    if (!opt.heatmap_path.empty()) write_png(film.refinement_heatmap(), opt.heatmap_path);

    RunReport report;
    report.scene = scene_name;
    report.width = width;
    report.height = height;
    report.threads = threads;
    report.tile_rows = opt.tile_rows > 0 ? opt.tile_rows : height;
    report.load_seconds = load_seconds;
    report.render_seconds = render_seconds;
    report.settings = settings;
    report.rays = stats;
    report.wall_seconds = seconds_since(t_start);
    if (!opt.stats_path.empty()) write_text_atomically(opt.stats_path, to_json(report).dump(2) + "\n");

    if (!opt.quiet) {
        std::fprintf(stderr,
                     "fastrt: wrote %s (%dx%d) in %.2f s render, %.2f s total; %llu rays "
                     "(%.2f M rays/s), %llu refined pixels\n",
                     png_path.c_str(), width, height, render_seconds, report.wall_seconds,
                     static_cast<unsigned long long>(stats.total()),
                     render_seconds > 0.0 ? double(stats.total()) / render_seconds * 1e-6 : 0.0,
                     static_cast<unsigned long long>(stats.refined_pixels));
    }
    return 0;
}

}  // namespace
}  // namespace fastrt

int main(int argc, char** argv) {
    using namespace fastrt;
    CLI::App app("fastrt: a fast adaptive ray tracer (threads on one machine)", "fastrt");
    CliOptions options;
    add_cli_options(app, options);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "fastrt: %s\n", e.what());
        return kExitBadInput;
    }
    try {
        return run(options);
    } catch (const SceneError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return kExitBadInput;
    } catch (const ImageIoError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return kExitBadInput;
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "fastrt: %s\n", e.what());
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fastrt: internal error: %s\n", e.what());
        return kExitFailure;
    }
}
