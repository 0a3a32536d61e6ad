// The progress line's time left (master/time_left_estimator.h), fed synthetic tile costs: where
// the cost of a frame sits in some row bands, the estimate from the measured cost per band is
// right as soon as the rows just rendered cost what the rest will, where counting tiles is
// off by a large factor; with even costs it agrees with the count.
#include "master/time_left_estimator.h"

#include <vector>

#include <gtest/gtest.h>

#include "common/tile/tile.h"

namespace fastrt {
namespace {

// 64 rows in 32 full-width bands of 2 rows, rendered top to bottom by one worker, tile i
// costing cost[i] seconds. Returns the estimate after the first `done` tiles, and in `truth`
// the seconds those left really take, and in `by_count` what a tile count extrapolates.
double estimate_after(const std::vector<double>& cost, std::size_t done, double& truth,
                      double& by_count) {
    const std::vector<Tile> tiles = make_row_tiles(16, 64, 2);
    EXPECT_EQ(tiles.size(), cost.size());
    TimeLeftEstimator estimator(64, tiles);
    double elapsed = 0;
    for (std::size_t i = 0; i < done; ++i) {
        estimator.add(tiles[i], cost[i]);
        elapsed += cost[i];
    }
    truth = 0;
    for (std::size_t i = done; i < cost.size(); ++i) truth += cost[i];
    by_count = elapsed * double(cost.size() - done) / double(done);
    return estimator.seconds_left(elapsed);
}

TEST(TimeLeftEstimator, EvenCostsAgreeWithTheTileCount) {
    const std::vector<double> cost(32, 0.5);
    double truth = 0, by_count = 0;
    const double left = estimate_after(cost, 8, truth, by_count);
    EXPECT_DOUBLE_EQ(left, truth);
    EXPECT_DOUBLE_EQ(left, by_count);
}

// A cheap sky above costly objects: as soon as the costly rows begin, the estimate says what
// they will cost, where the tile count still averages in the sky.
TEST(TimeLeftEstimator, CostlyLowerHalfIsForeseenFromItsFirstBand) {
    std::vector<double> cost(32, 0.01);
    for (std::size_t i = 16; i < 32; ++i) cost[i] = 1.0;
    double truth = 0, by_count = 0;
    const double left = estimate_after(cost, 17, truth, by_count);
    EXPECT_NEAR(left, truth, 0.01 * truth);
    EXPECT_LT(by_count, 0.1 * truth);  // what the old bar said: a tenth of the time left
}

// The cost in a few middle bands: once they are done and the next band is cheap again, the
// estimate is the few cheap rows left, not the average with the costly band in it.
TEST(TimeLeftEstimator, CostlyMiddleBandIsNotExtrapolatedToTheRest) {
    std::vector<double> cost(32, 0.1);
    for (std::size_t i = 8; i < 12; ++i) cost[i] = 5.0;
    double truth = 0, by_count = 0;
    const double left = estimate_after(cost, 13, truth, by_count);
    EXPECT_NEAR(left, truth, 0.01 * truth);
    EXPECT_GT(by_count, 5 * truth);
}

// Tiles from several workers finish out of order: a band with nothing finished takes its
// nearest finished band's cost; the wall time, not the summed seconds, scales the answer.
TEST(TimeLeftEstimator, OutOfOrderTilesAndParallelWorkers) {
    const std::vector<Tile> tiles = make_row_tiles(16, 64, 2);
    std::vector<double> cost(32, 0.2);
    for (std::size_t i = 16; i < 32; ++i) cost[i] = 2.0;
    TimeLeftEstimator estimator(64, tiles);
    double summed = 0;
    // Every other band of the top half, and bands 16 and 18 of the costly half.
    for (std::size_t i : {0u, 2u, 4u, 6u, 8u, 10u, 12u, 14u, 16u, 18u}) {
        estimator.add(tiles[i], cost[i]);
        summed += cost[i];
    }
    double truth = 0;
    for (std::size_t i = 0; i < 32; ++i) {
        if (i > 18 || (i < 18 && i % 2 == 1)) truth += cost[i];
    }
    // Band 15 sits between a cheap band (14) and a costly one (16): it is predicted as their
    // mean, 1.1 s against its real 0.2 s; every other band is predicted exactly.
    EXPECT_NEAR(estimator.predicted_cost_left(), truth + 0.9, 1e-9);
    // Four workers: the wall time is a quarter of the summed seconds, and so is the answer.
    EXPECT_NEAR(estimator.seconds_left(summed / 4), (truth + 0.9) / 4, 1e-9);
}

// A resumed run knows only the tiles it renders; unknown seconds weigh pixels alike.
TEST(TimeLeftEstimator, UnknownSecondsCountPixels) {
    const std::vector<Tile> all = make_row_tiles(16, 64, 2);
    const std::vector<Tile> todo(all.begin() + 16, all.end());
    TimeLeftEstimator estimator(64, todo);
    EXPECT_EQ(estimator.seconds_left(1.0), 0.0);  // nothing finished: no estimate
    for (std::size_t i = 0; i < 4; ++i) estimator.add(todo[i], 0.0);
    EXPECT_DOUBLE_EQ(estimator.seconds_left(2.0), 2.0 * 12 / 4);
    for (std::size_t i = 4; i < todo.size(); ++i) estimator.add(todo[i], 0.0);
    EXPECT_EQ(estimator.seconds_left(8.0), 0.0);
}

// Tiles narrower than the image fill a band in parts, and an image with fewer rows than bands
// has a band per row.
TEST(TimeLeftEstimator, PartialBandsAndShortImages) {
    const std::vector<Tile> tiles = make_tiles(32, 4, 2, 16);  // 2 bands of 2 tiles
    TimeLeftEstimator estimator(4, tiles, 32);
    estimator.add(tiles[0], 1.0);
    EXPECT_DOUBLE_EQ(estimator.predicted_cost_left(), 3.0);
    estimator.add(tiles[1], 3.0);
    // Band 0 cost 4 s for 64 pixels; band 1 is predicted from it.
    EXPECT_DOUBLE_EQ(estimator.predicted_cost_left(), 4.0);
}

}  // namespace
}  // namespace fastrt
