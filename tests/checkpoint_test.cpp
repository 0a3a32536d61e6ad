// The checkpoint file (invariant 6, docs/architecture.md): tiles read back bit-exact, a torn or
// corrupt record ends the readable part without losing the records before it, resume truncates and
// appends, and a checkpoint of another render is refused with one clear line. Also the resumed
// job's tiles (tiles_for_missing_rows).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "common/codec/checkpoint.h"
#include "common/tile/tile.h"
#include "wire_fields_compare.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 7;
constexpr int kHeight = 10;
constexpr std::uint64_t kFingerprint = 0x0123456789abcdefull;

// A tile whose pixels, mask and stats all depend on `seed`, with some awkward float values.
TileResult make_result(Tile tile, int seed) {
    TileResult r;
    r.tile = tile;
    for (std::size_t i = 0; i < tile.pixel_count(); ++i) {
        const float f = static_cast<float>(seed) + static_cast<float>(i) / 3.0f;
        r.pixels.push_back(Vec3(f, -f, i == 0 ? -0.0f : 1.0f / (f + 1.0f)));
        r.refined.push_back(static_cast<std::uint8_t>((i + seed) % 3 == 0));
    }
    r.pixels.back().x = std::numeric_limits<float>::denorm_min();
    r.stats.camera = 1 + seed;
    r.stats.corner = 2 + seed;
    r.stats.refinement = 3 + seed;
    r.stats.shadow = 4 + seed;
    r.stats.secondary = 5 + seed;
    r.stats.ambient_occlusion = 7 + seed;
    r.stats.shading_points = 6 + seed;
    r.stats.refined_pixels = 0xffffffffffffull + seed;
    return r;
}

const std::vector<TileResult>& three_tiles() {
    static const std::vector<TileResult> tiles = {make_result(Tile{0, 0, kWidth, 4}, 1),
                                                  make_result(Tile{0, 4, kWidth, 4}, 2),
                                                  make_result(Tile{0, 8, kWidth, 2}, 3)};
    return tiles;
}

std::vector<char> read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

void write_file(const std::string& path, const std::vector<char>& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Overwrites one byte in place.
void poke(const std::string& path, std::uint64_t offset, char byte) {
    std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(static_cast<std::streamoff>(offset));
    f.put(byte);
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const CheckpointError& e) {
        return e.what();
    }
    return "no error";
}

class Checkpoint : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("fastrt_ckpt_" + std::to_string(::getpid()) + "_" + info->name());
        fs::create_directories(dir_);
        path_ = (dir_ / "ck.bin").string();
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Writes the header and three tiles; sizes_[k] is the file size after k tiles.
    void write_three() {
        CheckpointWriter w = CheckpointWriter::create(path_, kFingerprint, kWidth, kHeight, "b1");
        sizes_.push_back(w.size());
        for (const TileResult& t : three_tiles()) {
            w.append(t);
            sizes_.push_back(w.size());
        }
    }

    fs::path dir_;
    std::string path_;
    std::vector<std::uint64_t> sizes_;
};

TEST_F(Checkpoint, RoundTripIsBitExact) {
    write_three();
    EXPECT_EQ(fs::file_size(path_), sizes_.back());
    const CheckpointContents c = read_checkpoint(path_);
    EXPECT_EQ(c.fingerprint, kFingerprint);
    EXPECT_EQ(c.width, kWidth);
    EXPECT_EQ(c.height, kHeight);
    EXPECT_EQ(c.build_id, "b1");
    EXPECT_EQ(c.valid_bytes, sizes_.back());
    EXPECT_FALSE(c.truncated_tail);
    ASSERT_EQ(c.tiles.size(), 3u);
    for (int i = 0; i < 3; ++i) wire::expect_same_fields(c.tiles[i], three_tiles()[i]);
    EXPECT_EQ(read_file(path_).size(), sizes_.back());
    EXPECT_EQ(std::string(read_file(path_).data(), 8), "FRTCKPT1");
}

