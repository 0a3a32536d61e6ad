#include "app/output_pattern.h"

#include <cctype>
#include <stdexcept>

#include "common/base/message_text.h"

namespace fastrt {

OutputPattern::OutputPattern(const std::string& text, const std::string& option) {
    auto refuse = [&](const std::string& why) {
        throw std::invalid_argument(option + ": " + quote_text(text, kMaxQuotedPathChars) + ": " +
                                    why);
    };
    std::string* out = &before_;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            *out += text[i];
            continue;
        }
        if (i + 1 < text.size() && text[i + 1] == '%') {
            *out += '%';
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        const bool zero = j < text.size() && text[j] == '0';
        if (zero) ++j;
        const std::size_t digits_start = j;
        while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j])) != 0) ++j;
        const std::size_t digits = j - digits_start;
        if (j >= text.size() || text[j] != 'd' || digits > 9 || (zero && digits == 0)) {
            refuse("'%' must begin %d, %5d or %05d (the frame number) or be written %%");
        }
        if (has_conversion_) refuse("more than one %d conversion");
        has_conversion_ = true;
        zero_pad_ = zero;
        width_ = digits == 0 ? 0 : std::stoi(text.substr(digits_start, digits));
        out = &after_;
        i = j;
    }
}

std::string OutputPattern::name(int number) const {
    if (!has_conversion_) return before_;
    std::string digits = std::to_string(number);
    if (static_cast<int>(digits.size()) < width_) {
        digits.insert(0, static_cast<std::size_t>(width_) - digits.size(), zero_pad_ ? '0' : ' ');
    }
    return before_ + digits + after_;
}

}  // namespace fastrt
