#include "common/image/image_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/image/image_io.h"

namespace fastrt {
namespace {

Image make_ramp(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            image.at(x, y) = Vec3(static_cast<float>(x) / static_cast<float>(w),
                                  static_cast<float>(y) / static_cast<float>(h), 0.3f);
        }
    }
    return image;
}

TEST(ImageMetrics, IdenticalImages) {
    const Image image = make_ramp(16, 8);
    for (const ImageError& e : {compare_linear(image, image), compare_srgb8(image, image)}) {
        EXPECT_EQ(e.rmse, 0.0);
        EXPECT_EQ(e.relative_mse, 0.0);
        EXPECT_EQ(e.psnr_db, std::numeric_limits<double>::infinity());
    }
}

TEST(ImageMetrics, ConstantOffsetOfOneTenth) {
    const Image reference = make_ramp(16, 8);
    Image test = reference;
    for (Vec3& p : test.pixels) p += Vec3(0.1f);
    const ImageError e = compare_linear(test, reference);
    EXPECT_NEAR(e.rmse, 0.1, 1e-6);
    EXPECT_NEAR(e.psnr_db, 20.0, 1e-4);
    // Symmetric in rmse and PSNR.
    EXPECT_NEAR(compare_linear(reference, test).rmse, 0.1, 1e-6);
}

TEST(ImageMetrics, RelativeMseUsesEpsilonOneHundredth) {
    // Reference 0: (0.1)^2 / (0 + 0.01) = 1.
    EXPECT_NEAR(compare_linear(Image(4, 4, Vec3(0.1f)), Image(4, 4)).relative_mse, 1.0, 1e-6);
    // Reference 1: (0.1)^2 / (1 + 0.01).
    EXPECT_NEAR(compare_linear(Image(4, 4, Vec3(1.1f)), Image(4, 4, Vec3(1.0f))).relative_mse,
                0.01 / 1.01, 1e-6);
    // Reference 1 in one channel only: the mean runs over all three channel values.
    EXPECT_NEAR(
        compare_linear(Image(2, 2, Vec3(2.0f, 0.0f, 0.0f)), Image(2, 2, Vec3(1.0f, 0.0f, 0.0f)))
            .relative_mse,
        (1.0 / 1.01) / 3.0, 1e-6);
}

TEST(ImageMetrics, Srgb8InCodeUnits) {
    const Image reference(8, 8, Vec3(srgb_to_linear(100.0f / 255.0f)));
    const Image test(8, 8, Vec3(srgb_to_linear(110.0f / 255.0f)));
    const ImageError e = compare_srgb8(test, reference);
    EXPECT_DOUBLE_EQ(e.rmse, 10.0);
    EXPECT_NEAR(e.psnr_db, 20.0 * std::log10(25.5), 1e-9);
    const double r = 100.0 / 255.0;
    EXPECT_NEAR(e.relative_mse, (10.0 / 255.0) * (10.0 / 255.0) / (r * r + 0.01), 1e-12);

    // Black against white: rmse 255, PSNR 0 dB.
    const ImageError extreme = compare_srgb8(Image(2, 3), Image(2, 3, Vec3(1.0f)));
    EXPECT_DOUBLE_EQ(extreme.rmse, 255.0);
    EXPECT_NEAR(extreme.psnr_db, 0.0, 1e-12);

    // Differences below half a code vanish in sRGB but not in linear.
    const Image close(8, 8, Vec3(srgb_to_linear(100.2f / 255.0f)));
    EXPECT_EQ(compare_srgb8(close, reference).rmse, 0.0);
    EXPECT_GT(compare_linear(close, reference).rmse, 0.0);
}

TEST(ImageMetrics, SizeMismatchThrows) {
    try {
        compare_linear(Image(64, 32), Image(32, 32));
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "image sizes differ: 64x32 vs 32x32");
    }
    EXPECT_THROW(compare_srgb8(Image(1, 2), Image(2, 1)), std::invalid_argument);
}

TEST(ImageMetrics, EmptyImagesCompareEqual) {
    const ImageError e = compare_linear(Image(), Image());
    EXPECT_EQ(e.rmse, 0.0);
    EXPECT_EQ(e.psnr_db, std::numeric_limits<double>::infinity());
}

TEST(ImageMetrics, MeanLuminanceRec709) {
    EXPECT_NEAR(mean_luminance(Image(3, 3, Vec3(1.0f))), 1.0, 1e-6);
    EXPECT_NEAR(mean_luminance(Image(3, 3, Vec3(1.0f, 0.0f, 0.0f))), 0.2126, 1e-7);
    EXPECT_NEAR(mean_luminance(Image(3, 3, Vec3(0.0f, 1.0f, 0.0f))), 0.7152, 1e-7);
    EXPECT_NEAR(mean_luminance(Image(3, 3, Vec3(0.0f, 0.0f, 1.0f))), 0.0722, 1e-7);
    Image half(2, 1);
    half.at(0, 0) = Vec3(1.0f);
    EXPECT_NEAR(mean_luminance(half), 0.5, 1e-7);
    EXPECT_EQ(mean_luminance(Image()), 0.0);
}

}  // namespace
}  // namespace fastrt
