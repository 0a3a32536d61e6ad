// How a buffer of any size crosses in MPI calls whose counts are int: consecutive chunks of at
// most a limit, planned with 64-bit offsets. Pure arithmetic (no MPI), so the plan is
// unit-tested with small chunks and totals past 2^31 that no test could allocate.
#pragma once

#include <cstdint>

namespace fastrt::mpi {

// Well under INT_MAX, and large enough that a scene of ordinary size goes in one call.
inline constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{1} << 30;

// Overrides kMaxChunkBytes on rank 0, to exercise the chunked path with small scenes
// (a diagnostic: docs/cluster.md).
inline constexpr const char* kChunkBytesVariable = "FASTRT_MPI_CHUNK_BYTES";

struct Chunk {
    std::uint64_t offset = 0;
    int bytes = 0;
};

class ChunkPlan {
  public:
    // Throws std::invalid_argument unless 1 <= chunk_bytes <= kMaxChunkBytes.
    ChunkPlan(std::uint64_t total_bytes, std::uint64_t chunk_bytes);

    std::uint64_t total_bytes() const { return total_; }
    std::uint64_t count() const { return count_; }  // 0 for 0 bytes
    // Chunk `index` < count(): all are chunk_bytes long but the last, which holds the rest.
    Chunk chunk(std::uint64_t index) const;

  private:
    std::uint64_t total_;
    std::uint64_t chunk_;
    std::uint64_t count_;
};

// The chunk size that kChunkBytesVariable's value asks for: kMaxChunkBytes when unset
// (nullptr) or empty. Throws std::invalid_argument naming the variable for anything but a whole
// number from 1 to kMaxChunkBytes.
std::uint64_t chunk_bytes_setting(const char* value);

}  // namespace fastrt::mpi
