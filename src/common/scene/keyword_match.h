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

// The same for a keyword given as a C string (the grammar's literals), read without a strlen:
// millions of tokens are matched in a big file.
inline bool keyword_is(std::string_view token, const char* upper) {
    std::size_t i = 0;
    for (; i < token.size(); ++i) {
        char c = token[i];
        if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
        if (upper[i] == '\0' || c != upper[i]) return false;
    }
    return upper[i] == '\0';
}

}  // namespace fastrt
