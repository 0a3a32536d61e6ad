#include "mpi/chunk_plan.h"

#include <climits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace fastrt::mpi {
namespace {

std::vector<Chunk> chunks_of(const ChunkPlan& plan) {
    std::vector<Chunk> out;
    for (std::uint64_t i = 0; i < plan.count(); ++i) out.push_back(plan.chunk(i));
    return out;
}

TEST(ChunkPlan, SevenBytesOverAHundredEndsWithAPartialChunk) {
    const ChunkPlan plan(100, 7);
    ASSERT_EQ(plan.count(), 15u);
    const std::vector<Chunk> chunks = chunks_of(plan);
    std::uint64_t covered = 0;
    for (std::size_t i = 0; i < chunks.size(); ++i) {
        EXPECT_EQ(chunks[i].offset, covered) << i;
        EXPECT_EQ(chunks[i].bytes, i + 1 < chunks.size() ? 7 : 2) << i;
        covered += static_cast<std::uint64_t>(chunks[i].bytes);
    }
    EXPECT_EQ(covered, 100u);
    EXPECT_THROW(plan.chunk(15), std::out_of_range);
}

TEST(ChunkPlan, NothingToSendIsNoChunk) {
    EXPECT_EQ(ChunkPlan(0, 7).count(), 0u);
    EXPECT_EQ(ChunkPlan(0, kMaxChunkBytes).count(), 0u);
}

TEST(ChunkPlan, ExactMultiplesHaveNoShortChunk) {
    const ChunkPlan plan(91, 7);
    ASSERT_EQ(plan.count(), 13u);
    EXPECT_EQ(plan.chunk(12).offset, 84u);
    EXPECT_EQ(plan.chunk(12).bytes, 7);
    EXPECT_EQ(ChunkPlan(7, 7).count(), 1u);
    EXPECT_EQ(ChunkPlan(1, 7).chunk(0).bytes, 1);
}

TEST(ChunkPlan, TotalsPastIntMaxPlanWithoutOverflow) {
    const std::uint64_t total = (std::uint64_t{5} << 30) + 3;  // 5 GiB and 3 bytes
    const ChunkPlan plan(total, kMaxChunkBytes);
    ASSERT_EQ(plan.count(), 6u);
    EXPECT_EQ(plan.chunk(4).offset, std::uint64_t{4} << 30);
    EXPECT_EQ(plan.chunk(4).bytes, static_cast<int>(kMaxChunkBytes));
    EXPECT_EQ(plan.chunk(5).offset, std::uint64_t{5} << 30);
    EXPECT_EQ(plan.chunk(5).bytes, 3);
    // Small chunks over a huge total: the count and the last chunk, without walking them.
    const ChunkPlan small(std::uint64_t{1} << 40, 7);
    EXPECT_EQ(small.count(), ((std::uint64_t{1} << 40) + 6) / 7);
    const Chunk last = small.chunk(small.count() - 1);
    EXPECT_EQ(last.offset + static_cast<std::uint64_t>(last.bytes), std::uint64_t{1} << 40);
    // Near the top of the 64-bit range the count still rounds up without wrapping.
    EXPECT_EQ(ChunkPlan(UINT64_MAX, kMaxChunkBytes).count(), (UINT64_MAX >> 30) + 1);
    EXPECT_LE(kMaxChunkBytes, static_cast<std::uint64_t>(INT_MAX));
}

TEST(ChunkPlan, ChunkSizeOutsideOneToTheLimitIsRefused) {
    EXPECT_THROW(ChunkPlan(10, 0), std::invalid_argument);
    EXPECT_THROW(ChunkPlan(10, kMaxChunkBytes + 1), std::invalid_argument);
}

TEST(ChunkPlan, SettingFromTheEnvironment) {
    EXPECT_EQ(chunk_bytes_setting(nullptr), kMaxChunkBytes);
    EXPECT_EQ(chunk_bytes_setting(""), kMaxChunkBytes);
    EXPECT_EQ(chunk_bytes_setting("300"), 300u);
    EXPECT_EQ(chunk_bytes_setting("1073741824"), kMaxChunkBytes);
    for (const char* bad : {"0", "-5", "12k", " 7", "1073741825", "99999999999999999999999"}) {
        try {
            chunk_bytes_setting(bad);
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(kChunkBytesVariable), std::string::npos);
        }
    }
}

}  // namespace
}  // namespace fastrt::mpi
