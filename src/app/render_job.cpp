#include "app/render_job.h"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/stop_signals.h"
#include "common/codec/checkpoint.h"
#include "common/codec/scene_codec.h"
#include "common/image/image_io.h"
#include "common/scene/scene_loader.h"

namespace fastrt {
namespace {

void require_extension(const std::string& path, const char* ext) {
    if (lower_extension(path) != ext) {
        throw FileError(path + ": unsupported output format (expected " + ext + ")");
    }
}

}  // namespace

PreparedRender prepare_render(const CliOptions& opt) {
    if (opt.resume && opt.checkpoint_path.empty()) {
        throw std::invalid_argument("--resume needs --checkpoint FILE");
    }
    PreparedRender job;
    SceneLoadOptions load_options;
    load_options.lenient = opt.lenient;
    if (!opt.quiet) {
        load_options.warn = [](const std::string& message) {
            std::fprintf(stderr, "%s\n", message.c_str());
        };
    }
    job.scene = opt.scene_path.empty() ? load_default_scene()
                                       : load_scene_file(opt.scene_path, load_options);
    apply_image_size(job.scene, opt);
    job.scene.settings = effective_settings(job.scene.settings, opt);
    job.scene_name = opt.scene_path.empty() ? "(default scene)" : opt.scene_path;

    // Refuse unwritable outputs before spending time on the render.
    job.png_path = output_png_path(opt);
    require_extension(job.png_path, ".png");
    if (!opt.heatmap_path.empty()) require_extension(opt.heatmap_path, ".png");
    if (!opt.exr_path.empty()) require_extension(opt.exr_path, ".exr");
    check_output_writable(job.png_path);
    if (!opt.reference_path.empty()) {
        job.reference = read_image(opt.reference_path);
        job.reference_srgb8 = lower_extension(opt.reference_path) == ".png";
        if (job.reference.width != job.scene.width || job.reference.height != job.scene.height) {
            throw ImageIoError(
                opt.reference_path + ": reference is " + std::to_string(job.reference.width) + "x" +
                std::to_string(job.reference.height) + ", the render is " +
                std::to_string(job.scene.width) + "x" + std::to_string(job.scene.height));
        }
    }
    for (const std::string* p :
         {&opt.exr_path, &opt.stats_path, &opt.heatmap_path, &opt.checkpoint_path}) {
        if (!p->empty()) check_output_writable(*p);
    }
    return job;
}

FrameJobOptions frame_job_options(const CliOptions& opt, const TileShape& default_shape) {
    FrameJobOptions f;
    if (opt.tile_rows > 0 || opt.tile_cols > 0) {
        f.tile_rows = opt.tile_rows > 0 ? opt.tile_rows : default_shape.rows;
        f.tile_cols = opt.tile_cols;
    } else {
        f.tile_rows = default_shape.rows;
        f.tile_cols = default_shape.cols;
    }
    f.checkpoint_path = opt.checkpoint_path;
    f.resume = opt.resume;
    f.preview_path = preview_png_path(opt);
    f.preview_every_seconds = opt.preview_every_seconds;
    f.progress = !opt.quiet;
    return f;
}

ImageError reference_error(const PreparedRender& job, const Image& rendered) {
    return job.reference_srgb8 ? compare_srgb8(rendered, job.reference)
                               : compare_linear(rendered, job.reference);
}

nlohmann::ordered_json reference_error_json(const CliOptions& opt, const PreparedRender& job,
                                            const ImageError& e) {
    nlohmann::ordered_json j;
    j["reference"] = opt.reference_path;
    j["space"] = job.reference_srgb8 ? "srgb8" : "linear";
    j["rmse"] = e.rmse;
    j["relative_mse"] = e.relative_mse;
    if (std::isfinite(e.psnr_db)) {
        j["psnr_db"] = e.psnr_db;
    } else {
        j["psnr_db"] = nullptr;  // identical images
    }
    return j;
}

void print_reference_error(const char* program, const CliOptions& opt, const PreparedRender& job,
                           const ImageError& e, double seconds, std::uint64_t rays) {
    std::fprintf(stderr,
                 "%s: against %s (%s): RMSE %.6g, relative MSE %.6g, PSNR %.2f dB; %.3f s, %llu "
                 "rays\n",
                 program, opt.reference_path.c_str(), job.reference_srgb8 ? "8-bit sRGB" : "linear",
                 e.rmse, e.relative_mse, e.psnr_db, seconds, static_cast<unsigned long long>(rays));
}

void write_images(const CliOptions& opt, const PreparedRender& job, const Film& film) {
    write_png(film.image(), job.png_path);
    if (!opt.exr_path.empty()) write_exr(film.image(), opt.exr_path);
    if (!opt.heatmap_path.empty()) write_png(film.refinement_heatmap(), opt.heatmap_path);
}

bool can_stream_png(const CliOptions& opt) {
    return opt.exr_path.empty() && opt.reference_path.empty() && opt.heatmap_path.empty() &&
           opt.preview_every_seconds <= 0.0 && opt.checkpoint_path.empty() && !opt.resume;
}

StreamedPng::StreamedPng(const std::string& path, int width, int height)
    : writer_(path, width, height),
      rows_(width, height, [this](const Vec3* row) { writer_.write_row(row); }) {}

void StreamedPng::finish_as_preview(const std::string& preview_path) {
    try {
        rows_.flush_partial();
        writer_.finish_as(preview_path);
    } catch (const ImageIoError& e) {
        std::fprintf(stderr, "\nfastrt: warning: %s\n", e.what());
        writer_.abandon();
    }
}

nlohmann::ordered_json stats_json(const CliOptions& opt, const PreparedRender& job,
                                  const FrameJob& frame, int threads, double load_seconds,
                                  double render_seconds, double wall_seconds,
                                  const std::optional<ImageError>& error) {
    RunReport report;
    report.scene = job.scene_name;
    report.width = job.scene.width;
    report.height = job.scene.height;
    report.threads = threads;
    report.tile_rows = frame.options().tile_rows;
    report.tile_cols = frame.options().tile_cols;
    report.load_seconds = load_seconds;
    report.render_seconds = render_seconds;
    report.wall_seconds = wall_seconds;
    report.settings = job.scene.settings;
    report.rays = frame.rays();
    nlohmann::ordered_json j = to_json(report);
    if (error) j["error"] = reference_error_json(opt, job, *error);
    j["tile_seconds"] = tile_timings_json(frame);
    return j;
}

nlohmann::ordered_json tile_timings_json(const FrameJob& frame) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const FrameJob::TileTiming& t : frame.timings()) {
        list.push_back({t.tile.x0, t.tile.y0, t.tile.width, t.tile.height, t.seconds});
    }
    return list;
}

