// The scheduling simulator's movie mode (tools/movie_schedule.h): exact job times for uniform
// tiles, and the invariants that must hold for any model.
#include "movie_schedule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace fastrt {
namespace {

// `workers` workers with `per_worker` tiles of `seconds` each: a frame renders in exactly
// per_worker x seconds once every worker has started it.
MovieModel uniform(int frames, int workers, int per_worker, double seconds) {
    MovieModel m;
    m.frames = frames;
    m.workers = workers;
    m.tile_seconds.assign(static_cast<std::size_t>(workers) * per_worker, seconds);
    return m;
}

// An uneven frame: the middle tiles cost up to 10x the others, as the simulator's profile.
MovieModel uneven(int frames, int workers, double load, double build, double bytes) {
    MovieModel m;
    m.frames = frames;
    m.workers = workers;
    m.load_seconds = load;
    m.build_seconds = build;
    m.scene_bytes = bytes;
    const int tiles = 16 * workers;
    for (int i = 0; i < tiles; ++i) {
        const double d = (i + 0.5 - 0.5 * tiles) / (0.1 * tiles);
        m.tile_seconds.push_back(0.01 * (1 + 9 * std::exp(-d * d)));
    }
    return m;
}

double last_arrival(const MovieModel& m) {
    return broadcast_arrival(m, m.workers);
}

TEST(MovieSchedule, BroadcastTreeStepsDoubleTheRanksThatHaveTheScene) {
    MovieModel m;
    m.latency_seconds = 1;
    m.scene_bytes = 2;
    m.bytes_per_second = 1;  // a step: 1 + 2 s
    EXPECT_DOUBLE_EQ(broadcast_arrival(m, 1), 3);
    EXPECT_DOUBLE_EQ(broadcast_arrival(m, 2), 6);
    EXPECT_DOUBLE_EQ(broadcast_arrival(m, 3), 6);
    EXPECT_DOUBLE_EQ(broadcast_arrival(m, 4), 9);
    EXPECT_DOUBLE_EQ(broadcast_arrival(m, 7), 9);
    EXPECT_DOUBLE_EQ(broadcast_arrival(m, 8), 12);
    EXPECT_DOUBLE_EQ(broadcast_arrival(m, 1023), 30);  // 1024 ranks: 10 steps
}

TEST(MovieSchedule, SequentialFramesAddTheirSetUpAndRender) {
    MovieModel m = uniform(5, 7, 3, 0.25);
    m.load_seconds = 1.5;
    m.build_seconds = 0.5;
    m.scene_bytes = 1e6;
    const double frame =
        m.load_seconds + last_arrival(m) + m.build_seconds + 3 * 0.25 + m.latency_seconds;
    const MovieResult r = simulate_movie(m, MoviePolicy::Sequential);
    EXPECT_NEAR(r.job_seconds, 5 * frame, 1e-9);
    ASSERT_EQ(r.frame_done.size(), 5u);
    for (int f = 0; f < 5; ++f) EXPECT_NEAR(r.frame_done[f], (f + 1) * frame, 1e-9);
    // Busy: every tile once and one build per worker per frame.
    EXPECT_NEAR(r.worker_busy_seconds, 5 * (7 * 3 * 0.25 + 7 * 0.5), 1e-9);
}

TEST(MovieSchedule, PipelinedJobIsBoundByRankZerosLoadsWhenLoadingDominates) {
    MovieModel m = uniform(6, 4, 2, 0.1);
    m.load_seconds = 3;  // far longer than a frame's broadcast, build and render
    m.build_seconds = 0.2;
    const double tail = last_arrival(m) + m.build_seconds + 2 * 0.1 + m.latency_seconds;
    const MovieResult r = simulate_movie(m, MoviePolicy::Pipelined);
    EXPECT_NEAR(r.job_seconds, 6 * m.load_seconds + tail, 1e-9);
    const MovieResult s = simulate_movie(m, MoviePolicy::Sequential);
    EXPECT_NEAR(s.job_seconds, 6 * (m.load_seconds + tail), 1e-9);
}

TEST(MovieSchedule, OneFrameIsTheSameUnderBothPolicies) {
    const MovieModel m = uneven(1, 31, 2, 0.5, 20e6);
    const MovieResult a = simulate_movie(m, MoviePolicy::Sequential);
    const MovieResult b = simulate_movie(m, MoviePolicy::Pipelined);
    EXPECT_DOUBLE_EQ(a.job_seconds, b.job_seconds);
    EXPECT_DOUBLE_EQ(a.worker_busy_seconds, b.worker_busy_seconds);
}

TEST(MovieSchedule, WithoutSetUpSequentialIsFramesTimesOneFrame) {
    MovieModel m = uneven(8, 15, 0, 0, 0);
    m.latency_seconds = 0;
    MovieModel one = m;
    one.frames = 1;
    const double frame = simulate_movie(one, MoviePolicy::Sequential).job_seconds;
    const MovieResult s = simulate_movie(m, MoviePolicy::Sequential);
    EXPECT_NEAR(s.job_seconds, 8 * frame, 1e-9);
    // Pipelined, a frame's tail overlaps the next frame's tiles: never slower, and no faster
    // than all the movie's tiles spread evenly over the workers.
    const MovieResult p = simulate_movie(m, MoviePolicy::Pipelined);
    const double work =
        8 * std::accumulate(m.tile_seconds.begin(), m.tile_seconds.end(), 0.0) / m.workers;
    EXPECT_LE(p.job_seconds, s.job_seconds + 1e-12);
    EXPECT_GE(p.job_seconds, work - 1e-9);
}

TEST(MovieSchedule, PipelinedIsNeverSlowerAndIdleIsAFraction) {
    for (int workers : {1, 2, 7, 63, 255}) {
        for (double load : {0.0, 0.05, 0.5, 3.0}) {
            for (double build : {0.0, 0.2}) {
                for (double bytes : {0.0, 50e6}) {
                    const MovieModel m = uneven(6, workers, load, build, bytes);
                    const MovieResult s = simulate_movie(m, MoviePolicy::Sequential);
                    const MovieResult p = simulate_movie(m, MoviePolicy::Pipelined);
                    SCOPED_TRACE(testing::Message()
                                 << workers << " workers, load " << load << ", build " << build
                                 << ", " << bytes << " bytes");
                    EXPECT_LE(p.job_seconds, s.job_seconds + 1e-9);
                    for (const MovieResult* r : {&s, &p}) {
                        EXPECT_GE(r->worker_idle_fraction, 0.0);
                        EXPECT_LE(r->worker_idle_fraction, 1.0);
                        // Rank 0 loads the frames one after another.
                        EXPECT_GE(r->job_seconds, 6 * load);
                    }
                    for (std::size_t f = 1; f < s.frame_done.size(); ++f) {
                        EXPECT_GT(s.frame_done[f], s.frame_done[f - 1]);
                    }
                    // Both do the same work; only the waits differ.
                    EXPECT_NEAR(s.worker_busy_seconds, p.worker_busy_seconds, 1e-9);
                }
            }
        }
    }
}

TEST(MovieSchedule, PipeliningHidesTheLoadAtManyRanks) {
    // 256 ranks, a frame's tiles about 2.5 s on 255 workers, 2 s of load: pipelined, the load
    // and the broadcast hide behind the render; only the builds stay (a worker's own time).
    MovieModel m = uneven(20, 255, 2, 0.5, 20e6);
    for (double& t : m.tile_seconds) t *= 6;
    const MovieResult s = simulate_movie(m, MoviePolicy::Sequential);
    const MovieResult p = simulate_movie(m, MoviePolicy::Pipelined);
    EXPECT_GT(s.job_seconds / p.job_seconds, 1.5);
    EXPECT_LT(p.worker_idle_fraction, s.worker_idle_fraction);
}

TEST(MovieSchedule, RefusesModelsItCannotRun) {
    MovieModel m = uniform(2, 2, 1, 1);
    m.frames = 0;
    EXPECT_THROW(simulate_movie(m, MoviePolicy::Sequential), std::invalid_argument);
    m = uniform(2, 2, 1, 1);
    m.tile_seconds.clear();
    EXPECT_THROW(simulate_movie(m, MoviePolicy::Pipelined), std::invalid_argument);
    m = uniform(2, 2, 1, 1);
    m.load_seconds = -1;
    EXPECT_THROW(simulate_movie(m, MoviePolicy::Pipelined), std::invalid_argument);
    m = uniform(2, 2, 1, 1);
    m.bytes_per_second = 0;
    EXPECT_THROW(simulate_movie(m, MoviePolicy::Sequential), std::invalid_argument);
    m = uniform(2, 2, 1, 1);
    m.tile_seconds[0] = std::nan("");
    EXPECT_THROW(simulate_movie(m, MoviePolicy::Sequential), std::invalid_argument);
}

}  // namespace
}  // namespace fastrt
