// Text from an input file or the command line, made safe to quote in a one-line message: a
// scene file must not be able to break an error into several lines or drive the terminal
// (ESC, BEL, OSC sequences), and must not make an error echo a whole file.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace fastrt {

// The longest quoted token a message shows (longer ones end in "...").
inline constexpr std::size_t kMaxQuotedChars = 64;
// File names are shown whole up to PATH_MAX: a cut name would not say which file is meant.
inline constexpr std::size_t kMaxQuotedPathChars = 4096;

// `text` with every control byte (C0, DEL, the UTF-8 encoded C1 range) and every byte that is
// not part of well-formed UTF-8 written as an escape (\n, \r, \t, \\, \xHH), and cut after
// `max_chars` characters of the result's source with "..." appended. max_chars 0: no cut.
std::string printable(std::string_view text, std::size_t max_chars = kMaxQuotedChars);

// printable(text, max_chars) in double quotes; a '"' inside is written \".
std::string quote_text(std::string_view text, std::size_t max_chars = kMaxQuotedChars);

// A whole message made one printable line: control bytes escaped, nothing cut. The last
// safety net before stderr; messages should already quote their tokens with quote_text().
std::string one_line(std::string_view message);

}  // namespace fastrt
