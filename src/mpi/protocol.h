// The fastrt-mpi message protocol: every tag and payload that crosses between ranks. Plain
// data only (no MPI here): the MPI code sends these structs as bytes.
//
// Start-up (collectives, in this order, on MPI_COMM_WORLD):
//   1. MPI_Gather of HelloMsg from every rank to rank 0.
//   2. MPI_Ibcast of StartMsg from rank 0, on every rank (MPI matches no MPI_Ibcast with an
//      MPI_Bcast), completed by a sleeping test loop. status kStartJobDone: no frame follows,
//      every rank exits with `job_exit_code` (rank 0 has printed any one-line reason); any
//      other status != kStartOk: every rank exits with `status`.
//   3. MPI_Bcast of StartMsg::scene_bytes bytes, in chunks of at most StartMsg::chunk_bytes
//      (MPI counts are int; mpi/chunk_plan.h): the validated scene (scene_codec.h), with the
//      effective settings and image size already applied.
// A movie (app/movie_loop.h) repeats steps 2 and 3 and the work below once per frame; the job
// ends with a StartMsg of status kStartJobDone (a single scene too), or with the stop below.
// Work (point to point; worker w is rank w + 1):
//   master -> worker  Tag::Assign   AssignMsg          a tile to render; kStopTile: the frame is
//                                                      done; kHaltTile: the job was stopped
//   worker -> master  Tag::Result   ResultHeader, then pixels (float RGB) and refined bytes,
//                                   or the tile's PNG pieces (StartMsg::result_form; packed and
//                                   checked by mpi/tile_message.h alone)
//   worker -> master  Tag::Stats    WorkerStatsMsg     after the stop message, last message
//                                   (with the worker's timeline)
//   worker -> master  Tag::Interrupt StopNoticeMsg     the worker got a stop signal first
// The stop of a job (a signal to any rank; docs/cluster.md): the master sends kHaltTile to every
// worker not yet stopped, keeps taking results (they join the checkpoint) and waits for each
// worker's Stats; a worker that got the signal itself drops its queue, sends StopNoticeMsg and
// waits for kHaltTile (or kStopTile, when the frame ended meanwhile) before its Stats. Then every
// rank calls MPI_Finalize. MPI_Abort ends the job only when a rank does not answer in time
// (kHaltAnswerSeconds on the master, kMasterAnswerSeconds on a worker).
// A worker holds up to SchedulerOptions::max_in_flight_per_worker assignments, so the next
// tile is already there when it finishes one. Rank 0 never renders when there are workers.
#pragma once

#include <cstdint>
#include <type_traits>

#include "common/tile/ray_stats.h"
#include "common/tile/tile.h"

