// Scene text or files that a test expects to fail: the one-line SceneError message each gives.
#pragma once

#include <string>

#include "common/scene/scene_loader.h"

namespace fastrt::testing {

// `text` parsed as a JSON scene file named "scene.json" (the name its messages start with),
// with no base folder for mesh paths.
inline Scene parse(const std::string& text) {
    return parse_scene_json(text, "scene.json", "");
}

// The SceneError message that `load` throws, or "no error" (any other exception escapes, so a
// wrong kind of failure is not mistaken for the expected one).
template <class Load>
std::string scene_error_of(Load&& load) {
    try {
        load();
    } catch (const SceneError& e) {
        return e.what();
    }
    return "no error";
}

inline std::string parse_error(const std::string& text) {
    return scene_error_of([&] { parse(text); });
}

inline std::string load_error(const std::string& path) {
    return scene_error_of([&] { load_scene_file(path); });
}

}  // namespace fastrt::testing
