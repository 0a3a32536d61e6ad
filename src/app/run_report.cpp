#include "app/run_report.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "app/worker_timeline.h"

namespace fastrt {

nlohmann::ordered_json to_json(const RunReport& r) {
    nlohmann::ordered_json j;
    j["scene"] = r.scene;
    j["width"] = r.width;
    j["height"] = r.height;
    j["threads"] = r.threads;
    j["tile_rows"] = r.tile_rows;
    j["tile_cols"] = r.tile_cols;
    j["load_seconds"] = r.load_seconds;
    j["render_seconds"] = r.render_seconds;
    j["wall_seconds"] = r.wall_seconds;
    nlohmann::ordered_json settings;
    for_each_setting([&](const auto& f) { settings[f.key] = r.settings.*f.member; });
    j["settings"] = settings;
    j["rays"] = {{"camera", r.rays.camera},         {"corner", r.rays.corner},
                 {"refinement", r.rays.refinement}, {"shadow", r.rays.shadow},
                 {"secondary", r.rays.secondary},   {"ambient_occlusion", r.rays.ambient_occlusion},
                 {"total", r.rays.total()}};
    j["shading_points"] = r.rays.shading_points;
    j["refined_pixels"] = r.rays.refined_pixels;
    j["rays_per_second"] = r.render_seconds > 0.0 ? double(r.rays.total()) / r.render_seconds : 0.0;
    return j;
}

nlohmann::ordered_json reference_error_json(const CliOptions& opt, const PreparedRender& job,
                                            const ImageError& e) {
    nlohmann::ordered_json j;
    j["reference"] = opt.reference_path;
    j["space"] = job.reference_srgb8 ? "srgb8" : "linear";
    // The two spaces differ by a factor of about 255 and a curve: a bare number would mislead.
    j["rmse_units"] = job.reference_srgb8 ? "8-bit sRGB codes (0 to 255)" : "linear radiance";
    j["rmse"] = e.rmse;
    j["relative_mse"] = e.relative_mse;
    if (std::isfinite(e.psnr_db)) {
        j["psnr_db"] = e.psnr_db;
    } else {
        j["psnr_db"] = nullptr;  // identical images
    }
    return j;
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

void add_cluster_report(nlohmann::ordered_json& j, const ClusterReport& r) {
    nlohmann::ordered_json workers = nlohmann::ordered_json::array();
    double max_busy = 0.0, sum_busy = 0.0;
    for (std::size_t w = 0; w < r.workers.size(); ++w) {
        const protocol::WorkerStatsMsg& s = r.workers[w];
        const protocol::HelloMsg& hello = r.hellos.at(w + 1);
        // Steady clocks agree only on one host: elsewhere the offset would mean nothing.
        const bool beside_master =
            std::strncmp(hello.host, r.hellos.at(0).host, sizeof hello.host) == 0;
        nlohmann::ordered_json offset = nullptr;
        if (beside_master && s.start_clock_ns != 0) {
            offset = 1e-9 * double(s.start_clock_ns - r.master_start_clock_ns);
        }
        workers.push_back({{"rank", w + 1},
                           {"host", hello.host},
                           {"threads", hello.threads},
                           {"tiles", s.tiles},
                           {"busy_seconds", s.busy_seconds},
                           {"idle_seconds", s.idle_seconds},
                           {"bytes_sent", s.bytes_sent},
                           {"rays", s.rays.total()},
                           {"start_after_master_seconds", offset},
                           {"timeline", timeline_json(worker_timeline(s))}});
        max_busy = std::max(max_busy, s.busy_seconds);
        sum_busy += s.busy_seconds;
    }
    const double mean_busy = r.workers.empty() ? 0.0 : sum_busy / r.workers.size();
    // An ordered_json keeps the order of update's argument: the keys' order is the report's.
    j.update(nlohmann::ordered_json{
        {"ranks", r.ranks},
        {"setup_seconds", r.setup_seconds},
        {"master_cpu_seconds", r.master_cpu_seconds},
        {"master_cpu_seconds_during_frame", r.master_cpu_seconds_during_frame},
        {"master_png_cpu_seconds", r.master_png_cpu_seconds},
        {"tiles", r.tiles},
        {"tiles_resumed", r.tiles_resumed},
        {"workers", workers},
        {"load_imbalance", mean_busy > 0.0 ? max_busy / mean_busy : 1.0},
        {"duplicates_issued", r.duplicates_issued},
        {"duplicates_wasted", r.duplicates_wasted},
        {"scene_bytes", r.scene_bytes},
        {"broadcast_chunks", r.broadcast_chunks},
        {"timeline", timeline_json(r.timeline)}});
}

}  // namespace fastrt