namespace fastrt::protocol {

inline constexpr std::uint32_t kVersion = 4;

enum class Tag : int { Assign = 101, Result = 102, Stats = 103, Interrupt = 104 };

// The int that MPI calls take for a tag.
constexpr int tag(Tag t) {
    return static_cast<int>(t);
}

inline constexpr int kMasterRank = 0;

inline constexpr std::int32_t kStartOk = 0;
inline constexpr std::int32_t kStartJobDone = -1;  // no more frames: exit with job_exit_code

struct HelloMsg {
    std::uint32_t version = kVersion;
    std::uint32_t threads = 0;        // render threads this rank will use
    std::uint32_t affinity_cpus = 0;  // CPUs in its affinity mask
    std::uint32_t node_workers = 0;   // worker ranks on its node
    std::uint64_t build_hash = 0;     // hash of build_id()
    char host[64] = {};
};

// How a worker sends a tile's result. Rank 0 asks for PNG pieces when the PNG is its only
// output and every tile is whole pieces (full width, cut at multiples of kPngPieceRows, as the
// default bands are): the workers then encode the pieces (common/image/png_pieces.h), and
// rank 0 only writes them in order, which keeps its CPU out of the frame.
enum class ResultForm : std::uint32_t {
    FloatPixels = 0,  // pixels (float RGB) and refined bytes
    PngPieces = 1,    // one PngPiece per kPngPieceRows rows, then their deflated bytes
};

struct StartMsg {
    std::int32_t status = kStartOk;  // exit code for every rank when not kStartOk
    std::uint32_t chunk_bytes = 0;   // the most bytes of the scene one MPI_Bcast carries
    std::uint64_t scene_bytes = 0;
    ResultForm result_form = ResultForm::FloatPixels;
    std::int32_t job_exit_code = 0;  // with status kStartJobDone
};

inline constexpr std::int32_t kStopTile = -1;  // no more work: send Stats and finish
inline constexpr std::int32_t kHaltTile = -2;  // stopped: drop the queue, send Stats, exit 3

// How long the master waits for every worker's Stats after its halt, and a worker that got a
// stop signal for the master's answer, before MPI_Abort ends the job. The master's is the
// shorter: a worker whose tile in hand does not see the signal finishes it first, and the whole
// stop must end before SLURM's KillWait (30 s by default) turns into SIGKILL.
inline constexpr double kHaltAnswerSeconds = 5.0;
inline constexpr double kMasterAnswerSeconds = 15.0;

struct AssignMsg {
    std::int32_t tile_id = kStopTile;  // >= 0: a tile; kStopTile, kHaltTile: as named
    Tile tile;
};

struct StopNoticeMsg {
    std::int32_t signal = 0;  // the signal the worker got
};

struct ResultHeader {
    std::int32_t tile_id = -1;
    ResultForm form = ResultForm::FloatPixels;
    Tile tile;
    RayStats stats;
    double render_seconds = 0.0;
    // Followed, FloatPixels: by tile.pixel_count() * 3 float32 (RGB) and tile.pixel_count()
    // bytes (refined); PngPieces: by one PngPiece per kPngPieceRows rows (the last may be
    // shorter) and the sum of their bytes.
};

// A worker's timeline (app/job_timeline.h), in the order its phases end.
enum class WorkerEvent : int {
    MpiInit,           // MPI_Init_thread and the rank query done
    Hellos,            // the hello gather done
    StartReceived,     // the start message: the master has loaded and encoded the scene
    SceneReceived,     // the scene broadcast done
    SceneDecoded,      // the scene checked and decoded
    BvhBuilt,          // the render context (Embree's BVH) built
    FirstTileStarted,  // the first assignment taken up
    LastTileSent,      // the last result handed to MPI
    StopReceived,      // the master's stop message taken
    Count
};
inline constexpr int kWorkerEventCount = static_cast<int>(WorkerEvent::Count);
inline constexpr const char* kWorkerEventNames[kWorkerEventCount] = {
    "mpi_init",           "hellos",         "start_received",
    "scene_received",     "scene_decoded",  "bvh_built",
    "first_tile_started", "last_tile_sent", "stop_received"};

struct WorkerStatsMsg {
    std::uint64_t tiles = 0;
    double busy_seconds = 0.0;  // rendering
    double idle_seconds = 0.0;  // waiting for an assignment
    std::uint64_t bytes_sent = 0;
    RayStats rays;
    // Seconds from the worker's start at which each WorkerEvent happened; < 0: it did not.
    double event_seconds[kWorkerEventCount] = {-1, -1, -1, -1, -1, -1, -1, -1, -1};
    // The worker's start on its steady clock (nanoseconds), which on the master's host is the
    // master's clock too: it places the worker's timeline beside the master's.
    std::int64_t start_clock_ns = 0;
};
static_assert(kWorkerEventCount == 9, "event_seconds' initializer lists every event");

static_assert(std::is_trivially_copyable_v<HelloMsg>);
static_assert(std::is_trivially_copyable_v<StartMsg>);
static_assert(std::is_trivially_copyable_v<AssignMsg>);
static_assert(std::is_trivially_copyable_v<ResultHeader>);
static_assert(std::is_trivially_copyable_v<WorkerStatsMsg>);
static_assert(std::is_trivially_copyable_v<StopNoticeMsg>);

}  // namespace fastrt::protocol
