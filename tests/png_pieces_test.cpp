// PNG rows in independent pieces: whoever encodes which piece, in whatever order, the file is
// write_png's, a valid zlib stream (its Adler-32 included) that libpng decodes to the codes.
#include "common/image/png_pieces.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/render_job.h"
#include "common/image/image_io.h"
#include "common/image/row_assembler.h"
#include "file_bytes.h"
#include "temp_folder_test.h"
#include "test_images.h"

namespace fastrt {
namespace {

class PngPiecesTest : public testing::TempFolderTest {
  protected:
    PngPiecesTest() : TempFolderTest("fastrt_png_pieces_") {}
};

// A full-width band of `image` (whole pieces) encoded as a worker encodes it, with its own
// encoder.
TileResult encoded_band(const Image& image, int y0, int rows, PngOptions options = {}) {
    TileResult r;
    r.tile = Tile{0, y0, image.width, rows};
    PngPieceEncoder encoder(image.width, DisplayEncoding::Srgb, options);
    for (int y = y0; y < y0 + rows; ++y) {
        encoder.add_row(&image.at(0, y), r.png_bytes);
        if (encoder.rows_in_piece() == kPngPieceRows || y + 1 == y0 + rows) {
            r.png_pieces.push_back(encoder.end_piece(r.png_bytes));
        }
    }
    return r;
}

std::vector<TileResult> encoded_bands(const Image& image, int rows) {
    std::vector<TileResult> bands;
    for (const Tile& t : make_row_tiles(image.width, image.height, rows)) {
        bands.push_back(encoded_band(image, t.y0, t.height));
    }
    return bands;
}

// The IDAT chunks' data of a PNG file, concatenated.
std::string idat_of(const std::string& png) {
    std::string idat;
    for (std::size_t at = 8; at + 12 <= png.size();) {
        const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(png[i]); };
        const std::size_t n = (std::size_t{byte(at)} << 24) | (byte(at + 1) << 16) |
                              (byte(at + 2) << 8) | byte(at + 3);
        if (png.compare(at + 4, 4, "IDAT") == 0) idat += png.substr(at + 8, n);
        at += 12 + n;
    }
    return idat;
}

TEST_F(PngPiecesTest, RowsEncodedApartInAnyOrderGiveTheBytesOfWritePng) {
    // Bands of one and of two pieces, and a last piece of 5 rows.
    const Image image = testing::make_pattern(41, 85);
    write_png(image, file("whole.png"));
    std::vector<TileResult> bands = encoded_bands(image, 16);
    std::vector<TileResult> doubles = encoded_bands(image, 32);
    bands.insert(bands.end(), doubles.begin() + 1, doubles.begin() + 2);  // rows 32-63
    bands.erase(bands.begin() + 2, bands.begin() + 4);                    // for rows 32-63
    std::mt19937 shuffle(7);
    std::shuffle(bands.begin(), bands.end(), shuffle);
    {
        StagedOutputs outputs;
        StreamedPng png(file("pieces.png"), image.width, image.height);
        for (const TileResult& band : bands) png.add_tile(band);
        png.finish(outputs);
        outputs.commit();
    }
    EXPECT_EQ(testing::slurp(file("pieces.png")), testing::slurp(file("whole.png")));
    const Image back = read_png(file("pieces.png"));
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        ASSERT_EQ(to_srgb8(back.pixels[i].x), to_srgb8(image.pixels[i].x)) << i;
        ASSERT_EQ(to_srgb8(back.pixels[i].z), to_srgb8(image.pixels[i].z)) << i;
    }
}

// Decoded by zlib alone: the stream is the filtered rows, and its check value is right.
TEST_F(PngPiecesTest, TheStreamIsTheSubFilteredRowsWithTheirAdler32) {
    for (int level : {0, 1, 4, 9}) {
        // Rows of 75,001 bytes: each piece spans more than one IDAT chunk.
        const Image image = testing::make_pattern(25000, 3);
        write_png(image, file("wide.png"), DisplayEncoding::Srgb, PngOptions{level});
        const std::string idat = idat_of(testing::slurp(file("wide.png")));
        const std::size_t row_bytes = 1 + 3 * static_cast<std::size_t>(image.width);
        std::vector<std::uint8_t> raw(row_bytes * image.height);
        uLongf raw_size = static_cast<uLongf>(raw.size());
        ASSERT_EQ(uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()),
                             static_cast<uLong>(idat.size())),
                  Z_OK)
            << "level " << level;
        ASSERT_EQ(raw_size, raw.size());
        for (int y = 0; y < image.height; ++y) {
            const std::uint8_t* row = raw.data() + y * row_bytes;
            ASSERT_EQ(row[0], 1) << "Sub filter";
            for (int i = 0; i < 3 * image.width; ++i) {
                const Vec3& p = image.at(i / 3, y);
                const Vec3& left = image.at(std::max(0, i / 3 - 1), y);
                const float channel = i % 3 == 0 ? p.x : i % 3 == 1 ? p.y : p.z;
                const float before = i % 3 == 0 ? left.x : i % 3 == 1 ? left.y : left.z;
                const int want = (to_srgb8(channel) - (i >= 3 ? to_srgb8(before) : 0)) & 0xff;
                ASSERT_EQ(row[1 + i], want) << "level " << level << " row " << y << " byte " << i;
            }
        }
    }
}

