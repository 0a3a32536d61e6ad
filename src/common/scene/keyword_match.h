// Keyword matching for the text scene formats (Tachyon's .dat, AC3D's .ac), whose keywords are
// case-insensitive ASCII.
#pragma once

#include <cstddef>
#include <string_view>

namespace fastrt {

// ASCII case-insensitive equality; `upper` must already be upper case.
inline bool keyword_is(std::string_view token, std::string_view upper) {
    if (token.size() != upper.size()) return false;
    for (std::size_t i = 0; i < token.size(); ++i) {
        char c = token[i];
        if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
        if (c != upper[i]) return false;
    }
    return true;
}

}  // namespace fastrt
