#include "common/scene/tachyon/token_cursor.h"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <system_error>

#include "common/base/message_text.h"
#include "common/scene/coordinate_limits.h"

namespace fastrt::tachyon {

namespace {

constexpr long long kMaxWarnings = 20;

constexpr const char* kNulByteMessage = "NUL byte in the file";

// Tokens are short in messages: a file named by INCLUDE may be anything (/etc/passwd).
constexpr std::size_t kMaxShownChars = 40;

// from_chars does not take the leading '+' that Tachyon's files may have.
const char* skip_plus(const char* first, const char* last) {
    return first != last && *first == '+' ? first + 1 : first;
}

// "inf", "-inf" or a number beyond a float's range, as the infinity Tachyon's scanf makes of it.
std::optional<float> infinite_value(std::string_view text) {
    const char* last = text.data() + text.size();
    const char* first = skip_plus(text.data(), last);
    double d = 0.0;
    const auto [ptr, ec] = std::from_chars(first, last, d);
    if (ptr != last || first == last) return std::nullopt;
    if (ec == std::errc::result_out_of_range) {
        d = std::strtod(std::string(first, last).c_str(), nullptr);  // HUGE_VAL, or ~0 below
    } else if (ec != std::errc()) {
        return std::nullopt;
    }
    if (!(std::fabs(d) > FLT_MAX)) return std::nullopt;  // NaN too
    const float inf = std::numeric_limits<float>::infinity();
    return d < 0.0 ? -inf : inf;
}

}  // namespace

std::string shown(std::string_view token) {
    return printable(token, kMaxShownChars);
}

void Diagnostics::report_hidden(const std::string& source) const {
    if (warnings > kMaxWarnings && options.warn) {
        options.warn(printable(source, kMaxQuotedPathChars) + ": warning: " +
                     std::to_string(warnings - kMaxWarnings) + " more warnings not shown");
    }
}

TokenCursor::TokenCursor(std::string_view text, const std::string& source, Diagnostics& diagnostics)
    : tokens_(text, source), diagnostics_(&diagnostics) {}

TokenCursor::TokenCursor(StreamedText& text, const std::string& source, Diagnostics& diagnostics)
    : tokens_(text, source), diagnostics_(&diagnostics) {}

TachyonToken TokenCursor::next() {
    const TachyonToken t = tokens_.next();
    check_nul();
    return t;
}

TachyonToken TokenCursor::peek() {
    const TachyonToken t = tokens_.peek();
    const std::size_t nul = tokens_.first_nul();
    if (t.offset + t.text.size() > nul) fail(nul, kNulByteMessage);
    return t;
}

void TokenCursor::finish() {
    tokens_.read_to_end();
    const std::size_t nul = tokens_.first_nul();
    if (nul != std::string_view::npos) fail(nul, kNulByteMessage);
}

void TokenCursor::check_nul() const {
    const std::size_t nul = tokens_.first_nul();
    if (offset() > nul) fail(nul, kNulByteMessage);
}

std::string TokenCursor::where(std::size_t offset) const {
    return tokens_.where(offset);
}

void TokenCursor::fail(std::size_t offset, const std::string& message) const {
    throw SceneError(tokens_.where(offset) + ": " + message);
}

void TokenCursor::warn(std::size_t offset, const std::string& message) {
    if (++diagnostics_->warnings > kMaxWarnings || !diagnostics_->options.warn) return;
    diagnostics_->options.warn(tokens_.where(offset) + ": warning: " + message);
}

void TokenCursor::warn_once(std::size_t offset, std::string_view key, const std::string& message) {
    if (!diagnostics_->warned_once.emplace(key).second) return;
    warn(offset, message);
}

void TokenCursor::unsupported(std::size_t offset, std::string_view keyword, std::string_view why,
                              std::string_view lenient_does) {
    std::string upper(keyword);
    for (char& c : upper) {
        if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    }
    const std::string what = "unsupported keyword '" + shown(upper) + "' (" + std::string(why);
    if (!lenient()) fail(offset, what + "; --lenient " + std::string(lenient_does) + ")");
    warn_once(offset, upper, what + "): " + std::string(lenient_does));
}

bool TokenCursor::degenerate(std::size_t offset, const std::string& message) {
    warn_once(offset, message, message + "; skipped (one warning for all such objects)");
    return false;
}

TachyonToken TokenCursor::need(std::string_view what, std::string_view more) {
    const TachyonToken t = next();
    if (t.end()) {
        fail(t.offset, "unexpected end of file, expected " + std::string(what) + std::string(more));
    }
    return t;
}

std::size_t TokenCursor::expect(const char* keyword, const char* in) {
    // next(), not need(): the message is made only when it is needed, not for every keyword.
    const TachyonToken t = next();
    if (t.end())
        fail(t.offset, std::string("unexpected end of file, expected ") + keyword + " in " + in);
    if (!keyword_is(t.text, keyword)) {
        fail(t.offset,
             std::string("expected ") + keyword + " in " + in + ", got '" + shown(t.text) + "'");
    }
    return t.offset;
}

TachyonToken TokenCursor::number_token(const char* after, const char*& first, const char*& last) {
    // next(), not need(): the message is made only when it is needed.
    const TachyonToken t = next();
    if (t.end())
        fail(t.offset, std::string("unexpected end of file, expected a number after ") + after);
    last_offset_ = t.offset;
    last = t.text.data() + t.text.size();
    first = skip_plus(t.text.data(), last);
    return t;
}

float TokenCursor::number(const char* after) {
    const char* first = nullptr;
    const char* last = nullptr;
    const TachyonToken t = number_token(after, first, last);
    return float_value(t, first, last, after);
}

float TokenCursor::float_value(const TachyonToken& t, const char* first, const char* last,
                               const char* after) const {
    float v = 0.0f;
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range) {
        double d = 0.0;
        auto r = std::from_chars(first, last, d);
        if (r.ptr == last && std::isfinite(d) && std::fabs(d) < 1.0) {
            return static_cast<float>(d);  // underflow: as close to zero as floats get
        }
        fail(t.offset, std::string("number after ") + after +
                           " is too large for single precision, got '" + shown(t.text) + "'");
    }
    if (ec != std::errc() || ptr != last) {
        fail(t.offset,
             std::string("expected a number after ") + after + ", got '" + shown(t.text) + "'");
    }
    if (!std::isfinite(v)) {
        fail(t.offset, std::string("expected a finite number after ") + after + ", got '" +
                           shown(t.text) + "'");
    }
    return v;
}

