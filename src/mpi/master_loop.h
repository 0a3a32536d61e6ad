// The master side of the fastrt-mpi protocol (mpi/protocol.h): hands tiles out through a
// TileScheduler, feeds results to the FrameJob, collects the workers' stats. Renders nothing
// and never spins: every wait sleeps between probes (invariant 5, docs/architecture.md).
#pragma once

#include <chrono>
#include <functional>
#include <vector>

#include "master/frame_job.h"
#include "master/tile_scheduler.h"
#include "mpi/protocol.h"

namespace fastrt {

struct MasterOutcome {
    bool complete = false;  // every tile arrived (false: interrupted)
    bool halted = false;    // a stop request ended the loop: the workers were told to stop
    int stop_signal = 0;    // the signal a worker reported first, when one did
    int unanswered = 0;     // workers whose stats did not come within kHaltAnswerSeconds
    std::vector<protocol::WorkerStatsMsg> workers;  // index w is rank w + 1
    std::size_t duplicates_issued = 0;
    std::size_t duplicates_wasted = 0;
    double frame_seconds = 0.0;  // from the first assignment to the last tile
    // The frame's moments on the master (the job's timeline); a default time point where the
    // moment never came (nothing to render, an interruption).
    using TimePoint = std::chrono::steady_clock::time_point;
    TimePoint first_tile_sent;
    TimePoint last_tile_received;  // the result that completed the frame
    TimePoint stops_sent;          // to every worker that held no tile then
    TimePoint workers_reported;    // the last worker's stats
};

// Runs the frame on MPI_COMM_WORLD with `workers` = world size - 1 worker ranks.
// As soon as the last tile is in, every worker that holds no tile gets its stop message (it
// can end while rank 0 works on), then `on_frame_complete` runs with the outcome so far (the
// image can be written while stragglers drain); then the loop stops the other workers and
// waits for every worker's stats. When `interrupted()` turns true or a worker reports a stop
// signal, every worker not yet stopped gets the halt message and the loop waits up to
// protocol::kHaltAnswerSeconds for their stats (the results that come meanwhile are accepted,
// so they are in the checkpoint); `unanswered` counts the workers that did not answer, for
// whom the caller must end the job with MPI_Abort.
MasterOutcome run_master_loop(int workers, FrameJob& job, const SchedulerOptions& options,
                              const std::function<bool()>& interrupted,
                              const std::function<void(const MasterOutcome&)>& on_frame_complete);

}  // namespace fastrt
