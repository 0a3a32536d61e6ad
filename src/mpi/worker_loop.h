// The worker side of the fastrt-mpi protocol (mpi/protocol.h): take assignments, render
// them with the local threads of a TileRenderer, send the pixels back, repeat. All MPI calls
// happen on the calling thread, between tiles (MPI_THREAD_FUNNELED is enough).
#pragma once

#include <chrono>
#include <functional>

#include "mpi/protocol.h"
#include "worker/tile_png_encoder.h"
#include "worker/tile_renderer.h"

namespace fastrt {

struct WorkerEnd {
    enum class Ending {
        Finished,    // the master's stop after the frame: exit 0
        Halted,      // the master's halt after a stop request: exit 3
        Unanswered,  // the master did not answer within kMasterAnswerSeconds: MPI_Abort
    };
    Ending ending = Ending::Finished;
    protocol::WorkerStatsMsg stats;
};

// Runs on MPI_COMM_WORLD until the master's stop or halt message, then sends this worker's
// stats (the last message) and returns them. When `stop_signal()` turns non-zero (this rank
// got a stop signal) the tile in hand is dropped, the master is told and its halt awaited
// (mpi/protocol.h); results already sent are completed either way. `stats` comes with the
// timeline so far, whose seconds count from `start`; the loop adds its own events.
// With `png` (StartMsg::result_form PngPieces), each tile's rows are sent encoded.
WorkerEnd run_worker_loop(TileRenderer& renderer, TilePngEncoder* png,
                          const std::function<int()>& stop_signal, protocol::WorkerStatsMsg stats,
                          std::chrono::steady_clock::time_point start);

// The same end for a worker stopped by `signal` before its loop (decoding the scene, building
// the BVH): the notice, the master's answer, the stats.
WorkerEnd end_stopped_worker(int signal, protocol::WorkerStatsMsg stats,
                             std::chrono::steady_clock::time_point start);

}  // namespace fastrt