void write_text_file(const std::string& path, const std::string& text) {
    write_file_atomically(path, text);
}

void print_interrupted(const char* program, const CliOptions& opt, const FrameJob& frame) {
    const std::string how =
        opt.checkpoint_path.empty()
            ? "nothing is kept (use --checkpoint FILE to make renders resumable)"
            : "resume with the same command plus --resume (checkpoint " + opt.checkpoint_path + ")";
    std::fprintf(stderr, "%s: stopped by %s after %zu of %zu tiles; preview in %s; %s\n", program,
                 signal_name(stop_signal()), frame.done_tiles() + frame.resumed_tiles(),
                 frame.todo().size() + frame.resumed_tiles(), frame.options().preview_path.c_str(),
                 how.c_str());
}

int report_error(const char* program, const std::exception& e) {
    // Input errors already name their file and place; others get the program's name.
    if (dynamic_cast<const SceneError*>(&e) || dynamic_cast<const ImageIoError*>(&e) ||
        dynamic_cast<const CheckpointError*>(&e)) {
        std::fprintf(stderr, "%s\n", e.what());
        return kExitBadInput;
    }
    if (dynamic_cast<const std::invalid_argument*>(&e)) {
        std::fprintf(stderr, "%s: %s\n", program, e.what());
        return kExitBadInput;
    }
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
    return kExitFailure;
}

}  // namespace fastrt
