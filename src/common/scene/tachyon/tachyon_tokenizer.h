// Tachyon scene text as whitespace-separated tokens, each a view into the file's text (no copy
// per token), with "file:line:col" for any byte offset. A token that begins with '#' starts a
// comment that runs to the end of the line (Tachyon itself only knows a lone "#" token between
// objects; this reader accepts a comment anywhere, which is a superset).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "common/scene/keyword_match.h"

namespace fastrt {

struct TachyonToken {
    std::string_view text;   // empty at the end of the input
    std::size_t offset = 0;  // byte offset of the token (or of the end of the input)
    bool end() const { return text.empty(); }
};

class TachyonTokenizer {
  public:
    // `text` and `source` must outlive the tokenizer.
    TachyonTokenizer(std::string_view text, const std::string& source);

    TachyonToken next();  // the next token, or an end token
    TachyonToken peek();  // the next token without consuming it
    std::size_t offset() const { return pos_; }

    // "source:line:col" (1-based; columns count bytes) of the byte at `offset`.
    std::string where(std::size_t offset) const;
    const std::string& source() const { return *source_; }

  private:
    void skip_space_and_comments();

    std::string_view text_;
    const std::string* source_;
    std::size_t pos_ = 0;
    static constexpr std::size_t kTokensPerStopPoll = 4095;  // a power of two, minus one
    std::size_t tokens_ = 0;
    // Line cache so that many warnings in one big file stay linear.
    mutable std::size_t cache_offset_ = 0;
    mutable std::size_t cache_line_ = 1;
    mutable std::size_t cache_line_start_ = 0;
};

}  // namespace fastrt
