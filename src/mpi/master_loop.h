// The master side of the fastrt-mpi protocol (mpi/protocol.h): hands tiles out through a
// TileScheduler, feeds results to the FrameJob, collects the workers' stats. Renders nothing
// and never spins: every wait sleeps between probes (invariant 5, docs/architecture.md).
#pragma once

#include <functional>
#include <vector>

#include "master/frame_job.h"
#include "master/tile_scheduler.h"
#include "mpi/protocol.h"

namespace fastrt {

struct MasterOutcome {
    bool complete = false;                          // every tile arrived (false: interrupted)
    std::vector<protocol::WorkerStatsMsg> workers;  // index w is rank w + 1
    std::size_t duplicates_issued = 0;
    std::size_t duplicates_wasted = 0;
    double frame_seconds = 0.0;  // from the first assignment to the last tile
};

// Runs the frame on MPI_COMM_WORLD with `workers` = world size - 1 worker ranks.
// `on_frame_complete` runs as soon as the last tile is in (the image can be written while
// stragglers drain); then the loop stops every worker and waits for its stats. Returns early,
// incomplete, when `interrupted()` turns true.
MasterOutcome run_master_loop(int workers, FrameJob& job, const SchedulerOptions& options,
                              const std::function<bool()>& interrupted,
                              const std::function<void(double frame_seconds)>& on_frame_complete);

}  // namespace fastrt
