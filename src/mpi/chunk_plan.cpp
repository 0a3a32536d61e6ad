#include "mpi/chunk_plan.h"

#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace fastrt::mpi {

ChunkPlan::ChunkPlan(std::uint64_t total_bytes, std::uint64_t chunk_bytes)
    : total_(total_bytes), chunk_(chunk_bytes), count_(0) {
    if (chunk_bytes == 0 || chunk_bytes > kMaxChunkBytes) {
        throw std::invalid_argument("chunk of " + std::to_string(chunk_bytes) +
                                    " bytes: expected 1 to " + std::to_string(kMaxChunkBytes));
    }
    // Rounded up without forming total + chunk - 1, which could wrap.
    count_ = total_ / chunk_ + (total_ % chunk_ != 0 ? 1 : 0);
}

Chunk ChunkPlan::chunk(std::uint64_t index) const {
    if (index >= count_) {
        throw std::out_of_range("chunk " + std::to_string(index) + " of " + std::to_string(count_));
    }
    Chunk c;
    c.offset = index * chunk_;
    const std::uint64_t rest = total_ - c.offset;
    c.bytes = static_cast<int>(rest < chunk_ ? rest : chunk_);
    return c;
}

std::uint64_t chunk_bytes_setting(const char* value) {
    if (value == nullptr || *value == '\0') return kMaxChunkBytes;
    const std::string text(value);
    char* end = nullptr;
    errno = 0;
    const unsigned long long n = std::strtoull(text.c_str(), &end, 10);
    const bool whole = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
    if (!whole || errno == ERANGE || *end != '\0' || n == 0 || n > kMaxChunkBytes) {
        throw std::invalid_argument(std::string(kChunkBytesVariable) + "=" + text +
                                    ": expected a byte count from 1 to " +
                                    std::to_string(kMaxChunkBytes));
    }
    return n;
}

}  // namespace fastrt::mpi
