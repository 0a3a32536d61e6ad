#include "app/option_suggestion.h"

#include <algorithm>
#include <cctype>
#include <cstdint>

namespace fastrt {
namespace {

// Lower case, '_' as '-', without leading dashes or a trailing "=value".
std::string normalised(std::string_view text) {
    while (!text.empty() && text.front() == '-') text.remove_prefix(1);
    text = text.substr(0, text.find('='));
    std::string out;
    for (const char c : text) {
        out += c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return out;
}

std::vector<std::string_view> words(std::string_view name) {
    std::vector<std::string_view> out;
    std::size_t start = 0;
    while (start <= name.size()) {
        const std::size_t end = std::min(name.find('-', start), name.size());
        if (end > start) out.push_back(name.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

// How many edits still read as a slip of the keyboard: 1 in a short name, 2 from 6 letters.
std::size_t tolerance(std::size_t length) {
    return length >= 6 ? 2 : 1;
}

}  // namespace

std::size_t option_edit_distance(std::string_view a, std::string_view b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i) {
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[n][m];
}

std::vector<std::string> suggest_options(std::string_view typed,
                                         const std::vector<KnownOptionName>& known) {
    const std::string name = normalised(typed);
    if (name.empty()) return {};
    // Score: the edit distance to the whole name; a name one of whose words of at least 4
    // letters ("aa" would match anything short) is within 1 of what was typed scores 2, as a
    // whole name 2 edits away does: "--sample" may mean any of the sample counts. Only the
    // best score is suggested.
    struct Candidate {
        std::size_t score;
        std::size_t order;
        const std::string* flag;
    };
    std::vector<Candidate> close;
    for (std::size_t i = 0; i < known.size(); ++i) {
        const std::string& k = known[i].name;
        std::size_t best = SIZE_MAX;
        const std::size_t whole = option_edit_distance(name, k);
        if (whole <= tolerance(std::min(name.size(), k.size()))) best = whole;
        if (name.size() >= 4 && best > 2) {
            for (const std::string_view w : words(k)) {
                if (w.size() >= 4 && w.size() < k.size() && option_edit_distance(name, w) <= 1) {
                    best = 2;
                }
            }
        }
        if (best != SIZE_MAX) close.push_back({best, i, &known[i].flag});
    }
    std::stable_sort(close.begin(), close.end(),
                     [](const Candidate& a, const Candidate& b) { return a.score < b.score; });
    std::vector<std::string> out;
    for (const Candidate& c : close) {
        if (c.score > close.front().score || out.size() == 4) break;
        if (std::find(out.begin(), out.end(), *c.flag) == out.end()) out.push_back(*c.flag);
    }
    return out;
}

std::string suggestion_text(const std::vector<std::string>& flags) {
    if (flags.empty()) return "";
    std::string text = "did you mean ";
    for (std::size_t i = 0; i < flags.size(); ++i) {
        if (i > 0) text += i + 1 == flags.size() ? " or " : ", ";
        text += flags[i];
    }
    return text + "?";
}

}  // namespace fastrt
