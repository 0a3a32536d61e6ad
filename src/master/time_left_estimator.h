// The time a frame has left, from what its finished tiles cost. Rows of an image differ in
// cost by large factors (sky against a glass sphere), and tiles finish roughly top to bottom,
// so counting tiles or pixels extrapolates the cost of the rows seen so far to all the rest:
// optimistic when the costly rows come last. Here the image is cut into row bands; each band
// keeps the render seconds per pixel of its finished tiles, and a band with nothing finished
// yet is predicted by its nearest band that has (neighbouring rows cost alike), so that the
// estimate follows the cost of the rows just rendered rather than the average since the top.
// Pure arithmetic: the caller passes the tiles, their seconds and the wall time.
#pragma once

#include <cstdint>
#include <vector>

#include "common/tile/tile.h"

namespace fastrt {

class TimeLeftEstimator {
  public:
    // `todo`: the tiles this run renders (a resumed run's finished tiles are not in it: they
    // cost nothing now and say nothing of this run's speed). `bands` row bands cover the
    // image's `height` rows (fewer where the image has fewer rows).
    TimeLeftEstimator(int height, const std::vector<Tile>& todo, int bands = 32);

    // A tile of `todo` finished after `seconds` of rendering (0 where unknown: then the
    // estimate weighs pixels alike).
    void add(const Tile& tile, double seconds);

    // Seconds left, given that the tiles added so far took `elapsed_seconds` of wall time;
    // 0 before any tile has finished and once all have. The ratio of predicted cost left to
    // measured cost done scales the wall time, so it holds for any number of workers.
    double seconds_left(double elapsed_seconds) const;

    // The predicted render seconds of the pixels not yet finished (for tests).
    double predicted_cost_left() const;

  private:
    struct Band {
        double todo_pixels = 0;  // this run's pixels in the band
        double done_pixels = 0;
        double done_seconds = 0;
    };
    int band_of_row(int y) const;
    // Seconds per pixel of band `b`, or of its nearest band with finished pixels.
    double cost_per_pixel(int b) const;

    int height_;
    int rows_per_band_;
    std::vector<Band> bands_;
    double done_seconds_ = 0;
    double done_pixels_ = 0;
};

}  // namespace fastrt
