// Replays saved fuzz inputs through the fuzzed entry points in an ordinary build:
//   fastrt_fuzz_replay <scene_json|scene_tachyon|scene_ac3d|obj> <folder>...
// Every regular file in the folders is fed to the entry point. Exit 0 when all return (only
// the loader's own input error may escape the loader); 1, naming the file, when any other
// exception escapes. A crash ends the process, which ctest reports as a failure.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_entry.h"

namespace {

std::vector<std::string> files_in(const std::vector<std::string>& folders) {
    std::vector<std::string> files;
    for (const std::string& folder : folders) {
        if (!std::filesystem::is_directory(folder)) continue;
        for (const auto& entry : std::filesystem::directory_iterator(folder)) {
            if (entry.is_regular_file()) files.push_back(entry.path().string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s <scene_json|scene_tachyon|scene_ac3d|obj> <folder>...\n",
                     argv[0]);
        return 2;
    }
    const std::string target = argv[1];
    int (*entry)(const std::uint8_t*, std::size_t) = nullptr;
    if (target == "scene_json") entry = fastrt::fuzz::scene_json;
    if (target == "scene_tachyon") entry = fastrt::fuzz::scene_tachyon;
    if (target == "scene_ac3d") entry = fastrt::fuzz::scene_ac3d;
    if (target == "obj") entry = fastrt::fuzz::obj;
    if (entry == nullptr) {
        std::fprintf(stderr, "%s: unknown target \"%s\"\n", argv[0], target.c_str());
        return 2;
    }
    const std::vector<std::string> files =
        files_in(std::vector<std::string>(argv + 2, argv + argc));
    int failures = 0;
    for (const std::string& file : files) {
        const std::string bytes = read_bytes(file);
        try {
            entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s: escaped: %s\n", file.c_str(), e.what());
            ++failures;
        } catch (...) {
            std::fprintf(stderr, "%s: escaped: a non-standard exception\n", file.c_str());
            ++failures;
        }
    }
    std::printf("%s: %zu inputs, %d failures\n", target.c_str(), files.size(), failures);
    return failures == 0 ? 0 : 1;
}