TEST_F(PngPiecesTest, AnInterruptedFramesPreviewIsTheSameFromEitherKindOfTile) {
    const Image image = testing::make_pattern(16, 40);
    std::vector<TileResult> bands = encoded_bands(image, 16);  // rows 0-15, 16-31, 32-39
    {
        StreamedPng png(file("final.png"), image.width, image.height);
        png.add_tile(bands[0]);
        png.add_tile(bands[2]);  // held: row 16 is missing
        png.finish_as_preview(file("encoded.png"));
    }
    {
        StreamedPng png(file("final.png"), image.width, image.height);
        for (int band : {0, 2}) {
            TileResult r;
            r.tile = Tile{0, 16 * band, image.width, band == 0 ? 16 : 8};
            for (int y = r.tile.y0; y < r.tile.y0 + r.tile.height; ++y) {
                r.pixels.insert(r.pixels.end(), &image.at(0, y), &image.at(0, y) + image.width);
            }
            r.refined.assign(r.pixels.size(), 0);
            png.add_tile(r);
        }
        png.finish_as_preview(file("plain.png"));
    }
    EXPECT_FALSE(std::filesystem::exists(file("final.png")));
    const std::string encoded = testing::slurp(file("encoded.png"));
    EXPECT_FALSE(encoded.empty());
    EXPECT_EQ(encoded, testing::slurp(file("plain.png")));
    const Image preview = read_png(file("encoded.png"));
    EXPECT_EQ(preview.at(5, 20), Vec3(0.0f));  // row 20 never came
    EXPECT_EQ(to_srgb8(preview.at(5, 35).y), to_srgb8(image.at(5, 35).y));
}

TEST(PngPieceAssembler, RefusesTilesThatCannotBeRight) {
    const Image image = testing::make_pattern(8, 40);
    std::vector<TileResult> bands = encoded_bands(image, 16);
    int pieces_seen = 0;
    PngPieceAssembler pieces(8, 40, [&](const PngPiece&, const std::uint8_t*) { ++pieces_seen; });
    pieces.add_tile(bands[0]);
    EXPECT_EQ(pieces_seen, 1);
    EXPECT_EQ(pieces.rows_done(), 16);
    EXPECT_THROW(pieces.add_tile(bands[0]), std::logic_error);  // rows already handed on
    pieces.add_tile(bands[2]);
    EXPECT_EQ(pieces.tiles_held(), 1u);
    EXPECT_THROW(pieces.add_tile(bands[2]), std::logic_error);                     // held already
    EXPECT_THROW(pieces.add_tile(encoded_band(image, 16, 20)), std::logic_error);  // overlaps
    EXPECT_THROW(pieces.add_tile(encoded_band(image, 17, 15)), std::logic_error);  // not a cut
    TileResult narrow = bands[1];
    narrow.tile.width = 4;
    EXPECT_THROW(pieces.add_tile(narrow), std::logic_error);
    TileResult short_bytes = bands[1];
    short_bytes.png_bytes.pop_back();
    EXPECT_THROW(pieces.add_tile(short_bytes), std::logic_error);
    TileResult missing = bands[1];
    missing.png_pieces.pop_back();
    EXPECT_THROW(pieces.add_tile(missing), std::logic_error);
    EXPECT_EQ(pieces_seen, 1);
    pieces.add_tile(bands[1]);  // rows 16-31, then the held 32-39
    EXPECT_EQ(pieces_seen, 3);
    EXPECT_EQ(pieces.rows_done(), 40);
    EXPECT_THROW(PngPieceAssembler(0, 3, [](const PngPiece&, const std::uint8_t*) {}),
                 std::logic_error);
}

TEST_F(PngPiecesTest, OneFrameTakesOneKindOfTile) {
    const Image image = testing::make_pattern(8, 32);
    StreamedPng png(file("x.png"), 8, 32);
    png.add_tile(encoded_band(image, 0, 16));
    TileResult plain;
    plain.tile = Tile{0, 16, 8, 16};
    plain.pixels.assign(128, Vec3(0.5f));
    plain.refined.assign(128, 0);
    EXPECT_THROW(png.add_tile(plain), std::logic_error);
}

TEST(PngPieceEncoder, RefusesALevelOutsideZlibsAndAPieceOfNoRows) {
    EXPECT_THROW(PngPieceEncoder(4, DisplayEncoding::Srgb, PngOptions{10}), std::invalid_argument);
    EXPECT_THROW(PngPieceEncoder(4, DisplayEncoding::Srgb, PngOptions{-1}), std::invalid_argument);
    EXPECT_THROW(PngPieceEncoder(0), std::invalid_argument);
    PngPieceEncoder encoder(4);
    std::vector<std::uint8_t> out;
    EXPECT_THROW(encoder.end_piece(out), std::logic_error);
}

}  // namespace
}  // namespace fastrt
