// fastrt-mpi: one image across MPI ranks. Rank 0 is the master (loads the scene, hands out
// scanline tiles, gathers the image, checkpoints); every other rank is a threaded worker.
// With one rank, that rank renders everything with threads, exactly like fastrt.
#include <chrono>
#include <cstdio>
#include <exception>

#include "app/cli_options.h"
#include "app/distributed_render.h"
#include "app/exit_codes.h"
#include "app/job_timeline.h"
#include "common/base/message_text.h"
#include "mpi/startup.h"

namespace {

int run(int argc, char** argv, fastrt::JobTimeline& timeline, bool& verbose) {
    using namespace fastrt;
    const mpi::RankInfo info = mpi::query_ranks();
    timeline.mark("mpi_init");
    CLI::App app("fastrt-mpi: a fast adaptive ray tracer across MPI ranks", kMpiProgram);
    CliOptions options;
    add_cli_options(app, options);
    // Every rank parses the same argv and fails alike; rank 0 speaks for them.
    if (const std::optional<int> code =
            parse_command_line(app, argc, argv, kMpiProgram, info.rank == 0)) {
        return *code;
    }
    verbose = options.verbose && !options.quiet;
    if (verbose && info.rank == 0) {
        std::fprintf(stderr, "%s: MPI start-up: %s\n", kMpiProgram,
                     mpi::start_up_settings().c_str());
    }
    return run_rank(options, info, timeline);
}

}  // namespace

int main(int argc, char** argv) {
    using namespace fastrt;
    JobTimeline timeline(std::chrono::steady_clock::now());
    if (!mpi::init_funneled(argc, argv, kMpiProgram)) return kExitFailure;
    int code = kExitOk;
    bool verbose = false;
    try {
        code = run(argc, argv, timeline, verbose);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: rank %d: %s\n", kMpiProgram, mpi::world_rank(),
                     fastrt::one_line(e.what()).c_str());
        // Another rank may be waiting on this one: end the whole job.
        mpi::abort_job(kExitFailure);
    }
    const int rank = mpi::world_rank();
    const double finalize_start = timeline.seconds_since_start(std::chrono::steady_clock::now());
    mpi::finalize();
    // After the report, which cannot hold it: how long this rank waited in MPI_Finalize.
    if (verbose) {
        const double end = timeline.seconds_since_start(std::chrono::steady_clock::now());
        std::fprintf(stderr, "%s: rank %d: MPI_Finalize %.3f s, ended at %.3f s\n", kMpiProgram,
                     rank, end - finalize_start, end);
    }
    return code;
}
