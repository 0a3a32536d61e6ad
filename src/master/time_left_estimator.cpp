#include "master/time_left_estimator.h"

#include <algorithm>

namespace fastrt {

TimeLeftEstimator::TimeLeftEstimator(int height, const std::vector<Tile>& todo, int bands)
    : height_(std::max(1, height)) {
    const int count = std::clamp(bands, 1, height_);
    rows_per_band_ = (height_ + count - 1) / count;
    bands_.resize(static_cast<std::size_t>((height_ + rows_per_band_ - 1) / rows_per_band_));
    for (const Tile& t : todo) {
        for (int y = std::max(0, t.y0); y < std::min(height_, t.y0 + t.height); ++y) {
            bands_[static_cast<std::size_t>(band_of_row(y))].todo_pixels += t.width;
        }
    }
}

int TimeLeftEstimator::band_of_row(int y) const {
    return std::clamp(y, 0, height_ - 1) / rows_per_band_;
}

void TimeLeftEstimator::add(const Tile& tile, double seconds) {
    const int y_begin = std::max(0, tile.y0);
    const int y_end = std::min(height_, tile.y0 + tile.height);
    if (y_end <= y_begin || tile.width <= 0) return;
    // Unknown seconds weigh every pixel as one unit, so the estimate degrades to a pixel count.
    const double cost = seconds > 0.0 ? seconds : 0.0;
    const double per_row = cost / (y_end - y_begin);
    for (int y = y_begin; y < y_end; ++y) {
        Band& b = bands_[static_cast<std::size_t>(band_of_row(y))];
        b.done_pixels += tile.width;
        b.done_seconds += per_row;
    }
    done_pixels_ += static_cast<double>(tile.width) * (y_end - y_begin);
    done_seconds_ += cost;
}

double TimeLeftEstimator::cost_per_pixel(int b) const {
    const auto density = [this](const Band& band) {
        return done_seconds_ > 0.0 ? band.done_seconds / band.done_pixels : 1.0;
    };
    const int n = static_cast<int>(bands_.size());
    for (int d = 0; d < n; ++d) {
        // The nearer band wins; two at the same distance are averaged.
        double sum = 0;
        int found = 0;
        for (const int i : {b - d, b + d}) {
            if (i < 0 || i >= n || (d == 0 && found > 0)) continue;
            const Band& band = bands_[static_cast<std::size_t>(i)];
            if (band.done_pixels > 0) {
                sum += density(band);
                ++found;
            }
        }
        if (found > 0) return sum / found;
    }
    return 0.0;
}

double TimeLeftEstimator::predicted_cost_left() const {
    double left = 0;
    for (std::size_t b = 0; b < bands_.size(); ++b) {
        const double pixels = bands_[b].todo_pixels - bands_[b].done_pixels;
        if (pixels > 0) left += pixels * cost_per_pixel(static_cast<int>(b));
    }
    return left;
}

double TimeLeftEstimator::seconds_left(double elapsed_seconds) const {
    if (done_pixels_ <= 0) return 0.0;
    const double done_cost = done_seconds_ > 0.0 ? done_seconds_ : done_pixels_;
    return elapsed_seconds * predicted_cost_left() / done_cost;
}

}  // namespace fastrt