TEST_F(Checkpoint, HeaderOnly) {
    CheckpointWriter::create(path_, kFingerprint, kWidth, kHeight, "");
    const CheckpointContents c = read_checkpoint(path_);
    EXPECT_TRUE(c.tiles.empty());
    EXPECT_FALSE(c.truncated_tail);
    EXPECT_EQ(c.build_id, "");
    EXPECT_EQ(c.valid_bytes, fs::file_size(path_));
}

TEST_F(Checkpoint, TruncationInsideLastRecordKeepsTheOthers) {
    write_three();
    // Every cut from just before the end down to the end of the second record.
    for (std::uint64_t n = sizes_[3] - 1; n + 1 > sizes_[2]; --n) {
        fs::resize_file(path_, n);
        const CheckpointContents c = read_checkpoint(path_);
        ASSERT_EQ(c.tiles.size(), 2u) << "cut at " << n;
        EXPECT_EQ(c.valid_bytes, sizes_[2]);
        EXPECT_EQ(c.truncated_tail, n > sizes_[2]) << "cut at " << n;
        wire::expect_same_fields(c.tiles[1], three_tiles()[1]);
    }
}

TEST_F(Checkpoint, CorruptRecordDropsItAndLaterOnes) {
    write_three();
    const std::vector<char> full = read_file(path_);
    for (std::uint64_t off = sizes_[1]; off < sizes_[2]; ++off) {
        poke(path_, off, static_cast<char>(full[off] ^ 0x5a));
        const CheckpointContents c = read_checkpoint(path_);
        ASSERT_EQ(c.tiles.size(), 1u) << "flip at " << off;
        EXPECT_EQ(c.valid_bytes, sizes_[1]);
        EXPECT_TRUE(c.truncated_tail);
        poke(path_, off, full[off]);
    }
    EXPECT_EQ(read_checkpoint(path_).tiles.size(), 3u);
}

TEST_F(Checkpoint, TileOutsideTheImageIsCorrupt) {
    CheckpointWriter w = CheckpointWriter::create(path_, kFingerprint, kWidth, kHeight, "b1");
    w.append(three_tiles()[0]);
    const std::uint64_t good = w.size();
    w.append(make_result(Tile{0, 8, kWidth, 4}, 9));  // rows 8..11 of a 10-row image
    w.append(three_tiles()[1]);
    w.close();
    const CheckpointContents c = read_checkpoint(path_);
    EXPECT_EQ(c.tiles.size(), 1u);
    EXPECT_EQ(c.valid_bytes, good);
    EXPECT_TRUE(c.truncated_tail);
}

TEST_F(Checkpoint, ResumeTruncatesTornRecordAndAppends) {
    write_three();
    // A kill -9 in the middle of writing the third record.
    fs::resize_file(path_, sizes_[2] + 17);
    const CheckpointContents before = read_checkpoint(path_);
    ASSERT_EQ(before.tiles.size(), 2u);
    ASSERT_TRUE(before.truncated_tail);
    {
        CheckpointWriter w = CheckpointWriter::resume(path_, before.valid_bytes);
        EXPECT_EQ(fs::file_size(path_), sizes_[2]);
        EXPECT_EQ(w.size(), sizes_[2]);
        w.append(three_tiles()[2]);
        w.sync();
        EXPECT_EQ(w.size(), sizes_[3]);
    }
    const CheckpointContents after = read_checkpoint(path_);
    EXPECT_FALSE(after.truncated_tail);
    EXPECT_EQ(after.valid_bytes, sizes_[3]);
    ASSERT_EQ(after.tiles.size(), 3u);
    for (int i = 0; i < 3; ++i) wire::expect_same_fields(after.tiles[i], three_tiles()[i]);
}

TEST_F(Checkpoint, ResumeBeyondTheEndIsRefused) {
    write_three();
    EXPECT_EQ(error_of([&] { CheckpointWriter::resume(path_, sizes_[3] + 1); }),
              path_ + ": checkpoint is " + std::to_string(sizes_[3]) + " bytes, shorter than the " +
                  std::to_string(sizes_[3] + 1) + " valid bytes to resume from");
    EXPECT_EQ(fs::file_size(path_), sizes_[3]);
}

