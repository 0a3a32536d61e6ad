#include "master/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace fastrt {

ProgressBar::ProgressBar(std::uint64_t total, std::string unit, ProgressDisplay display,
                         std::uint64_t total_tiles, std::optional<TimeLeftEstimator> estimator)
    : total_(total),
      unit_(std::move(unit)),
      display_(std::move(display)),
      style_(!display_.enabled            ? Style::kNone
             : isatty(STDERR_FILENO) == 1 ? Style::kBar
                                          : Style::kLog),
      total_tiles_(total_tiles),
      estimator_(std::move(estimator)) {}

void ProgressBar::advance(std::uint64_t units, std::uint64_t rays, std::uint64_t tiles) {
    tiles_.fetch_add(tiles, std::memory_order_relaxed);
    const std::uint64_t done = done_.fetch_add(units, std::memory_order_relaxed) + units;
    rays_.fetch_add(rays, std::memory_order_relaxed);
    show(done);
}

void ProgressBar::tile_done(const Tile& tile, double seconds, std::uint64_t rays) {
    if (estimator_) {
        std::lock_guard<std::mutex> lock(estimate_mutex_);
        estimator_->add(tile, seconds);
    }
    advance(tile.pixel_count(), rays, 1);
}

void ProgressBar::show(std::uint64_t done) {
    if (style_ == Style::kNone) return;
    std::unique_lock<std::mutex> lock(draw_mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;  // another thread is drawing; skip, never wait
    const auto now = Clock::now();
    if (style_ == Style::kBar) {
        if (drawn_ && now - last_draw_ < std::chrono::milliseconds(200) && done < total_) return;
        last_draw_ = now;
        draw_bar();
        return;
    }
    const auto since = now - (drawn_ ? last_draw_ : start_);
    const bool one_percent_more = (done - std::min(done, logged_done_)) * 100 >= total_;
    if (std::chrono::duration<double>(since).count() < display_.log_every_seconds ||
        !one_percent_more || done >= total_) {
        return;  // the last line is finish()'s
    }
    last_draw_ = now;
    print_line();
}

double ProgressBar::seconds_left(double elapsed) {
    const std::uint64_t done = done_.load(std::memory_order_relaxed);
    if (estimator_) {
        std::lock_guard<std::mutex> lock(estimate_mutex_);
        return estimator_->seconds_left(elapsed);
    }
    const double fraction = total_ > 0 ? std::min(1.0, double(done) / double(total_)) : 1.0;
    return fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
}

double ProgressBar::movie_seconds_left(double elapsed, double left) const {
    const MovieProgress& m = display_.movie;
    const double each = m.frame_cost_seconds >= 0.0 ? m.frame_cost_seconds : elapsed + left;
    return left + m.frames_after * each;
}

void ProgressBar::draw_bar() {
    constexpr int kWidth = 30;
    const std::uint64_t done = done_.load(std::memory_order_relaxed);
    const double fraction = total_ > 0 ? std::min(1.0, double(done) / double(total_)) : 1.0;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double left = seconds_left(elapsed);
    const double mrays = elapsed > 0.0 ? double(rays_.load()) / elapsed * 1e-6 : 0.0;
    const int filled = static_cast<int>(fraction * kWidth);
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\r");
    if (!display_.movie.frame_text.empty()) {
        std::fprintf(stderr, "%s ", display_.movie.frame_text.c_str());
    }
    std::fprintf(stderr, "[%s] %5.1f%%", bar, 100.0 * fraction);
    if (total_tiles_ > 0) {
        std::fprintf(stderr, "  %llu/%llu tiles", static_cast<unsigned long long>(tiles_.load()),
                     static_cast<unsigned long long>(total_tiles_));
    } else {
        std::fprintf(stderr, "  %llu/%llu %s", static_cast<unsigned long long>(done),
                     static_cast<unsigned long long>(total_), unit_.c_str());
    }
    if (mrays > 0.0) std::fprintf(stderr, "  %.2f Mrays/s", mrays);
    std::fprintf(stderr, "  %.1fs elapsed  %.1fs left ", elapsed, left);
    if (!display_.movie.frame_text.empty()) {
        std::fprintf(stderr, " movie %.1fs left ", movie_seconds_left(elapsed, left));
    }
    std::fflush(stderr);
    drawn_ = true;
}

// "fastrt: 25.0% done, 12/48 tiles, 3.21 Mrays/s, 4.2 s elapsed, 12.6 s left": one whole
// line per write, so that lines of other processes in the same log do not split it.
void ProgressBar::print_line() {
    const std::uint64_t done = done_.load(std::memory_order_relaxed);
    const double fraction = total_ > 0 ? std::min(1.0, double(done) / double(total_)) : 1.0;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double left = done >= total_ ? 0.0 : seconds_left(elapsed);
    const double mrays = elapsed > 0.0 ? double(rays_.load()) / elapsed * 1e-6 : 0.0;
    const unsigned long long count = total_tiles_ > 0 ? tiles_.load() : done;
    const unsigned long long of = total_tiles_ > 0 ? total_tiles_ : total_;
    const char* what = total_tiles_ > 0 ? "tiles" : unit_.c_str();
    const MovieProgress& movie = display_.movie;
    const std::string frame = movie.frame_text.empty() ? "" : movie.frame_text + ", ";
    char tail[64] = "";
    if (!movie.frame_text.empty()) {
        std::snprintf(tail, sizeof tail, ", movie %.1f s left", movie_seconds_left(elapsed, left));
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s: %s%.1f%% done, %llu/%llu %s, %.2f Mrays/s, %.1f s elapsed, %.1f s left%s\n",
                  display_.program.c_str(), frame.c_str(), 100.0 * fraction, count, of, what, mrays,
                  elapsed, left, tail);
    std::fputs(line, stderr);
    std::fflush(stderr);
    drawn_ = true;
    logged_done_ = done;
}

void ProgressBar::finish() {
    if (style_ == Style::kNone) return;
    std::lock_guard<std::mutex> lock(draw_mutex_);
    if (!drawn_) return;
    if (style_ == Style::kBar) {
        draw_bar();
        std::fputc('\n', stderr);
    } else if (done_.load(std::memory_order_relaxed) != logged_done_) {
        print_line();
    }
    drawn_ = false;
}

}  // namespace fastrt