void TokenCursor::warn_clamped(std::size_t offset, const char* after, const Bounds& bounds,
                               const std::string& got, const std::string& used) {
    warn_once(offset, std::string(after) + " range",
              std::string(after) + " " + bounds_violation(bounds, got) + ": " + used +
                  " is used (one warning for all " + after + " values)");
}

float TokenCursor::ranged_number(const char* after) {
    const char* first = nullptr;
    const char* last = nullptr;
    const TachyonToken t = number_token(after, first, last);
    // Each token is read and parsed once: a float strictly inside a float's finite range has a
    // decimal value within it too, so infinite_value would say nothing of it.
    float v = 0.0f;
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec == std::errc() && ptr == last && std::fabs(v) < FLT_MAX) return v;
    if (const std::optional<float> inf = infinite_value(t.text)) return *inf;
    return float_value(t, first, last, after);
}

float TokenCursor::number(const char* after, const Bounds& bounds) {
    const float v = range_checks_ ? ranged_number(after) : number(after);
    if (range_checks_ && !bounds.contains(v)) {
        const auto used = static_cast<float>(bounds.clamp(v));
        warn_clamped(last_offset_, after, bounds, format_float(v), format_float(used));
        return used;
    }
    return v;
}

long long TokenCursor::clamped_integer(const char* after, long long lo, long long hi) {
    const long long v = integer(after, std::numeric_limits<long long>::min(),
                                std::numeric_limits<long long>::max());
    if (v >= lo && v <= hi) return v;
    const long long used = std::clamp(v, lo, hi);
    warn_clamped(last_offset_, after,
                 Bounds::closed(static_cast<double>(lo), static_cast<double>(hi)),
                 std::to_string(v), std::to_string(used));
    return used;
}

