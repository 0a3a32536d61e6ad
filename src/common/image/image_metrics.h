// Error metrics between a test image and a reference image, for regression tests and
// convergence studies. All sums are accumulated in double.
#pragma once

#include "common/image/image.h"

namespace fastrt {

struct ImageError {
    // sqrt(mean over all width*height*3 channel values of (test - reference)^2), in the units of
    // the comparison (linear radiance for compare_linear, 0..255 codes for compare_srgb8).
    double rmse = 0.0;
    // Relative MSE as in pbrt and Cycles ("relMSE"): mean over all channel values of
    // (test - reference)^2 / (reference^2 + 0.01). The epsilon 0.01 keeps dark pixels from
    // dominating. Values are in [0, 1] units for both comparisons (see compare_srgb8).
    double relative_mse = 0.0;
    // 20 * log10(peak / rmse) in decibels; +infinity when rmse == 0.
    double psnr_db = 0.0;
};

// Compares linear floats directly; PSNR peak 1.0. NaNs in either image give NaN results.
// Throws std::invalid_argument "image sizes differ: 64x32 vs 32x32" (test vs reference) when the
// sizes differ. Two empty images compare equal.
ImageError compare_linear(const Image& test, const Image& reference);

// Quantises both images with to_srgb8 (what write_png stores) and compares the 0..255 codes:
// rmse is in code units and the PSNR peak is 255. relative_mse is computed on code / 255 so that
// its epsilon means the same as in compare_linear. Same size rule as compare_linear.
ImageError compare_srgb8(const Image& test, const Image& reference);

// The same on the codes of another display encoding (compare_srgb8 is the Srgb case).
ImageError compare_display8(const Image& test, const Image& reference, DisplayEncoding encoding);

// Mean of Rec. 709 luminance 0.2126 R + 0.7152 G + 0.0722 B over all pixels; 0 for an empty image.
double mean_luminance(const Image& image);

}  // namespace fastrt
