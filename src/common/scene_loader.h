// Scene files to validated Scene data. Every input error is a SceneError whose message is one
// line that names the file and the place: "file:line:col: ..." for syntax, "file: json.path: ..."
// for values. Library code throws; only main() decides how to exit.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "common/scene.h"

namespace fastrt {

class SceneError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Loads a scene file; the format is chosen by extension (.json). Mesh files named inside are
// resolved relative to the scene file's folder.
Scene load_scene_file(const std::string& path);

// Parses JSON scene text. `source_name` is used in error messages; `base_dir` resolves
// relative mesh file paths.
Scene parse_scene_json(std::string_view text, const std::string& source_name,
                       const std::string& base_dir);

// The bundled default scene (scenes/default.json compiled into the program).
Scene load_default_scene();

}  // namespace fastrt
