#include "app/option_values.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "common/base/message_text.h"

namespace fastrt {
namespace {

bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

// Digits from `i` on; returns how many.
std::size_t skip_digits(std::string_view text, std::size_t& i) {
    const std::size_t start = i;
    while (i < text.size() && is_digit(text[i])) ++i;
    return i - start;
}

bool is_decimal_integer(std::string_view text) {
    std::size_t i = 0;
    if (i < text.size() && text[i] == '-') ++i;
    return skip_digits(text, i) > 0 && i == text.size();
}

bool is_decimal_real(std::string_view text) {
    std::size_t i = 0;
    if (i < text.size() && text[i] == '-') ++i;
    std::size_t digits = skip_digits(text, i);
    if (i < text.size() && text[i] == '.') {
        ++i;
        digits += skip_digits(text, i);
    }
    if (digits == 0) return false;
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
        if (skip_digits(text, i) == 0) return false;
    }
    return i == text.size();
}

}  // namespace

std::uint64_t read_integer_option(std::string_view text, const Bounds& bounds, std::uint64_t max) {
    if (!is_decimal_integer(text)) {
        throw std::invalid_argument("expected a decimal integer, got " + quote_text(text));
    }
    // Digits and perhaps a '-': printable() only cuts a very long one.
    const std::string shown = printable(text);
    const bool negative = text[0] == '-';
    std::uint64_t magnitude = 0;
    bool overflow = false;
    for (char c : text.substr(negative ? 1 : 0)) {
        const auto digit = static_cast<std::uint64_t>(c - '0');
        if (magnitude > (UINT64_MAX - digit) / 10) overflow = true;
        if (overflow) break;
        magnitude = magnitude * 10 + digit;
    }
    if (negative && magnitude != 0) {
        throw std::invalid_argument(bounds_violation(bounds, shown));
    }
    // Exact as a double for every bound the options use (all below 2^53, or unbounded); an
    // overflow is beyond every finite bound.
    const double value = overflow ? Bounds::kInf : static_cast<double>(magnitude);
    if (!bounds.contains(value)) throw std::invalid_argument(bounds_violation(bounds, shown));
    if (overflow || magnitude > max) {
        throw std::invalid_argument("too large (at most " + std::to_string(max) + "), got " +
                                    shown);
    }
    return magnitude;
}

double read_real_option(std::string_view text, const Bounds& bounds, double max_magnitude) {
    if (!is_decimal_real(text)) {
        throw std::invalid_argument("expected a decimal number, got " + quote_text(text));
    }
    const std::string shown = printable(text);
    const std::string whole(text);
    // strtod reads more than the grammar above (hex, inf, nan, locale), but only text the
    // grammar accepted reaches it; an overflow gives infinity, an underflow 0 or a subnormal.
    const double value = std::strtod(whole.c_str(), nullptr);
    if (!std::isfinite(value)) throw std::invalid_argument("must be finite, got " + shown);
    // Worded as the JSON reader words it: only float settings have a bound this close.
    if (std::fabs(value) > max_magnitude) {
        throw std::invalid_argument("too large for single precision, got " + shown);
    }
    if (!bounds.contains(value)) throw std::invalid_argument(bounds_violation(bounds, shown));
    return value;
}

void check_file_name_option(std::string_view text) {
    if (text.empty()) throw std::invalid_argument("empty file name");
}

}  // namespace fastrt
