#include "master/tile_scheduler.h"

#include <set>

#include <gtest/gtest.h>

namespace fastrt {
namespace {

std::vector<Tile> bands(int count) {
    return make_row_tiles(64, count, 1);
}

// Gives the only tile to worker 0, then, with nothing fresh left, its copy to idle worker 1:
// the start of every race between an original and its duplicate.
void hand_out_tile_0_twice(TileScheduler& s) {
    EXPECT_EQ(s.next_tile(0, 0), 0);
    EXPECT_EQ(s.next_tile(1, 1), 0);
}

TEST(TileScheduler, EveryTileHandedOutExactlyOnceWithoutStragglers) {
    TileScheduler s(bands(37), 4);
    std::multiset<int> given;
    double t = 0;
    // Round-robin; each worker returns its tiles before the next one asks, so no tile is ever
    // out while another worker is idle: nothing straggles.
    while (!s.finished()) {
        for (int w = 0; w < 4; ++w) {
            std::vector<int> mine;
            while (const std::optional<int> id = s.next_tile(w, t)) mine.push_back(*id);
            EXPECT_LE(mine.size(), 2u);
            for (int id : mine) {
                given.insert(id);
                EXPECT_TRUE(s.complete(id, w, t + 0.5));
            }
            t += 1;
        }
    }
    ASSERT_EQ(given.size(), 37u);
    for (int id = 0; id < 37; ++id) EXPECT_EQ(given.count(id), 1u) << "tile " << id;
    EXPECT_EQ(s.done_count(), 37u);
    EXPECT_EQ(s.duplicates_issued(), 0u);
}

TEST(TileScheduler, FreshTilesGoOutTopToBottom) {
    TileScheduler s(bands(6), 3);
    EXPECT_EQ(s.next_tile(2, 0), 0);
    EXPECT_EQ(s.next_tile(0, 0), 1);
    EXPECT_EQ(s.next_tile(2, 0), 2);
    EXPECT_EQ(s.next_tile(1, 0), 3);
    EXPECT_EQ(s.tile(3).y0, 3);
}

TEST(TileScheduler, InFlightLimit) {
    SchedulerOptions o;
    o.max_in_flight_per_worker = 3;
    TileScheduler s(bands(10), 2, o);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(s.next_tile(0, 0).has_value());
    EXPECT_EQ(s.in_flight(0), 3);
    EXPECT_FALSE(s.next_tile(0, 0).has_value());
    EXPECT_TRUE(s.complete(1, 0, 1));
    EXPECT_EQ(s.in_flight(0), 2);
    EXPECT_EQ(s.next_tile(0, 1), 3);
    EXPECT_FALSE(s.next_tile(0, 1).has_value());
    // The other worker has its own limit.
    EXPECT_EQ(s.next_tile(1, 1), 4);
}

TEST(TileScheduler, DefaultLimitIsTwoAndAtLeastOne) {
    TileScheduler s(bands(10), 1);
    EXPECT_TRUE(s.next_tile(0, 0));
    EXPECT_TRUE(s.next_tile(0, 0));
    EXPECT_FALSE(s.next_tile(0, 0));

    SchedulerOptions o;
    o.max_in_flight_per_worker = 0;
    TileScheduler one(bands(10), 1, o);
    EXPECT_TRUE(one.next_tile(0, 0));
    EXPECT_FALSE(one.next_tile(0, 0));
}

TEST(TileScheduler, ResultsInAnyOrder) {
    SchedulerOptions o;
    o.max_in_flight_per_worker = 4;
    TileScheduler s(bands(4), 1, o);
    for (int i = 0; i < 4; ++i) s.next_tile(0, 0);
    for (int id : {2, 0, 3, 1}) {
        EXPECT_FALSE(s.finished());
        EXPECT_TRUE(s.complete(id, 0, 1)) << id;
    }
    EXPECT_TRUE(s.finished());
    EXPECT_EQ(s.in_flight(0), 0);
}

TEST(TileScheduler, DuplicatesOnlyWhenFreshRunOutAndOnlyToIdleWorkers) {
    TileScheduler s(bands(3), 3);
    EXPECT_EQ(s.next_tile(0, 0), 0);
    EXPECT_EQ(s.next_tile(0, 1), 1);
    EXPECT_EQ(s.next_tile(1, 2), 2);  // the last fresh tile: no duplicate before this
    EXPECT_EQ(s.duplicates_issued(), 0u);
    // Worker 1 holds a tile, so it is not idle: no duplicate for it.
    EXPECT_FALSE(s.next_tile(1, 3).has_value());
    // Idle worker 2 gets the tile out longest: tile 0 (given at t=0).
    EXPECT_EQ(s.next_tile(2, 3), 0);
    EXPECT_EQ(s.duplicates_issued(), 1u);
}

TEST(TileScheduler, NoDuplicatesWhenDisabled) {
    SchedulerOptions o;
    o.duplicate_stragglers = false;
    TileScheduler s(bands(1), 2, o);
    EXPECT_EQ(s.next_tile(0, 0), 0);
    EXPECT_FALSE(s.next_tile(1, 5).has_value());
    EXPECT_EQ(s.duplicates_issued(), 0u);
}

TEST(TileScheduler, AtMostTwoCopiesAndNeverToTheHolder) {
    TileScheduler s(bands(2), 4);
    EXPECT_EQ(s.next_tile(0, 0), 0);
    EXPECT_EQ(s.next_tile(0, 1), 1);
    EXPECT_EQ(s.next_tile(1, 2), 0);              // copy of the oldest
    EXPECT_EQ(s.next_tile(2, 3), 1);              // tile 0 has 2 copies: the next oldest
    EXPECT_FALSE(s.next_tile(3, 4).has_value());  // every tile has 2 copies out
    EXPECT_EQ(s.duplicates_issued(), 2u);

    // Worker 0 finishes tile 0 (first result) but still holds tile 1; worker 1 (idle after its
    // wasted result) must not get tile 0 again, nor tile 1 (two copies).
    EXPECT_TRUE(s.complete(0, 0, 5));
    EXPECT_FALSE(s.complete(0, 1, 6));
    EXPECT_FALSE(s.next_tile(1, 6).has_value());
}

TEST(TileScheduler, DuplicateNeverGoesBackToItsHolder) {
    // One worker only: when it is idle, the only undone tiles it could copy are ones it holds,
    // and an idle worker holds none, so it gets nothing once everything is out.
    TileScheduler s(bands(1), 1);
    EXPECT_EQ(s.next_tile(0, 0), 0);
    EXPECT_FALSE(s.next_tile(0, 1).has_value());
    EXPECT_EQ(s.in_flight(0), 1);
    EXPECT_EQ(s.duplicates_issued(), 0u);
}

TEST(TileScheduler, FirstResultWinsDuplicateIsWasted) {
    TileScheduler s(bands(1), 2);
    hand_out_tile_0_twice(s);
    // The duplicate returns first: it is used; the original is then wasted.
    EXPECT_TRUE(s.complete(0, 1, 2));
    EXPECT_TRUE(s.finished());
    EXPECT_EQ(s.in_flight(0), 1);  // still rendering the copy that lost
    EXPECT_FALSE(s.complete(0, 0, 3));
    EXPECT_EQ(s.in_flight(0), 0);
    EXPECT_EQ(s.duplicates_issued(), 1u);
    EXPECT_EQ(s.duplicates_wasted(), 1u);
    EXPECT_EQ(s.duplicates_won(), 1u);
    EXPECT_EQ(s.done_count(), 1u);
}

TEST(TileScheduler, OriginalWinsDuplicateIsWasted) {
    TileScheduler s(bands(1), 2);
    hand_out_tile_0_twice(s);
    EXPECT_TRUE(s.complete(0, 0, 2));
    EXPECT_FALSE(s.complete(0, 1, 3));
    EXPECT_EQ(s.duplicates_wasted(), 1u);
    EXPECT_EQ(s.duplicates_won(), 0u);
}

TEST(TileScheduler, DoneTileIsNotDuplicated) {
    TileScheduler s(bands(2), 3);
    EXPECT_EQ(s.next_tile(0, 0), 0);
    EXPECT_EQ(s.next_tile(1, 1), 1);
    EXPECT_TRUE(s.complete(0, 0, 2));
    // Worker 0 is idle; only tile 1 is undone and out.
    EXPECT_EQ(s.next_tile(0, 3), 1);
    EXPECT_FALSE(s.next_tile(2, 3).has_value());
}

TEST(TileScheduler, UnassignedOrUnknownResultsAreRefused) {
    TileScheduler s(bands(3), 2);
    EXPECT_EQ(s.next_tile(0, 0), 0);
    EXPECT_FALSE(s.complete(0, 1, 1));   // not worker 1's
    EXPECT_FALSE(s.complete(2, 0, 1));   // never given out
    EXPECT_FALSE(s.complete(-1, 0, 1));  // unknown ids: no crash
    EXPECT_FALSE(s.complete(3, 0, 1));
    EXPECT_FALSE(s.complete(0, 7, 1));
    EXPECT_FALSE(s.next_tile(-1, 1).has_value());
    EXPECT_FALSE(s.next_tile(2, 1).has_value());
    EXPECT_TRUE(s.worker_failed(9).empty());
    EXPECT_EQ(s.in_flight(5), 0);
    EXPECT_EQ(s.tile(99).width, 0);
    EXPECT_EQ(s.done_count(), 0u);
    EXPECT_EQ(s.duplicates_wasted(), 0u);
    EXPECT_TRUE(s.complete(0, 0, 2));
    EXPECT_FALSE(s.complete(0, 0, 3));  // again: no longer held
    EXPECT_EQ(s.done_count(), 1u);
}

TEST(TileScheduler, WorkerFailedRequeues) {
    SchedulerOptions o;
    o.max_in_flight_per_worker = 3;
    TileScheduler s(bands(6), 2, o);
    EXPECT_EQ(s.next_tile(0, 0), 0);
    EXPECT_EQ(s.next_tile(0, 0), 1);
    EXPECT_EQ(s.next_tile(0, 0), 2);
    EXPECT_EQ(s.next_tile(1, 0), 3);
    EXPECT_TRUE(s.complete(1, 0, 1));

    EXPECT_EQ(s.worker_failed(0), (std::vector<int>{0, 2}));
    EXPECT_TRUE(s.has_failed(0));
    EXPECT_EQ(s.in_flight(0), 0);
    EXPECT_FALSE(s.next_tile(0, 2).has_value());  // a failed worker gets nothing more
    EXPECT_FALSE(s.complete(0, 0, 2));            // nor can it deliver
    // Requeued tiles go out before later fresh ones.
    EXPECT_EQ(s.next_tile(1, 2), 0);
    EXPECT_TRUE(s.complete(0, 1, 3));
    EXPECT_EQ(s.next_tile(1, 3), 2);
    EXPECT_EQ(s.next_tile(1, 3), 4);
    EXPECT_TRUE(s.is_done(1));
}

TEST(TileScheduler, FailedWorkerTileStillOutElsewhereIsNotRequeued) {
    TileScheduler s(bands(1), 3);
    hand_out_tile_0_twice(s);
    EXPECT_TRUE(s.worker_failed(0).empty());
    // Tile 0 now has one copy again (on worker 1), so an idle worker may copy it.
    EXPECT_EQ(s.next_tile(2, 2), 0);
    EXPECT_TRUE(s.complete(0, 2, 3));
    EXPECT_TRUE(s.finished());
}

TEST(TileScheduler, FailedWorkerHoldingDoneTileRequeuesNothing) {
    TileScheduler s(bands(1), 2);
    hand_out_tile_0_twice(s);
    EXPECT_TRUE(s.complete(0, 1, 2));
    EXPECT_TRUE(s.worker_failed(0).empty());
    EXPECT_TRUE(s.finished());
}

TEST(TileScheduler, FinishedOnlyWhenAllDone) {
    TileScheduler s(bands(3), 1, SchedulerOptions{3, true});
    for (int i = 0; i < 3; ++i) s.next_tile(0, 0);
    EXPECT_TRUE(s.complete(0, 0, 1));
    EXPECT_TRUE(s.complete(2, 0, 1));
    EXPECT_FALSE(s.finished());
    EXPECT_EQ(s.done_count(), 2u);
    EXPECT_TRUE(s.complete(1, 0, 1));
    EXPECT_TRUE(s.finished());
    EXPECT_EQ(s.tile_count(), 3u);
}

TEST(TileScheduler, EmptyTileListIsFinishedAtOnce) {
    TileScheduler s({}, 4);
    EXPECT_TRUE(s.finished());
    EXPECT_EQ(s.tile_count(), 0u);
    EXPECT_FALSE(s.next_tile(0, 0).has_value());
}

TEST(TileScheduler, LastContactRecorded) {
    TileScheduler s(bands(2), 2);
    EXPECT_FALSE(s.last_contact(0).has_value());
    s.next_tile(0, 1.5);
    EXPECT_EQ(s.last_contact(0), 1.5);
    s.complete(0, 0, 4.0);
    EXPECT_EQ(s.last_contact(0), 4.0);
    EXPECT_FALSE(s.last_contact(1).has_value());
}

TEST(TileScheduler, DefaultTileRowsBounds) {
    // One-row images, and more workers than rows: one row per tile.
    EXPECT_EQ(default_tile_rows(3840, 1, 1), 1);
    EXPECT_EQ(default_tile_rows(3840, 1, 1000), 1);
    EXPECT_EQ(default_tile_rows(100, 50, 200), 1);
    // Degenerate inputs stay in range.
    EXPECT_EQ(default_tile_rows(0, 0, 0), 1);
    EXPECT_EQ(default_tile_rows(10, 5, 0), 1);
    EXPECT_EQ(default_tile_rows(10, 5, -3), 1);
    EXPECT_EQ(default_tile_rows(10, 500, 1), 32);
    // Huge images are capped.
    EXPECT_EQ(default_tile_rows(65536, 65536, 1), 32);
    EXPECT_EQ(default_tile_rows(1 << 30, 1 << 30, 1 << 30), 1);
    for (int workers : {1, 3, 15, 255, 1023}) {
        for (int height : {1, 2, 7, 600, 2160, 65536}) {
            const int rows = default_tile_rows(3840, height, workers);
            EXPECT_GE(rows, 1);
            EXPECT_LE(rows, height);
        }
    }
    // The simulated choices (docs/scheduling.md): about 8 tiles per worker.
    EXPECT_EQ(default_tile_rows(3840, 2160, 63), 4);
    EXPECT_EQ(default_tile_rows(3840, 2160, 255), 1);
}

}  // namespace
}  // namespace fastrt
