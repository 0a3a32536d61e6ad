// fastrt-mpi: one image across MPI ranks. Rank 0 is the master (loads the scene, hands out
// scanline tiles, gathers the image, checkpoints); every other rank is a threaded worker.
// With one rank, that rank renders everything with threads, exactly like fastrt.
#include <mpi.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/cli_options.h"
#include "app/local_render.h"
#include "app/render_job.h"
#include "app/run_report.h"
#include "app/stop_signals.h"
#include "common/base/build_info.h"
#include "common/base/hash.h"
#include "common/codec/scene_codec.h"
#include "common/render/render_context.h"
#include "mpi/master_loop.h"
#include "mpi/mpi_util.h"
#include "mpi/protocol.h"
#include "mpi/rank_check.h"
#include "mpi/worker_loop.h"
#include "worker/tile_renderer.h"

namespace fastrt {
namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kProgram = "fastrt-mpi";

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool interrupted() {
    return stop_signal() != 0;
}

struct RankInfo {
    int rank = 0;
    int size = 1;
    int node_workers = 0;  // worker ranks on this rank's node
};

RankInfo query_ranks() {
    RankInfo info;
    FASTRT_MPI_CALL(MPI_Comm_rank(MPI_COMM_WORLD, &info.rank));
    FASTRT_MPI_CALL(MPI_Comm_size(MPI_COMM_WORLD, &info.size));
    MPI_Comm node;
    FASTRT_MPI_CALL(
        MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node));
    int node_size = 1;
    FASTRT_MPI_CALL(MPI_Comm_size(node, &node_size));
    int is_master = info.rank == 0 ? 1 : 0;
    int masters_here = 0;
    FASTRT_MPI_CALL(MPI_Allreduce(&is_master, &masters_here, 1, MPI_INT, MPI_SUM, node));
    FASTRT_MPI_CALL(MPI_Comm_free(&node));
    info.node_workers = node_size - masters_here;
    return info;
}

int positive_env(const char* name) {
    const char* v = std::getenv(name);
    if (v == nullptr) return 0;
    char* end = nullptr;
    const long n = std::strtol(v, &end, 10);
    return (end != v && *end == '\0' && n > 0 && n <= 4096) ? static_cast<int>(n) : 0;
}

// --threads, else SLURM_CPUS_PER_TASK, else OMP_NUM_THREADS, else the node's cores shared
// among the worker ranks on it (rank 0 renders nothing when there are workers), so that ranks
// never oversubscribe a node by default.
int threads_per_rank(const CliOptions& opt, const RankInfo& info) {
    if (opt.threads > 0) return opt.threads;
    if (const int n = positive_env("SLURM_CPUS_PER_TASK")) return n;
    if (const int n = positive_env("OMP_NUM_THREADS")) return n;
    const int cores = std::max(1u, std::thread::hardware_concurrency());
    return std::max(1, cores / std::max(1, info.node_workers));
}

protocol::HelloMsg make_hello(int threads, const RankInfo& info) {
    protocol::HelloMsg h;
    h.threads = static_cast<std::uint32_t>(threads);
    h.affinity_cpus = static_cast<std::uint32_t>(affinity_cpu_count());
    h.node_workers = static_cast<std::uint32_t>(info.node_workers);
    const std::string_view id = build_id();
    h.build_hash = hash_bytes(id.data(), id.size());
    gethostname(h.host, sizeof h.host - 1);
    return h;
}

double cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec) +
           double(u.ru_stime.tv_sec) + 1e-6 * double(u.ru_stime.tv_usec);
}

void print_done(const PreparedRender& job, const FrameJob& frame, double seconds) {
    const RayStats& rays = frame.rays();
    std::fprintf(stderr,
                 "%s: wrote %s (%dx%d) in %.2f s; %llu rays (%.2f M rays/s), %zu tiles "
                 "(%zu from the checkpoint)\n",
                 kProgram, job.png_path.c_str(), job.scene.width, job.scene.height, seconds,
                 static_cast<unsigned long long>(rays.total()),
                 seconds > 0 ? double(rays.total()) / seconds * 1e-6 : 0.0,
                 frame.done_tiles() + frame.resumed_tiles(), frame.resumed_tiles());
}

