#include "common/base/input_limits.h"

#include <sys/stat.h>

namespace fastrt {

std::string byte_limit_text(std::uint64_t bytes) {
    if (bytes >= kGiB && bytes % kGiB == 0) return std::to_string(bytes / kGiB) + " GiB";
    return std::to_string(bytes) + " bytes";
}

std::optional<std::string> file_size_excess(const std::string& path, std::uint64_t limit,
                                            const std::string& kind) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (size <= limit) return std::nullopt;
    return "is " + std::to_string(size) + " bytes, more than the " + byte_limit_text(limit) +
           " limit for " + kind;
}

}  // namespace fastrt
