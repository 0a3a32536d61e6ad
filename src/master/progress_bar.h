// A one-line progress bar on stderr, shown only when stderr is a terminal: fraction done,
// units done (pixels or tiles), rays per second and time left. `advance` is thread-safe and
// cheap: render threads may call it, and at most one of them redraws at a time.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace fastrt {

class ProgressBar {
  public:
    // `total_tiles` > 0 adds a "tiles done/total" count beside the units.
    ProgressBar(std::uint64_t total, std::string unit, bool enabled, std::uint64_t total_tiles = 0);
    ~ProgressBar() { finish(); }

    // `units` more done (of `total`), having traced `rays` more rays.
    void advance(std::uint64_t units, std::uint64_t rays = 0, std::uint64_t tiles = 0);
    void finish();

  private:
    void draw();

    using Clock = std::chrono::steady_clock;
    const std::uint64_t total_;
    const std::string unit_;
    const bool enabled_;
    const Clock::time_point start_ = Clock::now();
    std::atomic<std::uint64_t> done_{0};
    std::atomic<std::uint64_t> rays_{0};
    const std::uint64_t total_tiles_;
    std::atomic<std::uint64_t> tiles_{0};
    std::mutex draw_mutex_;
    Clock::time_point last_draw_{};
    bool drawn_ = false;
};

}  // namespace fastrt
