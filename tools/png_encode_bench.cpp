// fastrt_png_bench: CPU seconds and file size of write_png for each zlib level and filter
// choice, on a linear float image (an EXR from fastrt --exr). Behind the PNG defaults in
// common/image/image_io.h; docs/results.md ("PNG encoding") has the numbers.
//
//     build/fastrt_png_bench balls.exr /tmp/scratch.png [--repeats 7]
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/image/image_io.h"

using namespace fastrt;

namespace {

double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The median CPU seconds of `repeats` calls of fn (CPU time, not wall: steadier on a shared
// machine; it leaves out the wait for fsync).
template <typename Fn>
double median_cpu_seconds(int repeats, Fn&& fn) {
    std::vector<double> t;
    for (int i = 0; i < repeats; ++i) {
        const double t0 = cpu_seconds();
        fn();
        t.push_back(cpu_seconds() - t0);
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"CPU time and size of PNG writes per zlib level and filter choice"};
    std::string input;
    std::string scratch;
    int repeats = 7;
    app.add_option("image", input, "Linear float image (.exr)")->required();
    app.add_option("scratch", scratch, "PNG path to write (overwritten)")->required();
    app.add_option("--repeats", repeats, "Runs per setting (the median is printed)")
        ->check(CLI::Range(1, 101));
    CLI11_PARSE(app, argc, argv);
    try {
        const Image image = read_image(input);
        unsigned sink = 0;
        const double convert = median_cpu_seconds(repeats, [&] {
            for (const Vec3& p : image.pixels)
                sink += to_srgb8(p.x) + to_srgb8(p.y) + to_srgb8(p.z);
        });
        std::printf("%dx%d; sRGB conversion alone %.1f ms (%u)\n", image.width, image.height,
                    convert * 1e3, sink & 1u);
        const struct {
            PngFilters filters;
            const char* name;
        } choices[] = {{PngFilters::None, "none"}, {PngFilters::Sub, "sub"}};
        std::printf("level filters  cpu_ms     bytes\n");
        for (int level = 0; level <= 9; ++level) {
            for (const auto& c : choices) {
                const PngOptions options{level, c.filters};
                const double s = median_cpu_seconds(
                    repeats, [&] { write_png(image, scratch, DisplayEncoding::Srgb, options); });
                std::printf("%5d %-7s %7.1f %9ju\n", level, c.name, s * 1e3,
                            static_cast<std::uintmax_t>(std::filesystem::file_size(scratch)));
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fastrt_png_bench: %s\n", e.what());
        return 2;
    }
    return 0;
}
