// Tachyon's scene language (.dat, as Tachyon's own examples and VMD write it) to a Scene. The
// subset, the mapping onto fastrt's model and what --lenient skips are in docs/tachyon.md.
// Every problem is a SceneError with one line "file:line:col: message".
#pragma once

#include <string>
#include <string_view>

#include "common/scene/scene.h"
#include "common/scene/scene_loader.h"

namespace fastrt {

// Parses Tachyon scene text. `source_name` is used in messages; INCLUDE paths are resolved
// relative to `base_dir`.
Scene parse_scene_tachyon(std::string_view text, const std::string& source_name,
                          const std::string& base_dir, const SceneLoadOptions& options = {});

// Reads and parses a Tachyon scene file.
Scene load_scene_tachyon_file(const std::string& path, const SceneLoadOptions& options = {});

}  // namespace fastrt
