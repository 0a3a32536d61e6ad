// fastrt-mpi: one image across MPI ranks. Rank 0 is the master (loads the scene, hands out
// scanline tiles, gathers the image, checkpoints); every other rank is a threaded worker.
// With one rank, that rank renders everything with threads, exactly like fastrt.
#include <chrono>
#include <cstdio>
#include <exception>

#include "app/cli_options.h"
#include "app/distributed_render.h"
#include "app/exit_codes.h"
#include "common/base/message_text.h"
#include "mpi/startup.h"

namespace {

int run(int argc, char** argv, std::chrono::steady_clock::time_point t_start) {
    using namespace fastrt;
    const mpi::RankInfo info = mpi::query_ranks();
    CLI::App app("fastrt-mpi: a fast adaptive ray tracer across MPI ranks", kMpiProgram);
    CliOptions options;
    add_cli_options(app, options);
    // Every rank parses the same argv and fails alike; rank 0 speaks for them.
    if (const std::optional<int> code =
            parse_command_line(app, argc, argv, kMpiProgram, info.rank == 0)) {
        return *code;
    }
    return run_rank(options, info, t_start);
}

}  // namespace

int main(int argc, char** argv) {
    using namespace fastrt;
    const auto t_start = std::chrono::steady_clock::now();
    if (!mpi::init_funneled(argc, argv, kMpiProgram)) return kExitFailure;
    int code = kExitOk;
    try {
        code = run(argc, argv, t_start);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: rank %d: %s\n", kMpiProgram, mpi::world_rank(),
                     fastrt::one_line(e.what()).c_str());
        // Another rank may be waiting on this one: end the whole job.
        mpi::abort_job(kExitFailure);
    }
    mpi::finalize();
    return code;
}
