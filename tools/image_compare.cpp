// fastrt_compare: RMSE and PSNR between two PNG images on their 8-bit codes, for comparing
// renders of other programs (fastrt itself has --reference). Prints one JSON object. libpng
// decodes each file by its own colour chunks to 8-bit sRGB (Tachyon's gAMA 1.0 linear codes
// included), so the codes compared are what a colour-managed viewer shows.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "common/image/image.h"
#include "common/image/image_io.h"
#include "common/image/image_metrics.h"

using namespace fastrt;

int main(int argc, char** argv) {
    CLI::App app{"RMSE and PSNR (8-bit codes, peak 255) of a test PNG against a reference PNG"};
    std::string test_path;
    std::string reference_path;
    app.add_option("test", test_path, "Test PNG")->required();
    app.add_option("reference", reference_path, "Reference PNG")->required();
    CLI11_PARSE(app, argc, argv);
    try {
        // Direct both ways: compare the sRGB codes libpng decoded, without a round trip.
        const Image test = read_png(test_path, DisplayEncoding::Direct);
        const Image reference = read_png(reference_path, DisplayEncoding::Direct);
        if (test.width != reference.width || test.height != reference.height) {
            throw std::runtime_error(test_path + " is " + std::to_string(test.width) + "x" +
                                     std::to_string(test.height) + ", " + reference_path + " is " +
                                     std::to_string(reference.width) + "x" +
                                     std::to_string(reference.height));
        }
        const ImageError e = compare_display8(test, reference, DisplayEncoding::Direct);
        if (std::isfinite(e.psnr_db)) {
            std::printf("{\"rmse\": %.9g, \"psnr_db\": %.6f}\n", e.rmse, e.psnr_db);
        } else {
            std::printf("{\"rmse\": %.9g, \"psnr_db\": null}\n", e.rmse);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fastrt_compare: %s\n", e.what());
        return 2;
    }
    return 0;
}
