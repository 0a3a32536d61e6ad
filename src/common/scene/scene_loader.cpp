// Scene files by format: JSON (json_scene.cpp), Tachyon (tachyon/), AC3D (ac3d/), and the
// bundled default.
#include "common/scene/scene_loader.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <new>

#include "common/base/file_io.h"
#include "common/base/input_limits.h"
#include "common/base/message_text.h"
#include "common/base/stop_request.h"
#include "common/scene/ac3d/ac3d_loader.h"
#include "common/scene/default_scene.h"
#include "common/scene/tachyon/tachyon_loader.h"

namespace fastrt {

ScopedFile open_scene_file(const std::string& path, const std::string& error_prefix,
                           std::uint64_t max_bytes, const std::string& kind,
                           const std::string& what) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        throw SceneError(error_prefix + "is not a regular file");
    }
    if (const auto excess = file_size_excess(path, max_bytes, kind)) {
        throw SceneError(error_prefix + *excess);
    }
    ScopedFile file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) {
        throw SceneError(error_prefix + "cannot open" + what + " (" + std::strerror(errno) + ")");
    }
    return file;
}

std::string read_scene_text(const std::string& path, const std::string& error_prefix,
                            std::uint64_t max_bytes, const std::string& kind,
                            const std::string& what) {
    // Closed on every way out, a stop request's exception included.
    const ScopedFile file = open_scene_file(path, error_prefix, max_bytes, kind, what);
    struct stat st {};
    if (::fstat(::fileno(file.get()), &st) != 0) st.st_size = 0;
    std::string text;
    bool too_long = false;
    try {
        if (st.st_size > 0) text.reserve(static_cast<std::size_t>(st.st_size));
        char buffer[65536];
        std::size_t n;
        while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
            throw_if_stop_requested();
            if (text.size() + n > max_bytes) {
                too_long = true;
                break;
            }
            text.append(buffer, n);
        }
    } catch (const std::bad_alloc&) {
        throw SceneError(error_prefix + "out of memory reading it (" + std::to_string(st.st_size) +
                         " bytes)");
    }
    const bool failed = std::ferror(file.get()) != 0;
    const int error = errno;
    if (too_long) {
        throw SceneError(error_prefix + "grew past the " + byte_limit_text(max_bytes) +
                         " limit for " + kind + " while it was read");
    }
    if (failed) {
        throw SceneError(error_prefix + "cannot read" + what + " (" + std::strerror(error) + ")");
    }
    return text;
}

namespace {

Scene load_by_format(const std::string& path, const SceneLoadOptions& options) {
    const std::string ext = lower_extension(path);
    if (ext == ".dat") return load_scene_tachyon_file(path, options);
    if (ext == ".ac") return load_scene_ac3d_file(path, options);
    const std::string shown_path = printable(path, kMaxQuotedPathChars);
    if (ext != ".json") {
        throw SceneError(shown_path + ": unknown scene format (expected .json, .dat or .ac)");
    }
    const std::string text =
        read_scene_text(path, shown_path + ": ", kMaxJsonSceneBytes, "a JSON scene", " scene file");
    if (options.files_read) options.files_read->push_back(path);
    return parse_scene_json(text, path, std::filesystem::path(path).parent_path().string(),
                            options.files_read);
}

}  // namespace

Scene load_scene_file(const std::string& path, const SceneLoadOptions& options) {
    // Whatever the loader holds is the scene's: running out of memory is the input's size.
    try {
        return load_by_format(path, options);
    } catch (const std::bad_alloc&) {
        throw SceneError(printable(path, kMaxQuotedPathChars) +
                         ": out of memory loading the scene");
    }
}

Scene load_default_scene() {
    return parse_scene_json(default_scene_json(), kDefaultSceneName, "");
}

}  // namespace fastrt
