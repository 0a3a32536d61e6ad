// AC3D scene files (.ac), as Tachyon's own reader reads them (docs/ac3d.md). Every problem is
// a SceneError of one line "file:line:col: message".
#pragma once

#include <string>
#include <string_view>

#include "common/scene/scene.h"
#include "common/scene/scene_loader.h"

namespace fastrt {

// Parses AC3D text; `source_name` is used in messages.
Scene parse_scene_ac3d(std::string_view text, const std::string& source_name,
                       const SceneLoadOptions& options = {});

// Reads and parses an AC3D file.
Scene load_scene_ac3d_file(const std::string& path, const SceneLoadOptions& options = {});

}  // namespace fastrt
