#include "app/frame_list.h"

#include <filesystem>
#include <fstream>

#include "common/base/input_limits.h"
#include "common/base/message_text.h"
#include "common/scene/scene_loader.h"

namespace fastrt {
namespace {

// A list names scenes, not their contents: a million frames of long paths fit in far less.
constexpr std::uint64_t kMaxFrameListBytes = 256ull * 1024 * 1024;

bool blank(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

}  // namespace

std::vector<std::string> read_frame_list(const std::string& list_path) {
    const std::string shown = printable(list_path, kMaxQuotedPathChars);
    if (const auto excess = file_size_excess(list_path, kMaxFrameListBytes, "a frame list")) {
        throw SceneError(shown + ": " + *excess);
    }
    std::ifstream in(list_path, std::ios::binary);
    if (!in || std::filesystem::is_directory(list_path)) {
        throw SceneError(shown + ": cannot read the frame list (--frames)");
    }
    const std::filesystem::path folder = std::filesystem::path(list_path).parent_path();
    std::vector<std::string> scenes;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::size_t a = 0;
        while (a < line.size() && blank(line[a])) ++a;
        std::size_t b = line.size();
        while (b > a && blank(line[b - 1])) --b;
        if (a == b || line[a] == '#') continue;
        const std::string entry = line.substr(a, b - a);
        const std::size_t gap = entry.find_first_of(" \t");
        if (gap != std::string::npos) {
            throw SceneError(
                shown + ":" + std::to_string(number) + ":" + std::to_string(a + gap + 2) +
                ": one scene path per line; options after it (" +
                quote_text(entry.substr(gap + 1)) + ") are for fastrt-frames.sbatch, not --frames");
        }
        const std::filesystem::path p(entry);
        scenes.push_back(entry == "-" || p.is_absolute() ? entry : (folder / p).string());
    }
    if (in.bad()) throw SceneError(shown + ": cannot read the frame list (--frames)");
    if (scenes.empty()) throw SceneError(shown + ": the frame list names no scene");
    return scenes;
}

}  // namespace fastrt
