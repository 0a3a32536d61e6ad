#include "movie_schedule.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <queue>
#include <stdexcept>
#include <utility>

namespace fastrt {
namespace {

void check_time(double v, const char* what) {
    if (!(v >= 0) || !std::isfinite(v)) {
        throw std::invalid_argument(std::string("movie model: ") + what +
                                    " must be a finite number >= 0");
    }
}

void check_model(const MovieModel& m) {
    if (m.frames < 1) throw std::invalid_argument("movie model: frames must be >= 1");
    if (m.workers < 1) throw std::invalid_argument("movie model: workers must be >= 1");
    if (m.tile_seconds.empty()) throw std::invalid_argument("movie model: no tiles");
    check_time(m.load_seconds, "load_seconds");
    check_time(m.scene_bytes, "scene_bytes");
    check_time(m.latency_seconds, "latency_seconds");
    check_time(m.build_seconds, "build_seconds");
    if (!(m.bytes_per_second > 0) || !std::isfinite(m.bytes_per_second)) {
        throw std::invalid_argument("movie model: bytes_per_second must be finite and > 0");
    }
    for (double t : m.tile_seconds) check_time(t, "a tile's seconds");
}

}  // namespace

double broadcast_arrival(const MovieModel& m, int rank) {
    int steps = 0;
    for (int r = rank; r > 0; r >>= 1) ++steps;  // floor(log2 rank) + 1
    return steps * (m.latency_seconds + m.scene_bytes / m.bytes_per_second);
}

MovieResult simulate_movie(const MovieModel& m, MoviePolicy policy) {
    check_model(m);
    const int frames = m.frames;
    const std::size_t tiles = m.tile_seconds.size();

    // A frame's set-up times are fixed once it becomes the frame whose tiles are handed out:
    // by then every tile of the frames before it has been given out, so their ends are known.
    std::vector<double> load_end(frames, 0.0);
    std::vector<double> done(frames, 0.0);
    auto set_up = [&](int f) {
        double start = 0;
        if (f > 0 && policy == MoviePolicy::Sequential) start = done[f - 1];
        if (f > 0 && policy == MoviePolicy::Pipelined) {
            // Rank 0 holds at most two frames: frame f-2's film must be complete before it
            // loads f (it still holds f-1's).
            start = std::max(load_end[f - 1], f >= 2 ? done[f - 2] : 0.0);
        }
        load_end[f] = start + m.load_seconds;
    };

    struct Free {
        double t;
        int worker;
        bool operator>(const Free& o) const { return t != o.t ? t > o.t : worker > o.worker; }
    };
    std::priority_queue<Free, std::vector<Free>, std::greater<Free>> free_workers;
    for (int w = 0; w < m.workers; ++w) free_workers.push({0.0, w});
    std::vector<int> built(m.workers, -1);

    MovieResult r;
    int current = 0;
    std::size_t next = 0;
    set_up(0);
    while (current < frames) {
        const Free f = free_workers.top();
        free_workers.pop();
        if (built[f.worker] < current) {
            // The worker (MPI rank worker + 1) builds the frame's BVH once it has the scene;
            // it asks for the frame's tiles only then.
            const double arrival = load_end[current] + broadcast_arrival(m, f.worker + 1);
            const double ready = std::max(f.t, arrival) + m.build_seconds;
            r.worker_busy_seconds += m.build_seconds;
            built[f.worker] = current;
            free_workers.push({ready, f.worker});
            continue;
        }
        const double end = f.t + m.tile_seconds[next];
        r.worker_busy_seconds += m.tile_seconds[next];
        done[current] = std::max(done[current], end + m.latency_seconds);
        free_workers.push({end, f.worker});
        if (++next == tiles) {
            next = 0;
            if (++current < frames) set_up(current);
        }
    }
    r.job_seconds = done.back();
    r.frame_done = std::move(done);
    const double capacity = m.workers * r.job_seconds;
    r.worker_idle_fraction =
        capacity > 0 ? std::clamp(1.0 - r.worker_busy_seconds / capacity, 0.0, 1.0) : 0.0;
    return r;
}

}  // namespace fastrt
