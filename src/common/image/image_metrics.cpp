#include "common/image/image_metrics.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/image/image_io.h"

namespace fastrt {
namespace {

constexpr double kRelMseEpsilon = 0.01;

std::string size_text(const Image& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

void check_same_size(const Image& test, const Image& reference) {
    if (test.width != reference.width || test.height != reference.height) {
        throw std::invalid_argument("image sizes differ: " + size_text(test) + " vs " +
                                    size_text(reference));
    }
    const std::size_t expected = static_cast<std::size_t>(test.width) * test.height;
    if (test.pixels.size() != expected || reference.pixels.size() != expected) {
        throw std::invalid_argument("image pixel count does not match its size " + size_text(test));
    }
}

// Sums for one comparison; `scale` converts a value to the [0, 1] units of relative MSE.
struct Sums {
    double squared = 0.0;
    double relative = 0.0;
    std::size_t count = 0;

    void add(double t, double r, double scale) {
        const double d = t - r;
        squared += d * d;
        const double rs = r * scale;
        relative += (d * scale) * (d * scale) / (rs * rs + kRelMseEpsilon);
        ++count;
    }

    ImageError finish(double peak) const {
        ImageError e;
        if (count == 0) {
            e.psnr_db = std::numeric_limits<double>::infinity();
            return e;
        }
        e.rmse = std::sqrt(squared / static_cast<double>(count));
        e.relative_mse = relative / static_cast<double>(count);
        e.psnr_db = e.rmse == 0.0 ? std::numeric_limits<double>::infinity()
                                  : 20.0 * std::log10(peak / e.rmse);
        return e;
    }
};

}  // namespace

ImageError compare_linear(const Image& test, const Image& reference) {
    check_same_size(test, reference);
    Sums sums;
    for (std::size_t i = 0; i < test.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) sums.add(test.pixels[i][c], reference.pixels[i][c], 1.0);
    }
    return sums.finish(1.0);
}

ImageError compare_srgb8(const Image& test, const Image& reference) {
    return compare_display8(test, reference, DisplayEncoding::Srgb);
}

ImageError compare_display8(const Image& test, const Image& reference, DisplayEncoding encoding) {
    check_same_size(test, reference);
    Sums sums;
    for (std::size_t i = 0; i < test.pixels.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            sums.add(to_display8(test.pixels[i][c], encoding),
                     to_display8(reference.pixels[i][c], encoding), 1.0 / 255.0);
        }
    }
    return sums.finish(255.0);
}

double mean_luminance(const Image& image) {
    if (image.pixels.empty()) return 0.0;
    double sum = 0.0;
    for (const Vec3& p : image.pixels) {
        sum += 0.2126 * p.x + 0.7152 * p.y + 0.0722 * p.z;
    }
    return sum / static_cast<double>(image.pixels.size());
}

}  // namespace fastrt
