// A worker's timeline on the wire: its JobTimeline packed into the WorkerStatsMsg it sends the
// master after the stop message (mpi/protocol.h, WorkerEvent), and read back on the master for
// --stats and --verbose.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "app/job_timeline.h"
#include "mpi/protocol.h"

namespace fastrt {

// A time point of the steady clock as nanoseconds, the form the stats message carries.
std::int64_t start_clock_ns(std::chrono::steady_clock::time_point start);

// Stats whose event_seconds hold the timeline's events (named as kWorkerEventNames; others
// are left out) and whose start_clock_ns is the timeline's start.
protocol::WorkerStatsMsg worker_stats_from(const JobTimeline& timeline);

// The events a worker reported, in WorkerEvent order, leaving out those it never reached.
std::vector<TimelineEvent> worker_timeline(const protocol::WorkerStatsMsg& stats);

// A movie's idle worker time, summed over workers: for each, the seconds from its first tile's
// start (in the first frame it rendered a tile) to its last result's send (in the last), less
// its busy seconds over those frames: waiting for a tile within a frame and between frames.
// `frames[k][w]` is worker w's stats of frame k; a worker's seconds count from its own start,
// the same in every frame.
double movie_worker_idle_seconds(const std::vector<std::vector<protocol::WorkerStatsMsg>>& frames);

}  // namespace fastrt
