#include "app/frame_range.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <stdexcept>

#include "common/base/message_text.h"

namespace fastrt {
namespace {

[[noreturn]] void refuse(const std::string& part, const std::string& why) {
    throw std::invalid_argument("--frame-range: " + quote_text(part) + ": " + why);
}

// A frame number or step: decimal digits only, at least 1.
int read_number(const std::string& text, const std::string& part, const char* what) {
    if (text.empty() || !std::all_of(text.begin(), text.end(),
                                     [](unsigned char c) { return std::isdigit(c) != 0; })) {
        refuse(part,
               std::string("expected ") + what + " (a whole number), got " + quote_text(text));
    }
    long long value = 0;
    for (const char c : text) {
        value = value * 10 + (c - '0');
        if (value > std::numeric_limits<int>::max()) refuse(part, std::string(what) + " too large");
    }
    if (value == 0) {
        refuse(part, std::string(what) + " 0: " +
                         (std::string(what) == "a step" ? "it must be at least 1"
                                                        : "frames are numbered from 1"));
    }
    return static_cast<int>(value);
}

}  // namespace

std::vector<int> parse_frame_range(const std::string& spec, int frame_count) {
    std::vector<bool> chosen(static_cast<std::size_t>(std::max(frame_count, 0)) + 1, false);
    if (spec.empty()) {
        std::fill(chosen.begin() + 1, chosen.end(), true);
    } else {
        std::size_t begin = 0;
        while (true) {
            const std::size_t comma = spec.find(',', begin);
            const std::string part =
                spec.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
            if (part.empty()) refuse(spec, "an empty part (two commas, or one at an end)");
            const std::size_t dash = part.find('-');
            int first = 0;
            int last = 0;
            int step = 1;
            if (dash == std::string::npos) {
                first = last = read_number(part, part, "a frame number");
            } else {
                first = read_number(part.substr(0, dash), part, "a frame number");
                const std::string rest = part.substr(dash + 1);
                const std::size_t x = rest.find('x');
                last = read_number(rest.substr(0, x), part, "a frame number");
                if (x != std::string::npos) step = read_number(rest.substr(x + 1), part, "a step");
                if (last < first)
                    refuse(part, "a reversed range (the first frame is after the last)");
            }
            if (last > frame_count) {
                refuse(part, "frame " + std::to_string(last) + " is past the end: there are " +
                                 std::to_string(frame_count) + " frames");
            }
            for (long long f = first; f <= last; f += step)
                chosen[static_cast<std::size_t>(f)] = true;
            if (comma == std::string::npos) break;
            begin = comma + 1;
        }
    }
    std::vector<int> frames;
    for (int f = 1; f <= frame_count; ++f) {
        if (chosen[static_cast<std::size_t>(f)]) frames.push_back(f);
    }
    if (frames.empty()) {
        throw std::invalid_argument("--frame-range: " + quote_text(spec) +
                                    " selects no frame (the movie has none)");
    }
    return frames;
}

}  // namespace fastrt
