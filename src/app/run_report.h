// The machine-readable report of one render (--stats): times, rays by kind, settings, the
// error against --reference, the per-tile seconds, and for fastrt-mpi the ranks' part.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli_options.h"
#include "app/job_timeline.h"
#include "app/render_job.h"
#include "common/image/image_metrics.h"
#include "common/render/scene_plan.h"
#include "common/scene/render_settings.h"
#include "common/tile/ray_stats.h"
#include "master/frame_job.h"
#include "mpi/protocol.h"

namespace fastrt {

struct RunReport {
    std::string scene;
    int width = 0;
    int height = 0;
    int threads = 0;
    int tile_rows = 0;
    int tile_cols = 0;          // 0: full-width bands
    double load_seconds = 0.0;  // parse, validate and build the acceleration structure
    double render_seconds = 0.0;
    double wall_seconds = 0.0;  // whole program up to writing the outputs
    RenderSettings settings;
    RayStats rays;
};

nlohmann::ordered_json to_json(const RunReport& report);

// {"reference", "space", "rmse_units", "rmse", "relative_mse", "psnr_db"} for --stats; psnr_db is
// null when the images are identical (infinite PSNR).
nlohmann::ordered_json reference_error_json(const CliOptions& options, const PreparedRender& job,
                                            const ImageError& error);

// The --stats report both programs write: the RunReport fields, the error against --reference
// (when there is one) and the per-tile render seconds. Callers add their own fields.
nlohmann::ordered_json stats_json(const CliOptions& options, const PreparedRender& job,
                                  const FrameJob& frame, int threads, double load_seconds,
                                  double render_seconds, double wall_seconds,
                                  const std::optional<ImageError>& error);

// The per-tile render seconds of a run, as [[x0, y0, width, height, seconds], ...] (the
// scheduling simulator's measured cost profile: scripts/bench/row_costs_from_stats.py).
nlohmann::ordered_json tile_timings_json(const FrameJob& frame);

// What fastrt-mpi adds to the report.
struct ClusterReport {
    int ranks = 1;
    double setup_seconds = 0.0;  // start to the first tile: load, encode, broadcast
    double master_cpu_seconds = 0.0;
    double master_cpu_seconds_during_frame = 0.0;  // what rank 0 could take from the workers
    double master_png_cpu_seconds = 0.0;  // of which encoding the streamed PNG (0: not streamed)
    std::size_t tiles = 0;                // rendered now and taken from the checkpoint
    std::size_t tiles_resumed = 0;
    std::vector<protocol::HelloMsg> hellos;         // index = rank
    std::vector<protocol::WorkerStatsMsg> workers;  // index w is rank w + 1
    std::size_t duplicates_issued = 0;
    std::size_t duplicates_wasted = 0;
    std::uint64_t scene_bytes = 0;  // the encoded scene that was broadcast
    std::uint64_t broadcast_chunks = 0;
    std::vector<TimelineEvent> timeline;     // rank 0's
    std::int64_t master_start_clock_ns = 0;  // rank 0's start (app/worker_timeline.h)
};

// Appends the ClusterReport's fields to `j`: ranks, setup and master CPU seconds, tiles,
// workers[] (rank, host, threads, tiles, busy and idle seconds, bytes sent, rays, its
// timeline, and on rank 0's host how long after rank 0 it started), the load imbalance (max /
// mean busy seconds: 1.0 is perfect balance), duplicates, the broadcast, rank 0's timeline.
void add_cluster_report(nlohmann::ordered_json& j, const ClusterReport& report);

}  // namespace fastrt
