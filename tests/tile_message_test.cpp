#include "mpi/tile_message.h"

#include <cstring>

#include <gtest/gtest.h>

namespace fastrt::mpi {
namespace {

TileResult sample_result() {
    TileResult r;
    r.tile = Tile{8, 16, 3, 2};
    for (std::size_t i = 0; i < r.tile.pixel_count(); ++i) {
        r.pixels.push_back(Vec3(0.25f * i, 1.0f / (i + 1), -float(i)));
        r.refined.push_back(static_cast<std::uint8_t>(i % 2));
    }
    r.stats.camera = 6;
    r.stats.shadow = 11;
    r.stats.refined_pixels = 3;
    return r;
}

TEST(TileMessage, RoundTripKeepsEveryPartAndTheHeader) {
    const TileResult r = sample_result();
    const std::vector<std::uint8_t> buf = pack_tile_message(42, r, 0.125);
    EXPECT_EQ(buf.size(), sizeof(protocol::ResultHeader) + 6 * (3 * sizeof(float) + 1));
    const TileMessage m = unpack_tile_message(buf.data(), buf.size());
    EXPECT_EQ(m.tile_id, 42);
    EXPECT_EQ(m.render_seconds, 0.125);
    EXPECT_EQ(m.result.tile.x0, 8);
    EXPECT_EQ(m.result.tile.y0, 16);
    EXPECT_EQ(m.result.tile.width, 3);
    EXPECT_EQ(m.result.tile.height, 2);
    EXPECT_EQ(m.result.stats.camera, 6u);
    EXPECT_EQ(m.result.stats.shadow, 11u);
    EXPECT_EQ(m.result.stats.refined_pixels, 3u);
    ASSERT_EQ(m.result.pixels.size(), r.pixels.size());
    EXPECT_EQ(std::memcmp(m.result.pixels.data(), r.pixels.data(), r.pixels.size() * sizeof(Vec3)),
              0);
    EXPECT_EQ(m.result.refined, r.refined);
}

TEST(TileMessage, SizeOfAHugeTileIsComputedWithoutPackingIt) {
    EXPECT_EQ(tile_message_bytes(Tile{0, 0, 3, 2}),
              pack_tile_message(0, sample_result(), 0.0).size());
    // The largest image (kMaxImagePixels) in one tile: over what one MPI call can carry.
    EXPECT_GT(tile_message_bytes(Tile{0, 0, 16384, 16384}), kMaxTileMessageBytes);
    EXPECT_LT(tile_message_bytes(Tile{0, 0, 4096, 4096}), kMaxTileMessageBytes);
}

TEST(TileMessage, EmptyTileRoundTrips) {
    TileResult r;
    r.tile = Tile{0, 0, 0, 5};
    const std::vector<std::uint8_t> buf = pack_tile_message(1, r, 0.0);
    const TileMessage m = unpack_tile_message(buf.data(), buf.size());
    EXPECT_EQ(m.result.tile.height, 5);
    EXPECT_TRUE(m.result.pixels.empty());
}

void expect_refused(const std::vector<std::uint8_t>& buf, const char* words) {
    try {
        unpack_tile_message(buf.data(), buf.size());
        ADD_FAILURE() << "accepted a message of " << buf.size() << " bytes";
    } catch (const TileMessageError& e) {
        EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
}

TEST(TileMessage, ShortOrMisSizedBuffersAreRefusedWithAClearError) {
    const std::vector<std::uint8_t> buf = pack_tile_message(7, sample_result(), 1.0);
    expect_refused({}, "short result message");
    expect_refused(std::vector<std::uint8_t>(buf.begin(), buf.begin() + 10), "short");
    expect_refused(std::vector<std::uint8_t>(buf.begin(), buf.end() - 1), "does not match");
    std::vector<std::uint8_t> longer = buf;
    longer.push_back(0);
    expect_refused(longer, "does not match its tile");
}

TEST(TileMessage, CorruptTileSizesAreRefusedNotTrusted) {
    std::vector<std::uint8_t> buf = pack_tile_message(7, sample_result(), 1.0);
    protocol::ResultHeader header;
    std::memcpy(&header, buf.data(), sizeof header);
    for (const Tile& bad : {Tile{0, 0, -3, -2}, Tile{0, 0, 1 << 30, 1 << 30}, Tile{0, 0, 3, 3}}) {
        header.tile = bad;
        std::memcpy(buf.data(), &header, sizeof header);
        expect_refused(buf, "does not match its tile");
    }
}

TEST(TileMessage, PartsThatDoNotFitTheTileAreNotPacked) {
    TileResult r = sample_result();
    r.refined.pop_back();
    EXPECT_THROW(pack_tile_message(1, r, 0.0), TileMessageError);
}

// A tile's PNG pieces as a worker sends them for rank 0's streamed PNG (40 rows: pieces of
// 16, 16 and 8 rows); any bytes will do here.
TileResult png_pieces_result() {
    TileResult r;
    r.tile = Tile{0, 32, 640, 40};
    for (std::uint32_t y = 0; y < 3; ++y) {
        r.png_pieces.push_back(PngPiece{5 + y, 1000 + y});
        for (std::uint32_t i = 0; i < 5 + y; ++i) r.png_bytes.push_back(std::uint8_t(i + 7 * y));
    }
    r.stats.camera = 9;
    return r;
}

TEST(TileMessage, PngPiecesRoundTripWithTheirHeader) {
    const TileResult r = png_pieces_result();
    const std::vector<std::uint8_t> buf = pack_tile_message(5, r, 0.5);
    EXPECT_EQ(buf.size(), sizeof(protocol::ResultHeader) + 3 * sizeof(PngPiece) + 18);
    EXPECT_LT(buf.size(), tile_message_bytes(r.tile));
    const TileMessage m = unpack_tile_message(buf.data(), buf.size());
    EXPECT_EQ(m.tile_id, 5);
    EXPECT_EQ(m.render_seconds, 0.5);
    EXPECT_EQ(m.result.tile.y0, 32);
    EXPECT_EQ(m.result.stats.camera, 9u);
    EXPECT_TRUE(m.result.pixels.empty());
    ASSERT_EQ(m.result.png_pieces.size(), 3u);
    for (std::size_t y = 0; y < 3; ++y) {
        EXPECT_EQ(m.result.png_pieces[y].bytes, r.png_pieces[y].bytes);
        EXPECT_EQ(m.result.png_pieces[y].adler, r.png_pieces[y].adler);
    }
    EXPECT_EQ(m.result.png_bytes, r.png_bytes);
}

TEST(TileMessage, PngPiecesThatDoNotAddUpAreRefused) {
    const std::vector<std::uint8_t> buf = pack_tile_message(5, png_pieces_result(), 0.5);
    expect_refused(std::vector<std::uint8_t>(buf.begin(), buf.end() - 1), "does not hold");
    std::vector<std::uint8_t> longer = buf;
    longer.push_back(0);
    expect_refused(longer, "bytes after its PNG pieces");
    protocol::ResultHeader header;
    std::memcpy(&header, buf.data(), sizeof header);
    for (const Tile& bad : {Tile{0, 0, 640, -1}, Tile{0, 0, 640, 1 << 30}}) {
        std::vector<std::uint8_t> copy = buf;
        header.tile = bad;
        std::memcpy(copy.data(), &header, sizeof header);
        expect_refused(copy, "does not match its tile");
    }
    // A row claiming more bytes than the message holds: no sum of sizes is trusted.
    std::vector<std::uint8_t> copy = buf;
    const PngPiece huge{0xffffffffu, 1};
    std::memcpy(copy.data() + sizeof header, &huge, sizeof huge);
    expect_refused(copy, "does not hold its PNG pieces");
    header.form = static_cast<protocol::ResultForm>(7);
    copy = buf;
    std::memcpy(copy.data(), &header, sizeof header);
    expect_refused(copy, "unknown form");
    TileResult uneven = png_pieces_result();
    uneven.png_bytes.pop_back();
    EXPECT_THROW(pack_tile_message(1, uneven, 0.0), TileMessageError);
}

}  // namespace
}  // namespace fastrt::mpi
