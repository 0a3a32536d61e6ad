#include "app/distributed_render.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/console_report.h"
#include "app/local_render.h"
#include "app/render_job.h"
#include "app/run_report.h"
#include "app/stop_signals.h"
#include "app/thread_policy.h"
#include "common/base/build_info.h"
#include "common/base/message_text.h"
#include "common/base/stop_request.h"
#include "common/codec/scene_codec.h"
#include "common/render/render_context.h"
#include "mpi/chunk_plan.h"
#include "mpi/master_loop.h"
#include "mpi/rank_check.h"
#include "mpi/tile_message.h"
#include "mpi/worker_loop.h"
#include "worker/tile_renderer.h"

namespace fastrt {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool interrupted() {
    return stop_signal() != 0;
}

double cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec) +
           double(u.ru_stime.tv_sec) + 1e-6 * double(u.ru_stime.tv_usec);
}

std::string host_name() {
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    return host;
}

// Before any rendering: a tile whose result could not travel in one message would end the job
// at its first send.
void refuse_oversized_tiles(const std::vector<Tile>& tiles) {
    for (const Tile& t : tiles) {
        if (mpi::tile_message_bytes(t) > mpi::kMaxTileMessageBytes) {
            throw std::invalid_argument(
                "tiles of " + std::to_string(t.width) + "x" + std::to_string(t.height) +
                " pixels are too large to send between ranks; use a smaller --tile-rows");
        }
    }
}

// Rank 0's render, from the broadcast on: alone with threads, or as the master of the workers.
// The images go to `outputs` as soon as the frame is complete (with workers: while they still
// report), under their temporary names; a failure to write them is kept in `output_error`, so
// that the workers are still served to their end.
MasterOutcome render_frame(const CliOptions& opt, const PreparedRender& job, FrameJob& frame,
                           int ranks, int threads, double& frame_cpu_seconds,
                           StagedOutputs& outputs, std::exception_ptr& output_error) {
    auto stage = [&] {
        try {
            stage_images(opt, job, frame.film(), outputs);
        } catch (const std::exception&) {
            output_error = std::current_exception();
        }
    };
    MasterOutcome outcome;
    const double cpu_at_frame_start = cpu_seconds();
    if (ranks == 1) {
        const RenderContext context(job.scene, job.scene.settings);
        TileRenderer renderer(context, threads);
        const auto t0 = Clock::now();
        outcome.complete = render_locally(frame, renderer, interrupted);
        outcome.frame_seconds = seconds_since(t0);
        frame.finish_progress();
        if (outcome.complete) stage();
        return outcome;
    }
    return run_master_loop(ranks - 1, frame, SchedulerOptions{}, interrupted, [&](double) {
        frame_cpu_seconds = cpu_seconds() - cpu_at_frame_start;
        stage();
    });
}

