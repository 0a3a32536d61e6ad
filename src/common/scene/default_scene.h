// The bundled default scene (source: scenes/default.json, compiled in by CMake).
#pragma once

#include <string_view>

namespace fastrt {

// The JSON text of scenes/default.json as it was at build time.
std::string_view default_scene_json();

// The name errors and --verbose use for the embedded scene.
inline constexpr const char* kDefaultSceneName = "scenes/default.json";

}  // namespace fastrt
