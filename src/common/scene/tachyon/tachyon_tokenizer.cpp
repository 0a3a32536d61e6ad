#include "common/scene/tachyon/tachyon_tokenizer.h"

#include "common/base/message_text.h"
#include "common/base/stop_request.h"

namespace fastrt {

namespace {

bool is_space(char c) {
    return c == ' ' || (c >= '\t' && c <= '\r');
}

}  // namespace

TachyonTokenizer::TachyonTokenizer(std::string_view text, const std::string& source)
    : text_(text), source_(&source) {}

void TachyonTokenizer::skip_space_and_comments() {
    const std::size_t n = text_.size();
    while (pos_ < n) {
        const char c = text_[pos_];
        if (is_space(c)) {
            ++pos_;
        } else if (c == '#') {
            while (pos_ < n && text_[pos_] != '\n') ++pos_;
        } else {
            break;
        }
    }
}

TachyonToken TachyonTokenizer::next() {
    // One block can hold millions of numbers (a VERTEXARRAY): poll for a stop between tokens.
    if ((++tokens_ & kTokensPerStopPoll) == 0) throw_if_stop_requested();
    skip_space_and_comments();
    const std::size_t start = pos_;
    const std::size_t n = text_.size();
    while (pos_ < n && !is_space(text_[pos_])) ++pos_;
    return {text_.substr(start, pos_ - start), start};
}

TachyonToken TachyonTokenizer::peek() {
    const std::size_t saved = pos_;
    TachyonToken t = next();
    pos_ = saved;
    return t;
}

std::string TachyonTokenizer::where(std::size_t offset) const {
    if (offset > text_.size()) offset = text_.size();
    if (offset < cache_offset_) {
        cache_offset_ = 0;
        cache_line_ = 1;
        cache_line_start_ = 0;
    }
    for (std::size_t i = cache_offset_; i < offset; ++i) {
        if (text_[i] == '\n') {
            ++cache_line_;
            cache_line_start_ = i + 1;
        }
    }
    cache_offset_ = offset;
    return printable(*source_, kMaxQuotedPathChars) + ":" + std::to_string(cache_line_) + ":" +
           std::to_string(offset - cache_line_start_ + 1);
}

}  // namespace fastrt