int run_master(const CliOptions& opt, const mpi::RankInfo& info, int threads,
               const std::vector<protocol::HelloMsg>& hellos, Clock::time_point t_start) {
    protocol::StartMsg start;
    std::vector<std::uint8_t> scene_bytes;
    PreparedRender job;
    std::unique_ptr<FrameJob> frame;
    try {
        refuse_mismatched_ranks(hellos, build_id());
        const std::string warning = pinned_ranks_warning(hellos);
        if (!warning.empty() && !opt.quiet)
            std::fprintf(stderr, "%s: %s\n", kMpiProgram, one_line(warning).c_str());
        job = prepare_render(opt);
        const std::uint64_t fingerprint =
            render_fingerprint(job.scene, job.scene.settings, build_id());
        const int workers = info.size - 1;
        // Always with a film, never a StreamedPng: the workers' tiles arrive in any order, so
        // rows could not be encoded as they come without holding most of the image anyway.
        frame = std::make_unique<FrameJob>(
            job.scene.width, job.scene.height, fingerprint, std::string(build_id()),
            frame_job_options(
                opt, default_tile_shape(job.scene.width, job.scene.height, std::max(1, workers))));
        if (workers > 0) refuse_oversized_tiles(frame->todo());
        scene_bytes = encode_scene(job.scene);
        start = mpi::start_message(scene_bytes.size());
    } catch (const std::exception& e) {
        start.status = report_error(kMpiProgram, e);
    }
    mpi::send_start(start, scene_bytes);
    if (start.status != protocol::kStartOk) return start.status;
    if (opt.verbose && !opt.quiet) print_distributed_plan(kMpiProgram, job, *frame, info.size);
    const double setup_seconds = seconds_since(t_start);

    double frame_cpu_seconds = 0.0;
    StagedOutputs outputs;
    std::exception_ptr output_error;
    MasterOutcome outcome;
    try {
        outcome = render_frame(opt, job, *frame, info.size, threads, frame_cpu_seconds, outputs,
                               output_error);
    } catch (const StopRequested&) {
        outcome.complete = false;  // stopped while building the BVH, before the first tile
    }
    if (!outcome.complete) {
        frame->flush_for_interruption();
        print_interrupted(kMpiProgram, opt, *frame);
        std::fflush(stderr);
        if (info.size > 1) mpi::abort_job(kExitInterrupted);
        return kExitInterrupted;
    }
    std::optional<ImageError> error;
    if (!opt.reference_path.empty()) error = reference_error(job, frame->film().image());
    // Every worker has reported: an output error is rank 0's alone to report, as fastrt does.
    try {
        if (output_error) std::rethrow_exception(output_error);
        if (!opt.stats_path.empty()) {
            const int report_threads =
                info.size == 1 ? threads : static_cast<int>(hellos.back().threads);
            nlohmann::ordered_json j =
                stats_json(opt, job, *frame, report_threads, setup_seconds, outcome.frame_seconds,
                           seconds_since(t_start), error);
            ClusterReport cluster;
            cluster.ranks = info.size;
            cluster.setup_seconds = setup_seconds;
            cluster.master_cpu_seconds = cpu_seconds();
            cluster.master_cpu_seconds_during_frame = frame_cpu_seconds;
            cluster.tiles = frame->done_tiles() + frame->resumed_tiles();
            cluster.tiles_resumed = frame->resumed_tiles();
            cluster.hellos = hellos;
            cluster.workers = outcome.workers;
            cluster.duplicates_issued = outcome.duplicates_issued;
            cluster.duplicates_wasted = outcome.duplicates_wasted;
            cluster.scene_bytes = start.scene_bytes;
            cluster.broadcast_chunks = mpi::ChunkPlan(start.scene_bytes, start.chunk_bytes).count();
            add_cluster_report(j, cluster);
            outputs.add_file(opt.stats_path, j.dump(2) + "\n");
        }
        outputs.commit();
    } catch (const std::exception& e) {
        return report_error(kMpiProgram, e);
    }
    if (!opt.quiet) {
        print_distributed_summary(kMpiProgram, job, *frame, outcome.frame_seconds);
        if (error) {
            print_reference_error(kMpiProgram, opt, job, *error, outcome.frame_seconds,
                                  frame->rays().total());
        }
    }
    return kExitOk;
}

int run_worker(const mpi::RankInfo& info, int threads) {
    std::vector<std::uint8_t> bytes;
    const protocol::StartMsg start = mpi::receive_start(bytes);
    if (start.status != protocol::kStartOk) return start.status;
    try {
        Scene scene = decode_scene(bytes);
        std::vector<std::uint8_t>().swap(bytes);  // the scene is held once, by the context
        const RenderSettings settings = scene.settings;
        const RenderContext context(std::move(scene), settings);
        TileRenderer renderer(context, threads);
        run_worker_loop(renderer, interrupted);
    } catch (const StopRequested&) {
        // Stopped while decoding, building the BVH or inside a tile: the tile is simply not
        // sent, and the master (which got the signal too) ends the job as below.
    }
    if (interrupted()) {
        // The master flushes its checkpoint and ends the job with MPI_Abort; wait for that
        // rather than race it, but never forever.
        for (int i = 0; i < 600; ++i) usleep(100'000);
        std::fprintf(stderr, "%s: rank %d: stopped by %s\n", kMpiProgram, info.rank,
                     signal_name(stop_signal()));
        std::_Exit(kExitInterrupted);
    }
    return kExitOk;
}

}  // namespace

int run_rank(const CliOptions& opt, const mpi::RankInfo& info, Clock::time_point t_start) {
    install_stop_signal_handlers();
    const int threads =
        threads_per_rank(opt.threads, info.node_workers, current_thread_environment());
    const protocol::HelloMsg hello =
        make_hello(threads, affinity_cpu_count(), info.node_workers, build_id(), host_name());
    const std::vector<protocol::HelloMsg> hellos = mpi::gather_hellos(hello);
    return info.rank == protocol::kMasterRank ? run_master(opt, info, threads, hellos, t_start)
                                              : run_worker(info, threads);
}

}  // namespace fastrt
