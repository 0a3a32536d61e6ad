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

// Runs on MPI_COMM_WORLD until the master's stop message, then sends this worker's stats and
// returns them. When `interrupted()` turns true the loop finishes and sends the tile in hand, takes
// no more work and returns early; the master decides how the job ends. `stats` comes with the
// timeline so far, whose seconds count from `start`; the loop adds its own events.
// With `png` (StartMsg::result_form PngRows), each tile's rows are sent encoded.
protocol::WorkerStatsMsg run_worker_loop(TileRenderer& renderer, TilePngEncoder* png,
                                         const std::function<bool()>& interrupted,
                                         protocol::WorkerStatsMsg stats,
                                         std::chrono::steady_clock::time_point start);

}  // namespace fastrt
