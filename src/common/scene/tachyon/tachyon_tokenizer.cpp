#include "common/scene/tachyon/tachyon_tokenizer.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

#include "common/base/message_text.h"
#include "common/base/stop_request.h"

namespace fastrt {

namespace {

constexpr bool is_space(char c) {
    return c == ' ' || (c >= '\t' && c <= '\r');
}

// What a byte is to the tokenizer, looked up once per byte: tokens are most of a file's bytes.
enum ByteClass : unsigned char { kTokenByte = 0, kSpaceByte = 1, kCommentByte = 2 };

struct ByteClasses {
    unsigned char of[256] = {};
    constexpr ByteClasses() {
        for (int c = 0; c < 256; ++c) {
            of[c] = is_space(static_cast<char>(c)) ? kSpaceByte : kTokenByte;
        }
        of[static_cast<unsigned char>('#')] = kCommentByte;
    }
};
constexpr ByteClasses kByteClasses;

inline unsigned char class_of(char c) {
    return kByteClasses.of[static_cast<unsigned char>(c)];
}

}  // namespace

TachyonTokenizer::TachyonTokenizer(std::string_view text, const std::string& source)
    : text_(text), whole_text_nul_(text.find('\0')), source_(&source) {}

TachyonTokenizer::TachyonTokenizer(tachyon::StreamedText& text, const std::string& source)
    : text_(text.data(), 0), stream_(&text), source_(&source) {}

bool TachyonTokenizer::fill() {
    if (stream_ == nullptr || !stream_->fill()) return false;
    text_ = std::string_view(stream_->data(), stream_->available());
    return true;
}

void TachyonTokenizer::read_to_end() {
    while (fill()) {
        compact(0);
    }
}

void TachyonTokenizer::skip_space_and_comments() {
    bool in_comment = false;  // across the end of what is read
    do {
        const std::size_t n = text_.size();
        while (pos_ < n) {
            const char c = text_[pos_];
            if (in_comment) {
                in_comment = c != '\n';
                ++pos_;
            } else if (is_space(c)) {
                ++pos_;
            } else if (c == '#') {
                in_comment = true;
                ++pos_;
            } else {
                return;
            }
        }
    } while (fill());
}

TachyonToken TachyonTokenizer::next() {
    // One block can hold millions of numbers (a VERTEXARRAY): poll for a stop between tokens.
    if ((++tokens_ & kTokensPerStopPoll) == 0) throw_if_stop_requested();
    // The common case first: spaces, then a whole token, all in the window.
    const char* const begin = text_.data();
    const char* const end = begin + text_.size();
    const char* p = begin + pos_;
    while (p != end && class_of(*p) == kSpaceByte) ++p;
    if (p != end && class_of(*p) == kTokenByte) {
        const char* q = p + 1;
        while (q != end && class_of(*q) != kSpaceByte) ++q;
        if (q != end) {
            pos_ = static_cast<std::size_t>(q - begin);
            const auto start = static_cast<std::size_t>(p - begin);
            return {std::string_view(p, static_cast<std::size_t>(q - p)), base_ + start};
        }
    }
    // A comment, or the window's end within the spaces or the token.
    pos_ = static_cast<std::size_t>(p - begin);
    skip_space_and_comments();
    const std::size_t start = pos_;
    do {
        const std::size_t n = text_.size();
        while (pos_ < n && !is_space(text_[pos_])) ++pos_;
        if (pos_ < n) break;
    } while (fill());
    return {text_.substr(start, pos_ - start), base_ + start};
}

bool TachyonTokenizer::skip_if_next(std::string_view bytes) {
    // The byte after `bytes` must be there to say that the last token ends with them.
    while (text_.size() - pos_ <= bytes.size()) {
        if (!fill()) return false;  // at the end: parsed as tokens instead
    }
    if (text_.compare(pos_, bytes.size(), bytes) != 0) return false;
    if (class_of(text_[pos_ + bytes.size()]) != kSpaceByte) return false;
    pos_ += bytes.size();
    return true;
}

TachyonToken TachyonTokenizer::peek() {
    const std::size_t saved = pos_;
    TachyonToken t = next();
    pos_ = saved;
    return t;
}

void TachyonTokenizer::compact(std::size_t keep) {
    if (stream_ == nullptr || pos_ <= keep) return;
    // The line cache moves past the dropped text first: where() never needs it again.
    const std::size_t target = base_ + pos_;
    if (target > cache_offset_) {
        const char* begin = text_.data() + (cache_offset_ - base_);
        const std::size_t length = target - cache_offset_;
        cache_line_ += static_cast<std::size_t>(std::count(begin, begin + length, '\n'));
        if (const void* last = ::memrchr(begin, '\n', length)) {
            cache_line_start_ =
                base_ + static_cast<std::size_t>(static_cast<const char*>(last) - text_.data()) + 1;
        }
        cache_offset_ = target;
    }
    stream_->discard(pos_);
    base_ = stream_->base();
    pos_ = 0;
    text_ = std::string_view(stream_->data(), stream_->available());
}

std::string TachyonTokenizer::where_in_file(std::size_t offset) const {
    std::size_t line = 1;
    std::size_t line_start = 0;
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(source_->c_str(), "rb"),
                                                               &std::fclose);
    char buffer[65536];
    std::size_t at = 0;
    while (file && at < offset) {
        const std::size_t n =
            std::fread(buffer, 1, std::min(sizeof buffer, offset - at), file.get());
        if (n == 0) break;
        for (std::size_t i = 0; i < n; ++i) {
            if (buffer[i] == '\n') {
                ++line;
                line_start = at + i + 1;
            }
        }
        at += n;
    }
    return printable(*source_, kMaxQuotedPathChars) + ":" + std::to_string(line) + ":" +
           std::to_string(offset - line_start + 1);
}

std::string TachyonTokenizer::where(std::size_t offset) const {
    // Offsets are of the file; text_ holds [base_, base_ + text_.size()) of it.
    if (offset > base_ + text_.size()) offset = base_ + text_.size();
    // Before the line cache, a streamed text's window may no longer hold it (compact()).
    if (stream_ != nullptr && offset < cache_offset_) return where_in_file(offset);
    if (offset < cache_offset_) {
        cache_offset_ = 0;
        cache_line_ = 1;
        cache_line_start_ = 0;
    }
    for (std::size_t i = cache_offset_; i < offset; ++i) {
        if (text_[i - base_] == '\n') {
            ++cache_line_;
            cache_line_start_ = i + 1;
        }
    }
    cache_offset_ = offset;
    return printable(*source_, kMaxQuotedPathChars) + ":" + std::to_string(cache_line_) + ":" +
           std::to_string(offset - cache_line_start_ + 1);
}

}  // namespace fastrt
