#include "app/job_timeline.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "app/worker_timeline.h"

namespace fastrt {
namespace {

using Clock = std::chrono::steady_clock;

TEST(JobTimeline, KeepsEventsInOrderFromItsStart) {
    const Clock::time_point start = Clock::now();
    JobTimeline t(start);
    t.mark_at("scene_loaded", start + std::chrono::milliseconds(250));
    t.mark_seconds("bvh_built", 0.5);
    t.mark("last_tile_done");
    ASSERT_EQ(t.events().size(), 3u);
    EXPECT_DOUBLE_EQ(t.events()[0].seconds, 0.25);
    EXPECT_DOUBLE_EQ(t.events()[1].seconds, 0.5);
    EXPECT_GE(t.events()[2].seconds, 0.0);
    const nlohmann::ordered_json j = timeline_json(t.events());
    ASSERT_EQ(j.size(), 3u);
    EXPECT_EQ(j.begin().key(), "scene_loaded");
    EXPECT_DOUBLE_EQ(j["bvh_built"].get<double>(), 0.5);
}

TEST(JobTimeline, PrintsEachEventWithThePhaseItEnds) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    print_timeline(f, "fastrt-mpi", "rank 1", {{"mpi_init", 0.5}, {"hellos", 0.75}});
    std::rewind(f);
    char line[256] = {};
    ASSERT_NE(std::fgets(line, sizeof line, f), nullptr);
    std::fclose(f);
    EXPECT_EQ(std::string(line),
              "fastrt-mpi: rank 1 timeline (s): mpi_init 0.500 (+0.500), hellos 0.750 (+0.250)\n");
}

TEST(WorkerTimeline, CrossesTheWireByNameAndLeavesOutWhatNeverHappened) {
    const Clock::time_point start = Clock::now();
    JobTimeline t(start);
    t.mark_seconds("mpi_init", 0.25);
    t.mark_seconds("hellos", 0.5);
    t.mark_seconds("not_a_worker_event", 0.6);
    t.mark_seconds("bvh_built", 0.75);
    const protocol::WorkerStatsMsg stats = worker_stats_from(t);
    EXPECT_EQ(stats.start_clock_ns, start_clock_ns(start));
    const std::vector<TimelineEvent> back = worker_timeline(stats);
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(back[0].name, "mpi_init");
    EXPECT_EQ(back[1].name, "hellos");
    EXPECT_EQ(back[2].name, "bvh_built");
    EXPECT_DOUBLE_EQ(back[2].seconds, 0.75);
    EXPECT_TRUE(worker_timeline(protocol::WorkerStatsMsg{}).empty());
}

}  // namespace
}  // namespace fastrt
