#include "app/render_job.h"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/output_paths.h"
#include "common/base/input_limits.h"
#include "common/base/message_text.h"
#include "common/codec/scene_codec.h"
#include "common/image/image_io.h"
#include "common/scene/scene_loader.h"

namespace fastrt {
namespace {

void require_extension(const std::string& path, const char* ext) {
    if (lower_extension(path) != ext) {
        throw FileError(printable(path, kMaxQuotedPathChars) +
                        ": unsupported output format (expected " + ext + ")");
    }
}

// The reference's size comes from its header, so that a file claiming a huge image is refused
// for not matching the render before a pixel of it is allocated.
Image read_reference(const std::string& path, const Scene& scene) {
    const std::string shown = printable(path, kMaxQuotedPathChars);
    if (const auto excess = file_size_excess(path, kMaxReferenceBytes, "a reference image")) {
        throw ImageIoError(shown + ": " + *excess);
    }
    const ImageSize claimed = read_image_size(path);
    if (claimed.width != scene.width || claimed.height != scene.height) {
        throw ImageIoError(shown + ": reference is " + std::to_string(claimed.width) + "x" +
                           std::to_string(claimed.height) + ", the render is " +
                           std::to_string(scene.width) + "x" + std::to_string(scene.height));
    }
    return read_image(path);
}

}  // namespace

Scene PreparedRender::take_scene() {
    Scene taken = std::move(scene);
    scene = Scene{};
    scene.width = taken.width;
    scene.height = taken.height;
    scene.settings = taken.settings;
    return taken;
}

PreparedRender prepare_render(const CliOptions& opt) {
    if (opt.resume && opt.checkpoint_path.empty()) {
        throw std::invalid_argument("--resume needs --checkpoint FILE");
    }
    PreparedRender job;
    std::vector<std::string> scene_files;
    SceneLoadOptions load_options;
    load_options.lenient = opt.lenient;
    load_options.files_read = &scene_files;
    if (!opt.quiet) {
        load_options.warn = [](const std::string& message) {
            std::fprintf(stderr, "%s\n", one_line(message).c_str());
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
    // Before the first probe file: check_output_writable creates and removes files too.
    check_distinct_paths(opt, scene_files);
    check_output_writable(job.png_path);
    if (!opt.reference_path.empty()) {
        job.reference = read_reference(opt.reference_path, job.scene);
        job.reference_srgb8 = lower_extension(opt.reference_path) == ".png";
    }
    for (const std::string* p :
         {&opt.exr_path, &opt.stats_path, &opt.heatmap_path, &opt.checkpoint_path}) {
        if (!p->empty()) check_output_writable(*p);
    }
    // Periodic previews are asked for: one that could never be written (an output name so long
    // that "<stem>.preview.png" passes NAME_MAX) is an error now, not a warning every period.
    if (opt.preview_every_seconds > 0) check_output_writable(preview_png_path(opt));
    return job;
}

FrameJobOptions frame_job_options(const CliOptions& opt, const TileShape& default_shape,
                                  const char* program) {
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
    f.progress_program = program;
    f.progress_log_seconds = opt.progress_log_seconds;
    f.movie = opt.movie_progress;
    return f;
}

ImageError reference_error(const PreparedRender& job, const Image& rendered) {
    return job.reference_srgb8 ? compare_srgb8(rendered, job.reference)
                               : compare_linear(rendered, job.reference);
}

void stage_images(const CliOptions& opt, const PreparedRender& job, const Film& film,
                  StagedOutputs& outputs) {
    stage_png(film.image(), job.png_path, outputs);
    if (!opt.exr_path.empty()) stage_exr(film.image(), opt.exr_path, outputs);
    if (!opt.heatmap_path.empty()) stage_png(film.refinement_heatmap(), opt.heatmap_path, outputs);
}

bool can_stream_png(const CliOptions& opt) {
    return opt.exr_path.empty() && opt.reference_path.empty() && opt.heatmap_path.empty() &&
           opt.preview_every_seconds <= 0.0 && opt.checkpoint_path.empty() && !opt.resume;
}

StreamedPng::StreamedPng(const std::string& path, int width, int height)
    : writer_(path, width, height),
      rows_(width, height, [this](const Vec3* row) { writer_.write_row(row); }),
      pieces_(width, height, [this](const PngPiece& row, const std::uint8_t* bytes) {
          writer_.write_piece(row, bytes);
      }) {}

void StreamedPng::add_tile(const TileResult& result) {
    const bool encoded = !result.png_pieces.empty();
    const bool other_kind_seen = encoded ? rows_.rows_done() > 0 || rows_.rows_held() > 0
                                         : pieces_.rows_done() > 0 || pieces_.tiles_held() > 0;
    if (other_kind_seen) {
        throw std::logic_error("StreamedPng: encoded and plain tiles in one frame");
    }
    if (encoded) {
        pieces_.add_tile(result);
    } else {
        rows_.add_tile(result);
    }
}

void StreamedPng::finish_as_preview(const std::string& preview_path) {
    try {
        if (pieces_.rows_done() > 0 || pieces_.tiles_held() > 0) {
            const std::vector<Vec3> black(static_cast<std::size_t>(writer_.width()), Vec3(0.0f));
            pieces_.flush_partial([&] { writer_.write_row(black.data()); });
        } else {
            rows_.flush_partial();
        }
        writer_.finish_as(preview_path);
    } catch (const ImageIoError& e) {
        std::fprintf(stderr, "\nfastrt: warning: %s\n", one_line(e.what()).c_str());
        writer_.abandon();
    }
}

}  // namespace fastrt
