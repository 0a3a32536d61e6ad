// Tachyon scene text as whitespace-separated tokens, each a view into the file's text (no copy
// per token), with "file:line:col" for any byte offset. A token that begins with '#' starts a
// comment that runs to the end of the line (Tachyon itself only knows a lone "#" token between
// objects; this reader accepts a comment anywhere, which is a superset).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "common/scene/keyword_match.h"
#include "common/scene/tachyon/streamed_text.h"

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
    // Reads `text` as it goes. Tokens stay valid until the next compact(); `source` names the
    // file, and where() counts lines in it for an offset compact() has dropped.
    TachyonTokenizer(tachyon::StreamedText& text, const std::string& source);

    TachyonToken next();  // the next token, or an end token
    TachyonToken peek();  // the next token without consuming it
    std::size_t offset() const { return base_ + pos_; }
    // Of a streamed text, once more than `keep` bytes are read: drops what lies before the
    // read position from the window (every token read so far is invalid then). The grammar
    // calls it between blocks, where it holds none.
    void compact(std::size_t keep);

    // The text from file offset `from` (read within the current block: compact() has not
    // dropped it) to the read position.
    std::string_view text_since(std::size_t from) const {
        return text_.substr(from - base_, pos_ - (from - base_));
    }
    // When the text at the read position is `bytes` followed by a space (or the input's end),
    // reads past `bytes` and returns true; false, reading nothing, otherwise.
    bool skip_if_next(std::string_view bytes);

    // "source:line:col" (1-based; columns count bytes) of the byte at `offset`.
    std::string where(std::size_t offset) const;
    const std::string& source() const { return *source_; }
    // The text's size (a streamed file's as opened, until its end is read).
    std::size_t size() const { return stream_ ? stream_->size() : text_.size(); }
    // The first NUL byte of the text read so far, or npos (checked after every token).
    std::size_t first_nul() const { return stream_ ? stream_->first_nul() : whole_text_nul_; }
    // Reads the rest of a streamed text (for its last checks); nothing for a whole one.
    void read_to_end();

  private:
    void skip_space_and_comments();
    // More text after what is there: false at the end.
    bool fill();
    // where() for an offset whose text may be gone: lines counted in the file itself.
    std::string where_in_file(std::size_t offset) const;

    // What is there to read: the whole text, or a streamed text's window (file offset base_).
    std::string_view text_;
    std::size_t whole_text_nul_ = std::string_view::npos;  // of a whole text
    tachyon::StreamedText* stream_ = nullptr;
    std::size_t base_ = 0;
    const std::string* source_;
    std::size_t pos_ = 0;                                    // in text_
    static constexpr std::size_t kTokensPerStopPoll = 4095;  // a power of two, minus one
    std::size_t tokens_ = 0;
    // Line cache so that many warnings in one big file stay linear.
    mutable std::size_t cache_offset_ = 0;
    mutable std::size_t cache_line_ = 1;
    mutable std::size_t cache_line_start_ = 0;
};

}  // namespace fastrt
