// Where a byte of a text file is, for messages that point at it (`file:line:col`).
#pragma once

#include <algorithm>
#include <cstddef>
#include <string_view>
#include <utility>

namespace fastrt {

// 1-based line and column (in bytes) of the byte at `offset`; an offset past the end is the
// position just after the last byte.
inline std::pair<std::size_t, std::size_t> line_and_column(std::string_view text,
                                                           std::size_t offset) {
    offset = std::min(offset, text.size());
    const std::string_view before = text.substr(0, offset);
    const std::size_t line =
        1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t last_newline = before.rfind('\n');
    const std::size_t column =
        last_newline == std::string_view::npos ? offset + 1 : offset - last_newline;
    return {line, column};
}

}  // namespace fastrt
