// fastrt-mpi's ranks: rank 0 is the master (loads the scene, hands out tiles, gathers the
// image, checkpoints, reports); every other rank is a threaded worker. With one rank, that rank
// renders everything with threads, exactly like fastrt. Built only where MPI is found.
#pragma once

#include "app/cli_options.h"
#include "app/job_timeline.h"
#include "mpi/startup.h"

namespace fastrt {

// The program's name in its messages.
inline constexpr const char* kMpiProgram = "fastrt-mpi";

// Runs this rank's part of the job from the hello gather on; returns its
// exit code. Ends the whole job (MPI_Abort) when it cannot end cleanly: the master after a
// stop signal, a worker that the master's abort has not reached. `timeline` starts at the
// process's start and holds "mpi_init"; the rank adds its events (docs/cluster.md).
int run_rank(const CliOptions& options, const mpi::RankInfo& info, JobTimeline& timeline);

}  // namespace fastrt