long long TokenCursor::integer(const char* after, long long lo, long long hi) {
    const TachyonToken t = next();
    if (t.end())
        fail(t.offset, std::string("unexpected end of file, expected an integer after ") + after);
    last_offset_ = t.offset;
    const char* last = t.text.data() + t.text.size();
    const char* first = skip_plus(t.text.data(), last);
    long long v = 0;
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || ptr != last) {
        fail(t.offset,
             std::string("expected an integer after ") + after + ", got '" + shown(t.text) + "'");
    }
    if (v < lo || v > hi) {
        const Bounds bounds = Bounds::closed(static_cast<double>(lo), static_cast<double>(hi));
        fail(t.offset, std::string(after) + " " +
                           bounds_violation(bounds, format_number(static_cast<double>(v))));
    }
    return v;
}

Vec3 TokenCursor::three_numbers(const char* after, std::size_t (&at)[3], bool ranged) {
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
        v[i] = ranged ? ranged_number(after) : number(after);
        at[i] = last_offset_;
    }
    last_offset_ = at[0];
    return v;
}

Vec3 TokenCursor::vec3(const char* after) {
    std::size_t at[3];
    const Vec3 v = three_numbers(after, at, range_checks_);
    // Positions, sizes and directions alike: beyond this range Embree loses geometry.
    const Bounds range = coordinate_bounds();
    Vec3 used = v;
    for (int i = 0; i < 3; ++i) {
        if (range_checks_ && !range.contains(v[i])) {
            used[i] = static_cast<float>(range.clamp(v[i]));
            warn_clamped(at[i], after, range, format_float(v[i]), format_float(used[i]));
        }
    }
    return used;
}

double TokenCursor::coordinate(const char* after) {
    const char* first = nullptr;
    const char* last = nullptr;
    const TachyonToken t = number_token(after, first, last);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (first == last || ptr != last ||
        (ec != std::errc() && ec != std::errc::result_out_of_range)) {
        fail(t.offset,
             std::string("expected a number after ") + after + ", got '" + shown(t.text) + "'");
    }
    // Beyond a double's range: an infinity, or as close to zero as doubles get, as scanf.
    if (ec == std::errc::result_out_of_range)
        v = std::strtod(std::string(first, last).c_str(), nullptr);
    if (std::isnan(v) || (!range_checks_ && !std::isfinite(v))) {
        fail(t.offset, std::string("expected a finite number after ") + after + ", got '" +
                           shown(t.text) + "'");
    }
    const Bounds range = coordinate_bounds();
    if (range_checks_ && !range.contains(v)) {
        const double used = range.clamp(v);
        warn_clamped(t.offset, after, range, format_number(v), format_number(used));
        return used;
    }
    return v;
}

DVec3 TokenCursor::point(const char* after) {
    DVec3 p;
    std::size_t first_at = 0;
    for (int i = 0; i < 3; ++i) {
        p[i] = coordinate(after);
        if (i == 0) first_at = last_offset_;
    }
    last_offset_ = first_at;
    return p;
}

DVec3 TokenCursor::keyword_point(const char* keyword, const char* in) {
    expect(keyword, in);
    return point(keyword);
}

Vec3 TokenCursor::colour(const char* after, double max) {
    std::size_t at[3];
    const Vec3 c = three_numbers(after, at, true);
    // Always clamped, also in a skipped object's texture.
    const Bounds bounds = Bounds::closed(0, max);
    if (!bounds.contains(c.x) || !bounds.contains(c.y) || !bounds.contains(c.z)) {
        const Vec3 used(static_cast<float>(bounds.clamp(c.x)),
                        static_cast<float>(bounds.clamp(c.y)),
                        static_cast<float>(bounds.clamp(c.z)));
        auto text = [](Vec3 v) {
            return format_float(v.x) + " " + format_float(v.y) + " " + format_float(v.z);
        };
        warn_clamped(last_offset_, after, bounds, text(c), text(used));
        return used;
    }
    return c;
}

Vec3 TokenCursor::keyword_vec3(const char* keyword, const char* in) {
    expect(keyword, in);
    return vec3(keyword);
}

}  // namespace fastrt::tachyon
