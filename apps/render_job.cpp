#include "render_job.h"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/checkpoint.h"
#include "common/image_io.h"
#include "common/scene_codec.h"
#include "common/scene_loader.h"

namespace fastrt {
namespace {

void require_extension(const std::string& path, const char* ext) {
    std::string got = std::filesystem::path(path).extension().string();
    for (char& c : got) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (got != ext) throw ImageIoError(path + ": unsupported output format (expected " + ext + ")");
}

}  // namespace

PreparedRender prepare_render(const CliOptions& opt) {
    if (opt.resume && opt.checkpoint_path.empty()) {
        throw std::invalid_argument("--resume needs --checkpoint FILE");
    }
    PreparedRender job;
    job.scene = opt.scene_path.empty() ? load_default_scene() : load_scene_file(opt.scene_path);
    apply_image_size(job.scene, opt);
    job.scene.settings = effective_settings(job.scene.settings, opt);
    job.scene_name = opt.scene_path.empty() ? "(default scene)" : opt.scene_path;

    // Refuse unwritable outputs before spending time on the render.
    job.png_path = output_png_path(opt);
    require_extension(job.png_path, ".png");
    if (!opt.heatmap_path.empty()) require_extension(opt.heatmap_path, ".png");
    if (!opt.exr_path.empty()) require_extension(opt.exr_path, ".exr");
    check_output_writable(job.png_path);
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

void write_images(const CliOptions& opt, const PreparedRender& job, const Film& film) {
    write_png(film.image(), job.png_path);
    if (!opt.exr_path.empty()) write_exr(film.image(), opt.exr_path);
    if (!opt.heatmap_path.empty()) write_png(film.refinement_heatmap(), opt.heatmap_path);
}

nlohmann::ordered_json tile_timings_json(const FrameJob& frame) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const FrameJob::TileTiming& t : frame.timings()) {
        list.push_back({t.tile.x0, t.tile.y0, t.tile.width, t.tile.height, t.seconds});
    }
    return list;
}

void write_text_file(const std::string& path, const std::string& text) {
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