void add_worker_report(nlohmann::ordered_json& j, const MasterOutcome& outcome,
                       const std::vector<protocol::HelloMsg>& hellos) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    double max_busy = 0.0, sum_busy = 0.0;
    for (std::size_t w = 0; w < outcome.workers.size(); ++w) {
        const protocol::WorkerStatsMsg& s = outcome.workers[w];
        list.push_back({{"rank", w + 1},
                        {"host", hellos[w + 1].host},
                        {"threads", hellos[w + 1].threads},
                        {"tiles", s.tiles},
                        {"busy_seconds", s.busy_seconds},
                        {"idle_seconds", s.idle_seconds},
                        {"bytes_sent", s.bytes_sent},
                        {"rays", s.rays.total()}});
        max_busy = std::max(max_busy, s.busy_seconds);
        sum_busy += s.busy_seconds;
    }
    const double mean_busy = outcome.workers.empty() ? 0.0 : sum_busy / outcome.workers.size();
    j["workers"] = list;
    // max / mean busy time: 1.0 is perfect balance.
    j["load_imbalance"] = mean_busy > 0.0 ? max_busy / mean_busy : 1.0;
    j["duplicates_issued"] = outcome.duplicates_issued;
    j["duplicates_wasted"] = outcome.duplicates_wasted;
}

// Rank 0. Returns the process exit code, or calls MPI_Abort when the job must end at once.
int run_master(const CliOptions& opt, const RankInfo& info, int threads,
               std::vector<protocol::HelloMsg>& hellos, Clock::time_point t_start) {
    protocol::StartMsg start;
    std::vector<std::uint8_t> scene_bytes;
    PreparedRender job;
    std::unique_ptr<FrameJob> frame;
    try {
        refuse_mismatched_ranks(hellos, build_id());
        const std::string warning = pinned_ranks_warning(hellos);
        if (!warning.empty() && !opt.quiet)
            std::fprintf(stderr, "%s: %s\n", kProgram, warning.c_str());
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
        scene_bytes = encode_scene(job.scene);
        start.scene_bytes = scene_bytes.size();
    } catch (const std::exception& e) {
        start.status = report_error(kProgram, e);
    }
    FASTRT_MPI_CALL(MPI_Bcast(&start, sizeof start, MPI_BYTE, 0, MPI_COMM_WORLD));
    if (start.status != protocol::kStartOk) return start.status;
    FASTRT_MPI_CALL(MPI_Bcast(scene_bytes.data(), static_cast<int>(scene_bytes.size()), MPI_BYTE, 0,
                              MPI_COMM_WORLD));
    if (opt.verbose && !opt.quiet) {
        std::fprintf(stderr, "%s: %s, %dx%d, %d rank(s), %zu tiles of %d rows to render%s\n",
                     kProgram, job.scene_name.c_str(), job.scene.width, job.scene.height, info.size,
                     frame->todo().size(), frame->options().tile_rows,
                     frame->resumed_tiles() > 0 ? " (resumed)" : "");
        std::fprintf(stderr, "%s\n",
                     make_scene_plan(job.scene, job.scene.settings).describe().c_str());
    }
    const double setup_seconds = seconds_since(t_start);

    MasterOutcome outcome;
    const double cpu_at_frame_start = cpu_seconds();
    double frame_cpu_seconds = 0.0;
    if (info.size == 1) {
        const RenderContext context(job.scene, job.scene.settings);
        TileRenderer renderer(context, threads);
        const auto t0 = Clock::now();
        outcome.complete = render_locally(*frame, renderer, interrupted);
        outcome.frame_seconds = seconds_since(t0);
        frame->finish_progress();
        if (outcome.complete) write_images(opt, job, frame->film());
    } else {
        outcome = run_master_loop(MPI_COMM_WORLD, info.size - 1, *frame, SchedulerOptions{},
                                  interrupted, [&](double) {
                                      frame_cpu_seconds = cpu_seconds() - cpu_at_frame_start;
                                      write_images(opt, job, frame->film());
                                  });
    }
    if (!outcome.complete) {
        frame->flush_for_interruption();
        print_interrupted(kProgram, opt, *frame);
        std::fflush(stderr);
        if (info.size > 1) MPI_Abort(MPI_COMM_WORLD, kExitInterrupted);
        return kExitInterrupted;
    }
    std::optional<ImageError> error;
    if (!opt.reference_path.empty()) error = reference_error(job, frame->film().image());
    if (!opt.quiet) {
        print_done(job, *frame, outcome.frame_seconds);
        if (error) {
            print_reference_error(kProgram, opt, job, *error, outcome.frame_seconds,
                                  frame->rays().total());
        }
    }
    if (!opt.stats_path.empty()) {
        const int report_threads =
            info.size == 1 ? threads : static_cast<int>(hellos.back().threads);
        nlohmann::ordered_json j = stats_json(opt, job, *frame, report_threads, setup_seconds,
                                              outcome.frame_seconds, seconds_since(t_start), error);
        j["ranks"] = info.size;
        j["setup_seconds"] = setup_seconds;
        // Rank 0's CPU: in all, and while the workers rendered (what it could steal from them).
        j["master_cpu_seconds"] = cpu_seconds();
        j["master_cpu_seconds_during_frame"] = frame_cpu_seconds;
        j["tiles"] = frame->done_tiles() + frame->resumed_tiles();
        j["tiles_resumed"] = frame->resumed_tiles();
        add_worker_report(j, outcome, hellos);
        write_text_file(opt.stats_path, j.dump(2) + "\n");
    }
    return kExitOk;
}

