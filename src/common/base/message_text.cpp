#include "common/base/message_text.h"

#include <cstdio>

namespace fastrt {
namespace {

// Length of the well-formed UTF-8 sequence at s[i] (1-4), or 0 where the bytes are not one.
std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = byte(i);
    std::size_t n = 0;
    unsigned min_code = 0;
    if (c >= 0xC2 && c <= 0xDF) {
        n = 2, min_code = 0x80;
    } else if (c >= 0xE0 && c <= 0xEF) {
        n = 3, min_code = 0x800;
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4, min_code = 0x10000;
    } else {
        return 0;
    }
    if (i + n > s.size()) return 0;
    unsigned code = c & (0x7F >> n);
    for (std::size_t k = 1; k < n; ++k) {
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
        code = (code << 6) | (byte(i + k) & 0x3F);
    }
    if (code < min_code || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
    return n;
}

void append_hex(std::string& out, unsigned char c) {
    char buf[5];
    std::snprintf(buf, sizeof buf, "\\x%02X", c);
    out += buf;
}

// Appends the escaped form of the character at s[i]; returns how many bytes it used.
std::size_t append_escaped(std::string& out, std::string_view s, std::size_t i, bool quote) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
        switch (c) {
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            case '\\':
                out += quote ? "\\\\" : "\\";
                break;
            case '"':
                out += quote ? "\\\"" : "\"";
                break;
            default:
                if (c < 0x20 || c == 0x7F) {
                    append_hex(out, c);
                } else {
                    out += static_cast<char>(c);
                }
        }
        return 1;
    }
    const std::size_t n = utf8_sequence_length(s, i);
    // U+0080..U+009F (C2 80..C2 9F) are the C1 controls: CSI and OSC among them.
    const bool c1_control = n == 2 && c == 0xC2 && static_cast<unsigned char>(s[i + 1]) < 0xA0;
    if (n == 0 || c1_control) {
        const std::size_t bytes = n == 0 ? 1 : n;
        for (std::size_t k = 0; k < bytes; ++k)
            append_hex(out, static_cast<unsigned char>(s[i + k]));
        return bytes;
    }
    out.append(s.substr(i, n));
    return n;
}

std::string escape(std::string_view text, std::size_t max_chars, bool quote) {
    std::string out;
    std::size_t chars = 0;
    for (std::size_t i = 0; i < text.size(); ++chars) {
        if (max_chars != 0 && chars == max_chars) {
            out += "...";
            break;
        }
        i += append_escaped(out, text, i, quote);
    }
    return out;
}

}  // namespace

std::string printable(std::string_view text, std::size_t max_chars) {
    return escape(text, max_chars, false);
}

std::string quote_text(std::string_view text, std::size_t max_chars) {
    return "\"" + escape(text, max_chars, true) + "\"";
}

std::string one_line(std::string_view message) {
    return escape(message, 0, false);
}

}  // namespace fastrt
