// fastrt-mpi's ranks: rank 0 is the master (loads the scene, hands out tiles, gathers the
// image, checkpoints, reports); every other rank is a threaded worker. With one rank, that rank
// renders everything with threads, exactly like fastrt. Built only where MPI is found.
#pragma once

#include <chrono>

#include "app/cli_options.h"
#include "mpi/startup.h"

namespace fastrt {

// The program's name in its messages.
inline constexpr const char* kMpiProgram = "fastrt-mpi";

// Runs this rank's part of the job from the hello gather on; returns its
// exit code. Ends the whole job (MPI_Abort) when it cannot end cleanly: the master after a
// stop signal, a worker that the master's abort has not reached.
int run_rank(const CliOptions& options, const mpi::RankInfo& info,
             std::chrono::steady_clock::time_point t_start);

}  // namespace fastrt