// Every other rank.
int run_worker(const RankInfo& info, int threads) {
    protocol::StartMsg start;
    FASTRT_MPI_CALL(MPI_Bcast(&start, sizeof start, MPI_BYTE, 0, MPI_COMM_WORLD));
    if (start.status != protocol::kStartOk) return start.status;
    std::vector<std::uint8_t> bytes(start.scene_bytes);
    FASTRT_MPI_CALL(
        MPI_Bcast(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, MPI_COMM_WORLD));
    const Scene scene = decode_scene(bytes);
    const RenderContext context(scene, scene.settings);
    TileRenderer renderer(context, threads);
    run_worker_loop(MPI_COMM_WORLD, renderer, interrupted);
    if (interrupted()) {
        // The master flushes its checkpoint and ends the job with MPI_Abort; wait for that
        // rather than race it, but never forever.
        for (int i = 0; i < 600; ++i) usleep(100'000);
        std::fprintf(stderr, "%s: rank %d: stopped by %s\n", kProgram, info.rank,
                     signal_name(stop_signal()));
        std::_Exit(kExitInterrupted);
    }
    return kExitOk;
}

int run(int argc, char** argv, Clock::time_point t_start) {
    RankInfo info = query_ranks();
    CLI::App app("fastrt-mpi: a fast adaptive ray tracer across MPI ranks", kProgram);
    CliOptions opt;
    add_cli_options(app, opt);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return info.rank == 0 ? app.exit(e) : 0;
    } catch (const CLI::ParseError& e) {
        if (info.rank == 0) std::fprintf(stderr, "%s: %s\n", kProgram, e.what());
        return kExitBadInput;  // every rank parsed the same argv and fails alike
    }
    install_stop_signal_handlers();
    const int threads = threads_per_rank(opt, info);
    protocol::HelloMsg hello = make_hello(threads, info);
    std::vector<protocol::HelloMsg> hellos(info.rank == 0 ? info.size : 0);
    FASTRT_MPI_CALL(MPI_Gather(&hello, sizeof hello, MPI_BYTE, hellos.data(), sizeof hello,
                               MPI_BYTE, 0, MPI_COMM_WORLD));
    return info.rank == 0 ? run_master(opt, info, threads, hellos, t_start)
                          : run_worker(info, threads);
}

}  // namespace
}  // namespace fastrt

int main(int argc, char** argv) {
    using namespace fastrt;
    const auto t_start = Clock::now();
    int provided = 0;
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        std::fprintf(stderr, "%s: MPI_Init_thread failed\n", kProgram);
        return kExitFailure;
    }
    // MPI is called from the main thread only; render threads never touch it.
    if (provided < MPI_THREAD_FUNNELED) {
        std::fprintf(stderr, "%s: the MPI library offers no MPI_THREAD_FUNNELED\n", kProgram);
        MPI_Abort(MPI_COMM_WORLD, kExitFailure);
    }
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    int code = kExitOk;
    try {
        code = run(argc, argv, t_start);
    } catch (const std::exception& e) {
        int rank = 0;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        std::fprintf(stderr, "%s: rank %d: %s\n", kProgram, rank, e.what());
        std::fflush(stderr);
        // Another rank may be waiting on this one: end the whole job.
        MPI_Abort(MPI_COMM_WORLD, kExitFailure);
    }
    MPI_Finalize();
    return code;
}