TEST_F(Checkpoint, WriterIsMovable) {
    CheckpointWriter a = CheckpointWriter::create(path_, kFingerprint, kWidth, kHeight, "b1");
    CheckpointWriter b = std::move(a);
    b.append(three_tiles()[0]);
    CheckpointWriter c = CheckpointWriter::create((dir_ / "other.bin").string(), 1, 1, 1, "x");
    c = std::move(b);
    c.append(three_tiles()[1]);
    c.close();
    EXPECT_EQ(read_checkpoint(path_).tiles.size(), 2u);
}

TEST_F(Checkpoint, MismatchedPixelCountIsRefused) {
    CheckpointWriter w = CheckpointWriter::create(path_, kFingerprint, kWidth, kHeight, "b1");
    TileResult r = three_tiles()[0];
    r.refined.pop_back();
    EXPECT_EQ(error_of([&] { w.append(r); }),
              path_ + ": tile at row 0 has 28 pixels and 27 mask bytes, expected 28");
}

TEST_F(Checkpoint, MismatchMessages) {
    write_three();
    const CheckpointContents c = read_checkpoint(path_);
    EXPECT_EQ(error_of([&] {
                  check_checkpoint_matches(c, "ck.bin", kFingerprint, kWidth, kHeight, "b1");
              }),
              "no error");
    EXPECT_EQ(
        error_of([&] { check_checkpoint_matches(c, "ck.bin", 0xabc, kWidth, kHeight, "b1"); }),
        "ck.bin: checkpoint was made for another scene or other settings (fingerprint "
        "0x0123456789abcdef, this render 0x0000000000000abc); delete it or render without "
        "--resume");
    EXPECT_EQ(
        error_of([&] { check_checkpoint_matches(c, "ck.bin", 0xabc, kWidth, kHeight, "b2"); }),
        "ck.bin: checkpoint was written by another build (b1), this is b2; delete it or "
        "render without --resume");
    EXPECT_EQ(error_of([&] { check_checkpoint_matches(c, "ck.bin", 0xabc, 8, kHeight, "b1"); }),
              "ck.bin: checkpoint was made for a 7x10 image, this render is 8x10; delete it or "
              "render without --resume");
}

TEST_F(Checkpoint, NotACheckpoint) {
    const std::string text = (dir_ / "text.bin").string();
    write_file(text, {'h', 'e', 'l', 'l', 'o'});
    EXPECT_EQ(error_of([&] { read_checkpoint(text); }), text + ": not a fastrt checkpoint");
    write_file(text, {});
    EXPECT_EQ(error_of([&] { read_checkpoint(text); }), text + ": not a fastrt checkpoint");
    std::vector<char> long_text(200, 'x');
    write_file(text, long_text);
    EXPECT_EQ(error_of([&] { read_checkpoint(text); }), text + ": not a fastrt checkpoint");

    const std::string missing = (dir_ / "missing.bin").string();
    EXPECT_EQ(error_of([&] { read_checkpoint(missing); }),
              missing + ": cannot open checkpoint (No such file or directory)");
}

TEST_F(Checkpoint, CorruptHeaderIsRefused) {
    write_three();
    std::vector<char> bytes = read_file(path_);
    const std::vector<char> good = bytes;
    bytes[8 + 4 + 8 + 4 + 4 + 4] ^= 1;  // first byte of the build id
    write_file(path_, bytes);
    EXPECT_EQ(error_of([&] { read_checkpoint(path_); }),
              path_ + ": not a fastrt checkpoint (corrupt header)");

    bytes = good;
    bytes[8] = 1;  // format version (1: before RayStats::ambient_occlusion)
    write_file(path_, bytes);
    EXPECT_EQ(error_of([&] { read_checkpoint(path_); }),
              path_ + ": checkpoint format version 1, this build reads version 2");

    bytes = good;
    bytes.resize(8 + 4 + 8 + 4 + 4 + 4 + 1);  // header cut inside the build id
    write_file(path_, bytes);
    EXPECT_EQ(error_of([&] { read_checkpoint(path_); }), path_ + ": not a fastrt checkpoint");
}

