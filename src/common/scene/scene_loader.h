// Scene files to validated Scene data. Every input error is a SceneError whose message is one
// line that names the file and the place: "file:line:col: ..." for syntax, "file: json.path: ..."
// for values. Library code throws; only main() decides how to exit.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/scene/scene.h"

namespace fastrt {

class SceneError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// How to load a scene file. `lenient` matters to Tachyon files only (docs/tachyon.md): a
// keyword outside fastrt's subset whose grammar is known is skipped with a warning instead of
// being an error. Warnings are one line each ("file:line:col: warning: ..."), handed to `warn`
// (dropped when it is empty); the library never prints.
// `files_read`, when set, collects the path of every file the load read (the scene file, then
// its mesh and INCLUDE files, as resolved against the scene's folder), so that the caller can
// refuse outputs that would overwrite one of them.
struct SceneLoadOptions {
    bool lenient = false;
    std::function<void(const std::string&)> warn;
    std::vector<std::string>* files_read = nullptr;
};

// Loads a scene file; the format is chosen by extension (.json, .dat for Tachyon's scene
// language, or .ac for AC3D models as Tachyon reads them; case-insensitive). Mesh and include files
// named inside are resolved relative to the scene file's folder. A std::bad_alloc while loading
// becomes the SceneError "<path>: out of memory loading the scene" (the input asked for more than
// the machine has).
Scene load_scene_file(const std::string& path, const SceneLoadOptions& options = {});

// The whole of a scene (or included) file of at most `max_bytes` (input_limits.h; `kind` names
// it in the error, "a JSON scene"). Errors are SceneErrors of one line: "<error_prefix>is not a
// regular file" (a directory, FIFO or device), "<error_prefix>is N bytes, more than the 4 GiB
// limit for <kind>" (from stat, before a byte is read; a file that grows while it is read is
// cut off the same way), "<error_prefix>cannot open<what> (reason)", "<error_prefix>cannot
// read<what> (reason)" and "<error_prefix>out of memory reading it (N bytes)".
std::string read_scene_text(const std::string& path, const std::string& error_prefix,
                            std::uint64_t max_bytes, const std::string& kind,
                            const std::string& what = "");

// The checks read_scene_text makes before it reads, and the open file: "is not a regular
// file", the size limit, "cannot open<what> (reason)". Closed on every way out.
using ScopedFile = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;
ScopedFile open_scene_file(const std::string& path, const std::string& error_prefix,
                           std::uint64_t max_bytes, const std::string& kind,
                           const std::string& what = "");

// Parses JSON scene text. `source_name` is used in error messages; `base_dir` resolves
// relative mesh file paths; the mesh files read are appended to `files_read` when it is set.
Scene parse_scene_json(std::string_view text, const std::string& source_name,
                       const std::string& base_dir, std::vector<std::string>* files_read = nullptr);

// The bundled default scene (scenes/default.json compiled into the program).
Scene load_default_scene();

}  // namespace fastrt
