#include "common/scene/ac3d/ac3d_cursor.h"

#include <charconv>
#include <cmath>
#include <system_error>

#include "common/base/message_text.h"
#include "common/base/stop_request.h"
#include "common/scene/coordinate_limits.h"
#include "common/scene/value_bounds.h"

namespace fastrt::ac3d {

namespace {

constexpr std::size_t kMaxShownChars = 40;
constexpr std::size_t kTokensPerStopPoll = 4095;  // a power of two, minus one

bool is_space(char c) {
    return c == ' ' || (c >= '\t' && c <= '\r');
}

const char* skip_plus(const char* first, const char* last) {
    return first != last && *first == '+' ? first + 1 : first;
}

}  // namespace

std::string shown(std::string_view token) {
    return quote_text(token, kMaxShownChars);
}

Cursor::Cursor(std::string_view text, const std::string& source, const SceneLoadOptions& options)
    : text_(text), source_(&source), options_(&options) {
    // The first NUL is the first problem wherever it is: a string or a data block would
    // otherwise carry it into a name.
    const std::size_t nul = text_.find('\0');
    if (nul != std::string_view::npos) fail(nul, "NUL byte in the file");
}

Token Cursor::next() {
    if ((++tokens_ & kTokensPerStopPoll) == 0) throw_if_stop_requested();
    const std::size_t n = text_.size();
    while (pos_ < n && is_space(text_[pos_])) ++pos_;
    const std::size_t start = pos_;
    if (pos_ < n && text_[pos_] == '"') {
        const std::size_t close = text_.find('"', pos_ + 1);
        if (close == std::string_view::npos) fail(start, "string without its closing quote");
        pos_ = close + 1;
    } else {
        while (pos_ < n && !is_space(text_[pos_])) ++pos_;
    }
    last_offset_ = start;
    return {text_.substr(start, pos_ - start), start};
}

Token Cursor::peek() {
    const std::size_t saved_pos = pos_;
    const std::size_t saved_last = last_offset_;
    const Token t = next();
    pos_ = saved_pos;
    last_offset_ = saved_last;
    return t;
}

Token Cursor::need(std::string_view what) {
    const Token t = next();
    if (t.end()) fail(t.offset, "unexpected end of file, expected " + std::string(what));
    return t;
}

void Cursor::skip_bytes_after_line(std::size_t count, std::size_t at) {
    const std::size_t eol = text_.find('\n', pos_);
    const std::size_t start = eol == std::string_view::npos ? text_.size() : eol + 1;
    if (count > text_.size() - start) {
        fail(at, "data of " + std::to_string(count) + " bytes runs past the end of the file");
    }
    pos_ = start + count;
}

std::string Cursor::where(std::size_t offset) const {
    if (offset > text_.size()) offset = text_.size();
    std::size_t line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text_[i] == '\n') {
            ++line;
            line_start = i + 1;
        }
    }
    return printable(*source_, kMaxQuotedPathChars) + ":" + std::to_string(line) + ":" +
           std::to_string(offset - line_start + 1);
}

void Cursor::fail(std::size_t offset, const std::string& message) const {
    throw SceneError(where(offset) + ": " + message);
}

void Cursor::warn_once(std::size_t offset, const std::string& key, const std::string& message) {
    if (!warned_.insert(key).second || !options_->warn) return;
    options_->warn(where(offset) + ": warning: " + message);
}

float Cursor::number(const char* what) {
    const Token t = need(std::string("a number for ") + what);
    const char* last = t.text.data() + t.text.size();
    const char* first = skip_plus(t.text.data(), last);
    float v = 0.0f;
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range && ptr == last) {
        fail(t.offset, std::string(what) + " " + shown(t.text) + " is out of single precision");
    }
    if (ec != std::errc() || ptr != last) {
        fail(t.offset, std::string("expected a number for ") + what + ", got " + shown(t.text));
    }
    if (!std::isfinite(v)) {
        fail(t.offset,
             std::string("expected a finite number for ") + what + ", got " + shown(t.text));
    }
    return v;
}

long long Cursor::integer(const char* what, long long lo, long long hi) {
    const Token t = need(std::string("an integer for ") + what);
    const char* last = t.text.data() + t.text.size();
    const char* first = skip_plus(t.text.data(), last);
    long long v = 0;
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || ptr != last) {
        fail(t.offset, std::string("expected an integer for ") + what + ", got " + shown(t.text));
    }
    if (v < lo || v > hi) {
        const Bounds bounds = Bounds::closed(static_cast<double>(lo), static_cast<double>(hi));
        fail(t.offset, std::string(what) + " " +
                           bounds_violation(bounds, format_number(static_cast<double>(v))));
    }
    return v;
}

std::uint32_t Cursor::hex(const char* what) {
    const Token t = need(std::string("hexadecimal flags for ") + what);
    std::string_view digits = t.text;
    if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
        digits.remove_prefix(2);
    }
    std::uint32_t v = 0;
    auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v, 16);
    if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size()) {
        fail(t.offset, std::string("expected hexadecimal flags (such as 0x10) for ") + what +
                           ", got " + shown(t.text));
    }
    return v;
}

Vec3 Cursor::vec3(const char* what) {
    Vec3 v;
    std::size_t first = 0;
    const Bounds range = coordinate_bounds();
    for (int i = 0; i < 3; ++i) {
        v[i] = number(what);
        if (i == 0) first = last_offset_;
        if (!range.contains(v[i])) {
            fail(last_offset_,
                 std::string(what) + " " + bounds_violation(range, format_float(v[i])));
        }
    }
    last_offset_ = first;
    return v;
}

std::string_view Cursor::string(const char* what) {
    const Token t = need(std::string("a string for ") + what);
    if (t.text.size() >= 2 && t.text.front() == '"') return t.text.substr(1, t.text.size() - 2);
    return t.text;
}

}  // namespace fastrt::ac3d
