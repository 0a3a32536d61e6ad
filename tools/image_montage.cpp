// fastrt_montage: lays PNG images out on a grid, each scaled (nearest pixel) to one cell
// height, for side-by-side comparisons in the docs. The 8-bit codes are copied, never
// re-encoded, so a Tachyon image and a fastrt image keep exactly the values their files hold.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/image/image.h"
#include "common/image/image_io.h"

using namespace fastrt;

int main(int argc, char** argv) {
    CLI::App app{"Lay PNG images out on a grid (row-major) for side-by-side comparisons"};
    std::string output;
    std::vector<std::string> inputs;
    int columns = 2;
    int cell_height = 256;
    int gap = 4;
    app.add_option("-o,--output", output, "Output PNG")->required();
    app.add_option("inputs", inputs, "Input PNGs, row by row")->required();
    app.add_option("--columns", columns, "Images per row")->check(CLI::Range(1, 64));
    app.add_option("--cell-height", cell_height, "Height of every cell in pixels")
        ->check(CLI::Range(8, 4096));
    app.add_option("--gap", gap, "White gap between cells in pixels")->check(CLI::Range(0, 64));
    CLI11_PARSE(app, argc, argv);

    try {
        // Direct both ways: the codes pass through unchanged.
        std::vector<Image> images;
        for (const std::string& path : inputs) {
            images.push_back(read_png(path, DisplayEncoding::Direct));
        }
        // Every cell is as wide as the widest image once scaled to the cell height.
        int cell_width = 1;
        for (const Image& im : images) {
            cell_width = std::max(cell_width, (im.width * cell_height + im.height - 1) / im.height);
        }
        const int count = static_cast<int>(images.size());
        const int rows = (count + columns - 1) / columns;
        const int cols = std::min(columns, count);
        Image out(cols * cell_width + (cols - 1) * gap, rows * cell_height + (rows - 1) * gap,
                  Vec3(1.0f));
        for (int i = 0; i < count; ++i) {
            const Image& im = images[static_cast<std::size_t>(i)];
            const int w = (im.width * cell_height + im.height - 1) / im.height;
            const int x0 = (i % columns) * (cell_width + gap) + (cell_width - w) / 2;
            const int y0 = (i / columns) * (cell_height + gap);
            for (int y = 0; y < cell_height; ++y) {
                const int sy = std::min(im.height - 1, y * im.height / cell_height);
                for (int x = 0; x < w; ++x) {
                    const int sx = std::min(im.width - 1, x * im.width / w);
                    out.at(x0 + x, y0 + y) = im.at(sx, sy);
                }
            }
        }
        write_png(out, output, DisplayEncoding::Direct);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fastrt_montage: %s\n", e.what());
        return 2;
    }
    return 0;
}
