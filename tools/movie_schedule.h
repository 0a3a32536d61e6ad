// The scheduling simulator's movie mode (docs/scheduling.md, "Movies"): a job of several
// frames, each loaded on rank 0, broadcast, built into a BVH on every worker and rendered
// tile by tile, under two policies, to show how much of the per-frame set-up pipelining hides.
#pragma once

#include <vector>

namespace fastrt {

enum class MoviePolicy {
    // Load, broadcast, build, render frame k; only then start frame k+1.
    Sequential,
    // Rank 0 (on its own node) loads frame k+1 while the workers render k; the broadcast of
    // k+1 follows the load; a worker builds k+1's BVH once k's fresh tiles are all given out
    // and takes k+1's tiles next. At most two frames are held on any rank.
    Pipelined,
};

struct MovieModel {
    int frames = 40;
    int workers = 255;
    // Rank 0's seconds to read, check and encode one frame's scene.
    double load_seconds = 2;
    // The encoded scene, broadcast down a binomial tree: the worker of rank r has it after
    // floor(log2 r) + 1 steps of latency + bytes / bandwidth each (every step sends it whole).
    double scene_bytes = 20e6;
    double latency_seconds = 50e-6;
    double bytes_per_second = 1e9;
    // One worker's seconds to decode the scene and build its BVH.
    double build_seconds = 0.5;
    // The seconds of one frame's tiles on one worker, in the order they are handed out (the
    // same for every frame). A tile's result reaches rank 0 one latency after it is done.
    std::vector<double> tile_seconds;
};

struct MovieResult {
    double job_seconds = 0;           // from the first load's start to the last frame's last result
    double worker_busy_seconds = 0;   // summed over workers: tiles and builds
    double worker_idle_fraction = 0;  // 1 - busy / (workers x job_seconds)
    std::vector<double> frame_done;   // when rank 0 holds each frame's last tile
};

// The seconds after the broadcast starts at which the worker of MPI rank `rank` (>= 1) has the
// scene, under MovieModel's tree model.
double broadcast_arrival(const MovieModel& m, int rank);

// Simulates the job. Workers pull greedily: each takes the next fresh tile of the oldest
// unfinished frame it has built as soon as it is free (a tile's request is hidden behind the
// tile before it). Deterministic; throws std::invalid_argument for a model without frames,
// workers or tiles, or with a negative or non-finite time.
MovieResult simulate_movie(const MovieModel& m, MoviePolicy policy);

}  // namespace fastrt
