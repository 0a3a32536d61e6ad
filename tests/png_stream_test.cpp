// Streaming the PNG while the frame renders: PngStreamWriter writes the bytes write_png writes
// and never leaves a partial file; RowAssembler hands rows on in order holding only one band.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/image/image_io.h"
#include "common/image/row_assembler.h"
#include "common/tile/tile.h"
#include "file_bytes.h"
#include "temp_folder_test.h"
#include "test_images.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

class PngStreamTest : public testing::TempFolderTest {
  protected:
    PngStreamTest() : TempFolderTest("fastrt_png_stream_") {}
};

// The shared pattern with a NaN in the middle: the streamed bytes must match write_png's for
// a NaN too.
Image make_pattern_with_nan(int w, int h) {
    Image image = testing::make_pattern(w, h);
    image.at(w / 2, h / 2).x = std::numeric_limits<float>::quiet_NaN();
    return image;
}

// The tiles of `image` cut as a render cuts them, with their pixels.
std::vector<TileResult> tiles_of(const Image& image, int rows, int cols) {
    std::vector<TileResult> results;
    for (const Tile& t : make_tiles(image.width, image.height, rows, cols)) {
        TileResult r;
        r.tile = t;
        for (int y = 0; y < t.height; ++y) {
            for (int x = 0; x < t.width; ++x) r.pixels.push_back(image.at(t.x0 + x, t.y0 + y));
        }
        r.refined.assign(t.pixel_count(), 0);
        results.push_back(r);
    }
    return results;
}

TEST_F(PngStreamTest, RowsStreamedGiveTheBytesOfWritePng) {
    const Image image = make_pattern_with_nan(37, 23);
    for (const DisplayEncoding encoding : {DisplayEncoding::Srgb, DisplayEncoding::Direct}) {
        fs::remove(file("streamed.png"));
        write_png(image, file("whole.png"), encoding);
        {
            PngStreamWriter out(file("streamed.png"), image.width, image.height, encoding);
            for (int y = 0; y < image.height; ++y) {
                EXPECT_FALSE(fs::exists(file("streamed.png")));  // untouched until finish()
                out.write_row(&image.at(0, y));
            }
            EXPECT_EQ(out.rows_written(), image.height);
            out.finish();
        }
        EXPECT_EQ(testing::slurp(file("streamed.png")), testing::slurp(file("whole.png")));
    }
    EXPECT_EQ(listing(), (std::set<std::string>{"whole.png", "streamed.png"}));
}

TEST_F(PngStreamTest, CompressionOptionsChangeTheFileNotThePixels) {
    const Image image = make_pattern_with_nan(64, 40);
    write_png(image, file("default.png"));
    const Image expected = read_png(file("default.png"));
    for (int level : {0, 1, 3, 6, 9}) {
        for (PngFilters filters : {PngFilters::None, PngFilters::Sub}) {
            const std::string path = file("l" + std::to_string(level) + ".png");
            write_png(image, path, DisplayEncoding::Srgb, PngOptions{level, filters});
            const Image got = read_png(path);
            ASSERT_EQ(got.pixels.size(), expected.pixels.size());
            for (std::size_t i = 0; i < got.pixels.size(); ++i) {
                ASSERT_EQ(got.pixels[i], expected.pixels[i]) << "level " << level << " pixel " << i;
            }
        }
    }
    EXPECT_THROW(write_png(image, file("bad.png"), DisplayEncoding::Srgb, PngOptions{10}),
                 ImageIoError);
    EXPECT_FALSE(fs::exists(file("bad.png")));
}

TEST_F(PngStreamTest, UnfinishedWriterLeavesNoFile) {
    const Image image = make_pattern_with_nan(16, 8);
    write_png(image, file("out.png"));  // an older image under the name stays as it was
    const std::string before = testing::slurp(file("out.png"));
    {
        PngStreamWriter out(file("out.png"), image.width, image.height);
        for (int y = 0; y < 3; ++y) out.write_row(&image.at(0, y));
        EXPECT_EQ(listing().size(), 2u);               // out.png and the temporary file
        EXPECT_THROW(out.finish(), std::logic_error);  // 3 of 8 rows
    }
    EXPECT_EQ(listing(), (std::set<std::string>{"out.png"}));
    EXPECT_EQ(testing::slurp(file("out.png")), before);

    PngStreamWriter out(file("new.png"), image.width, image.height);
    out.write_row(&image.at(0, 0));
    out.abandon();
    EXPECT_EQ(listing(), (std::set<std::string>{"out.png"}));
}

TEST_F(PngStreamTest, FinishAsWritesAnotherName) {
    const Image image = make_pattern_with_nan(9, 4);
    {
        PngStreamWriter out(file("out.png"), image.width, image.height);
        for (int y = 0; y < image.height; ++y) out.write_row(&image.at(0, y));
        out.finish_as(file("out.preview.png"));
    }
    write_png(image, file("whole.png"));
    EXPECT_EQ(listing(), (std::set<std::string>{"out.preview.png", "whole.png"}));
    EXPECT_EQ(testing::slurp(file("out.preview.png")), testing::slurp(file("whole.png")));
}

