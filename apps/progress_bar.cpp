#include "progress_bar.h"

#include <unistd.h>

#include <algorithm>

namespace fastrt {

ProgressBar::ProgressBar(std::uint64_t total, bool enabled)
    : total_(total), enabled_(enabled && isatty(STDERR_FILENO) == 1) {}

void ProgressBar::advance(std::uint64_t n) {
    const std::uint64_t done = done_.fetch_add(n, std::memory_order_relaxed) + n;
    if (!enabled_) return;
    std::unique_lock<std::mutex> lock(draw_mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;  // another thread is drawing; skip, never wait
    const auto now = Clock::now();
    if (drawn_ && now - last_draw_ < std::chrono::milliseconds(200) && done < total_) return;
    last_draw_ = now;
    draw(done);
}

void ProgressBar::draw(std::uint64_t done) {
    constexpr int kWidth = 40;
    const double fraction = total_ > 0 ? std::min(1.0, double(done) / double(total_)) : 1.0;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double left = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    const int filled = static_cast<int>(fraction * kWidth);
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\r[%s] %5.1f%%  %6.1fs elapsed  %6.1fs left", bar, 100.0 * fraction,
                 elapsed, left);
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::finish() {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(draw_mutex_);
    if (!drawn_) return;
    draw(done_.load());
    std::fputc('\n', stderr);
    drawn_ = false;
}

}  // namespace fastrt
