// Scene files by format: JSON (json_scene.cpp), Tachyon (tachyon/), and the bundled default.
#include "common/scene/scene_loader.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/base/file_io.h"
#include "common/base/message_text.h"
#include "common/scene/default_scene.h"
#include "common/scene/tachyon/tachyon_loader.h"

namespace fastrt {

std::string read_scene_text(const std::string& path, const std::string& error_prefix,
                            const std::string& what) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        throw SceneError(error_prefix + "is not a regular file");
    }
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) {
        throw SceneError(error_prefix + "cannot open" + what + " (" + std::strerror(errno) + ")");
    }
    std::string text;
    if (st.st_size > 0) text.reserve(static_cast<std::size_t>(st.st_size));
    char buffer[65536];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, n);
    const bool failed = std::ferror(file) != 0;
    const int error = errno;
    std::fclose(file);
    if (failed) {
        throw SceneError(error_prefix + "cannot read" + what + " (" + std::strerror(error) + ")");
    }
    return text;
}

Scene load_scene_file(const std::string& path, const SceneLoadOptions& options) {
    const std::string ext = lower_extension(path);
    if (ext == ".dat") return load_scene_tachyon_file(path, options);
    const std::string shown_path = printable(path, kMaxQuotedPathChars);
    if (ext != ".json") {
        throw SceneError(shown_path + ": unknown scene format (expected .json or .dat)");
    }
    const std::string text = read_scene_text(path, shown_path + ": ", " scene file");
    if (options.files_read) options.files_read->push_back(path);
    return parse_scene_json(text, path, std::filesystem::path(path).parent_path().string(),
                            options.files_read);
}

Scene load_default_scene() {
    return parse_scene_json(default_scene_json(), kDefaultSceneName, "");
}

}  // namespace fastrt
