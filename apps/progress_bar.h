// A one-line progress bar on stderr, shown only when stderr is a terminal. `advance` is
// thread-safe and cheap: render threads call it, and at most one of them redraws at a time.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>

namespace fastrt {

class ProgressBar {
public:
    ProgressBar(std::uint64_t total, bool enabled);
    ~ProgressBar() { finish(); }

    void advance(std::uint64_t n);
    void finish();

private:
    void draw(std::uint64_t done);

    using Clock = std::chrono::steady_clock;
    const std::uint64_t total_;
    const bool enabled_;
    const Clock::time_point start_ = Clock::now();
    std::atomic<std::uint64_t> done_{0};
    std::mutex draw_mutex_;
    Clock::time_point last_draw_{};
    bool drawn_ = false;
};

}  // namespace fastrt
