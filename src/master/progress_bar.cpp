#include "master/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace fastrt {

ProgressBar::ProgressBar(std::uint64_t total, std::string unit, bool enabled,
                         std::uint64_t total_tiles)
    : total_(total),
      unit_(std::move(unit)),
      enabled_(enabled && isatty(STDERR_FILENO) == 1),
      total_tiles_(total_tiles) {}

void ProgressBar::advance(std::uint64_t units, std::uint64_t rays, std::uint64_t tiles) {
    tiles_.fetch_add(tiles, std::memory_order_relaxed);
    const std::uint64_t done = done_.fetch_add(units, std::memory_order_relaxed) + units;
    rays_.fetch_add(rays, std::memory_order_relaxed);
    if (!enabled_) return;
    std::unique_lock<std::mutex> lock(draw_mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;  // another thread is drawing; skip, never wait
    const auto now = Clock::now();
    if (drawn_ && now - last_draw_ < std::chrono::milliseconds(200) && done < total_) return;
    last_draw_ = now;
    draw();
}

void ProgressBar::draw() {
    constexpr int kWidth = 30;
    const std::uint64_t done = done_.load(std::memory_order_relaxed);
    const double fraction = total_ > 0 ? std::min(1.0, double(done) / double(total_)) : 1.0;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double left = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    const double mrays = elapsed > 0.0 ? double(rays_.load()) / elapsed * 1e-6 : 0.0;
    const int filled = static_cast<int>(fraction * kWidth);
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\r[%s] %5.1f%%", bar, 100.0 * fraction);
    if (total_tiles_ > 0) {
        std::fprintf(stderr, "  %llu/%llu tiles", static_cast<unsigned long long>(tiles_.load()),
                     static_cast<unsigned long long>(total_tiles_));
    } else {
        std::fprintf(stderr, "  %llu/%llu %s", static_cast<unsigned long long>(done),
                     static_cast<unsigned long long>(total_), unit_.c_str());
    }
    if (mrays > 0.0) std::fprintf(stderr, "  %.2f Mrays/s", mrays);
    std::fprintf(stderr, "  %.1fs elapsed  %.1fs left ", elapsed, left);
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::finish() {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(draw_mutex_);
    if (!drawn_) return;
    draw();
    std::fputc('\n', stderr);
    drawn_ = false;
}

}  // namespace fastrt