TEST_F(Checkpoint, CreateInMissingFolderFails) {
    const std::string p = (dir_ / "no" / "ck.bin").string();
    EXPECT_EQ(error_of([&] { CheckpointWriter::create(p, 1, 1, 1, "b"); }),
              p + ": cannot create checkpoint (No such file or directory)");
}

// ---- the tiles a resumed job renders ----

TEST(TileMissingRows, NothingDoneIsMakeRowTiles) {
    for (int rows : {1, 3, 4, 16, 100}) {
        const std::vector<Tile> a = tiles_for_missing_rows(kWidth, 23, rows, {});
        const std::vector<Tile> b = make_row_tiles(kWidth, 23, rows);
        ASSERT_EQ(a.size(), b.size()) << rows;
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i].x0, b[i].x0);
            EXPECT_EQ(a[i].y0, b[i].y0);
            EXPECT_EQ(a[i].width, b[i].width);
            EXPECT_EQ(a[i].height, b[i].height);
        }
    }
}

TEST(TileMissingRows, DoneBandsOfAnotherHeight) {
    const int height = 23;
    // A first run with 5-row bands finished bands 0, 2 and 4 (rows 0-4, 10-14, 20-22).
    const std::vector<Tile> all = make_row_tiles(kWidth, height, 5);
    const std::vector<Tile> done = {all[4], all[0], all[2]};  // arrival order, not row order
    for (int rows : {1, 2, 3, 4, 7}) {
        SCOPED_TRACE("rows " + std::to_string(rows));
        const std::vector<Tile> todo = tiles_for_missing_rows(kWidth, height, rows, done);
        std::vector<int> cover(height, 0);
        for (const Tile& t : done) {
            for (int y = t.y0; y < t.y0 + t.height; ++y) ++cover[y];
        }
        int prev_end = 0;
        for (const Tile& t : todo) {
            EXPECT_EQ(t.x0, 0);
            EXPECT_EQ(t.width, kWidth);
            EXPECT_GE(t.height, 1);
            EXPECT_LE(t.height, rows);
            EXPECT_GE(t.y0, prev_end);  // top to bottom
            prev_end = t.y0 + t.height;
            for (int y = t.y0; y < t.y0 + t.height; ++y) ++cover[y];
        }
        for (int y = 0; y < height; ++y) EXPECT_EQ(cover[y], 1) << "row " << y;
    }
    // Rows 5-9 and 15-19 in bands of at most 3: 5-7, 8-9, 15-17, 18-19.
    const std::vector<Tile> todo = tiles_for_missing_rows(kWidth, height, 3, done);
    ASSERT_EQ(todo.size(), 4u);
    EXPECT_EQ(todo[0].y0, 5);
    EXPECT_EQ(todo[0].height, 3);
    EXPECT_EQ(todo[1].y0, 8);
    EXPECT_EQ(todo[1].height, 2);
    EXPECT_EQ(todo[2].y0, 15);
    EXPECT_EQ(todo[3].y0, 18);
    EXPECT_EQ(todo[3].height, 2);
}

TEST(TileMissingRows, AllDoneIsEmpty) {
    EXPECT_TRUE(tiles_for_missing_rows(kWidth, 23, 4, make_row_tiles(kWidth, 23, 6)).empty());
    EXPECT_TRUE(tiles_for_missing_rows(kWidth, 0, 4, {}).empty());
}

TEST(TileMissingRows, PartialWidthTilesDoNotCount) {
    const std::vector<Tile> todo =
        tiles_for_missing_rows(kWidth, 4, 4, {Tile{0, 0, kWidth - 1, 4}});
    ASSERT_EQ(todo.size(), 1u);
    EXPECT_EQ(todo[0].height, 4);
}

TEST(TileMissingRows, RowsCoveredClipsToTheImage) {
    const std::vector<std::uint8_t> c =
        rows_covered(6, {Tile{0, -2, kWidth, 3}, Tile{0, 4, kWidth, 10}, Tile{0, 2, kWidth, 0}});
    EXPECT_EQ(c, (std::vector<std::uint8_t>{1, 0, 0, 0, 1, 1}));
}

}  // namespace
}  // namespace fastrt