TEST_F(PngStreamTest, OpenErrorsNameThePath) {
    const std::string path = file("missing/x.png");
    try {
        PngStreamWriter out(path, 4, 4);
        FAIL() << "expected ImageIoError";
    } catch (const ImageIoError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": cannot write (No such file or directory)");
    }
    EXPECT_THROW(PngStreamWriter(file("empty.png"), 0, 4), ImageIoError);
    EXPECT_TRUE(listing().empty());
}

// A disk that fills in the middle of the image (here a file size limit, with SIGXFSZ ignored
// so that the write fails with EFBIG instead of killing the process).
TEST_F(PngStreamTest, WriteErrorMidwayThrowsAndLeavesNoFile) {
    Image image(256, 256);  // noise: compresses to well over the limit
    std::uint32_t state = 12345;
    for (Vec3& p : image.pixels) {
        for (int c = 0; c < 3; ++c) {
            state = state * 1664525u + 1013904223u;
            p[c] = static_cast<float>(state >> 8) / 16777216.0f;
        }
    }
    rlimit old{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
    auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old;
    small.rlim_cur = 16 * 1024;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    std::string message;
    int rows = 0;
    try {
        PngStreamWriter out(file("big.png"), image.width, image.height);
        for (; rows < image.height; ++rows) out.write_row(&image.at(0, rows));
        out.finish();
    } catch (const ImageIoError& e) {
        message = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, old_handler);
    EXPECT_EQ(message, file("big.png") + ": cannot write (File too large)");
    EXPECT_GT(rows, 0);  // it failed in the middle, not at the start
    EXPECT_TRUE(listing().empty());
}

TEST(RowAssembler, FullWidthBandsPassStraightThrough) {
    const Image image = make_pattern_with_nan(20, 13);
    std::vector<Vec3> got;
    RowAssembler rows(image.width, image.height,
                      [&](const Vec3* row) { got.insert(got.end(), row, row + image.width); });
    int band_end = 0;
    for (const TileResult& r : tiles_of(image, 4, 0)) {
        rows.add_tile(r);
        band_end += r.tile.height;
        EXPECT_EQ(rows.rows_done(), band_end);
        EXPECT_EQ(rows.rows_held(), 0u);
    }
    ASSERT_EQ(got.size(), image.pixels.size());
    EXPECT_EQ(std::memcmp(got.data(), image.pixels.data(), got.size() * sizeof(Vec3)), 0);
}

TEST(RowAssembler, NarrowTilesWaitForTheirBand) {
    const Image image = make_pattern_with_nan(23, 11);
    std::vector<Vec3> got;
    RowAssembler rows(image.width, image.height,
                      [&](const Vec3* row) { got.insert(got.end(), row, row + image.width); });
    std::size_t most_held = 0;
    for (const TileResult& r : tiles_of(image, 3, 5)) {
        rows.add_tile(r);
        most_held = std::max(most_held, rows.rows_held());
        // Rows are handed on only when their band's last tile (at the right edge) is in.
        EXPECT_EQ(rows.rows_done(),
                  r.tile.x0 + r.tile.width == image.width ? r.tile.y0 + r.tile.height : r.tile.y0);
    }
    EXPECT_EQ(most_held, 3u);  // one band
    ASSERT_EQ(got.size(), image.pixels.size());
    EXPECT_EQ(std::memcmp(got.data(), image.pixels.data(), got.size() * sizeof(Vec3)), 0);
}

TEST(RowAssembler, FlushPartialIsTheInterruptedFilm) {
    const Image image = make_pattern_with_nan(10, 9);
    std::vector<TileResult> tiles = tiles_of(image, 2, 4);  // 5 bands of 3 tiles
    std::vector<Vec3> got;
    RowAssembler rows(image.width, image.height,
                      [&](const Vec3* row) { got.insert(got.end(), row, row + image.width); });
    for (int i = 0; i < 4; ++i) rows.add_tile(tiles[static_cast<std::size_t>(i)]);  // 1 band + 1
    EXPECT_EQ(rows.rows_done(), 2);
    rows.flush_partial();
    EXPECT_EQ(rows.rows_done(), image.height);
    ASSERT_EQ(got.size(), image.pixels.size());
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const bool rendered = y < 2 || (y < 4 && x < 4);
            const Vec3 want = rendered ? image.at(x, y) : Vec3(0.0f);
            const Vec3& have = got[static_cast<std::size_t>(y * image.width + x)];
            EXPECT_EQ(std::memcmp(&have, &want, sizeof(Vec3)), 0) << x << "," << y;
        }
    }
}

TEST(RowAssembler, RefusesTilesThatCannotBeRight) {
    const Image image = make_pattern_with_nan(8, 8);
    const std::vector<TileResult> tiles = tiles_of(image, 4, 0);
    RowAssembler rows(8, 8, [](const Vec3*) {});
    rows.add_tile(tiles[0]);
    EXPECT_THROW(rows.add_tile(tiles[0]), std::logic_error);  // rows already handed on
    TileResult half = tiles_of(image, 4, 4)[2];               // (0, 4) 4x4
    rows.add_tile(half);
    EXPECT_THROW(rows.add_tile(tiles[1]), std::logic_error);  // overlaps the half
    TileResult outside = tiles[1];
    outside.tile.x0 = 2;
    EXPECT_THROW(rows.add_tile(outside), std::logic_error);
    EXPECT_THROW(RowAssembler(0, 3, [](const Vec3*) {}), std::logic_error);
}

}  // namespace
}  // namespace fastrt
