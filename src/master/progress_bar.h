// Progress on stderr: fraction done, tiles (or units) done, rays per second and time left. On
// a terminal, a one-line bar redrawn in place; elsewhere (a job log, a file), a plain line at a
// steady pace: at least `log_every_seconds` apart and at least 1% of the frame apart, whichever
// is rarer, so that a short render logs nothing and a long one at most 100 lines, and a last
// line when it ends. The time left weighs the frame's row bands by the measured cost of their
// finished tiles (TimeLeftEstimator). `advance` is thread-safe and cheap: render threads may
// call it, and at most one of them draws at a time.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "master/time_left_estimator.h"

namespace fastrt {

// A frame of a movie: the progress names it and adds the movie's time left.
struct MovieProgress {
    std::string frame_text;          // "frame 3/40 (2 done, 0 skipped)"; empty: not a movie
    int frames_after = 0;            // frames still to render after this one
    double frame_cost_seconds = -1;  // the rendered frames' mean wall seconds; < 0: none yet
};

struct ProgressDisplay {
    bool enabled = true;             // false: nothing at all (-q)
    std::string program = "fastrt";  // names the plain lines
    double log_every_seconds = 10.0;
    MovieProgress movie;
};

class ProgressBar {
  public:
    // `total_tiles` > 0 adds a "tiles done/total" count beside the units. Without an
    // estimator, the time left extrapolates the units done.
    ProgressBar(std::uint64_t total, std::string unit, ProgressDisplay display,
                std::uint64_t total_tiles = 0,
                std::optional<TimeLeftEstimator> estimator = std::nullopt);
    ~ProgressBar() { finish(); }

    // `units` more done (of `total`), having traced `rays` more rays.
    void advance(std::uint64_t units, std::uint64_t rays = 0, std::uint64_t tiles = 0);
    // A tile of the estimator's `todo` finished after `seconds` of rendering.
    void tile_done(const Tile& tile, double seconds, std::uint64_t rays);
    void finish();

  private:
    enum class Style { kNone, kBar, kLog };
    void show(std::uint64_t done);
    void draw_bar();
    void print_line();
    double seconds_left(double elapsed);
    // This frame's time left plus the frames after it, each at the measured cost of those
    // rendered so far (this frame's own estimate before any is done).
    double movie_seconds_left(double elapsed, double left) const;

    using Clock = std::chrono::steady_clock;
    const std::uint64_t total_;
    const std::string unit_;
    const ProgressDisplay display_;
    const Style style_;
    const Clock::time_point start_ = Clock::now();
    std::atomic<std::uint64_t> done_{0};
    std::atomic<std::uint64_t> rays_{0};
    const std::uint64_t total_tiles_;
    std::atomic<std::uint64_t> tiles_{0};
    std::mutex estimate_mutex_;
    std::optional<TimeLeftEstimator> estimator_;
    std::mutex draw_mutex_;
    Clock::time_point last_draw_{};
    bool drawn_ = false;
    std::uint64_t logged_done_ = 0;  // units done at the last plain line
};

}  // namespace fastrt
