// The fuzzed entry points of the scene loaders, shared by the libFuzzer targets (built with
// clang and -fsanitize=fuzzer) and by the regression replay that runs in every build. Each one
// feeds `data` to a loader and catches the loader's own input error (SceneError, ObjError);
// anything else that escapes, and any crash or sanitizer report, is a finding.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fastrt::fuzz {

// parse_scene_json on the bytes; relative mesh files resolve against tests/scenes/good.
int scene_json(const std::uint8_t* data, std::size_t size);

// parse_scene_tachyon on the bytes, strict and then lenient; INCLUDE resolves against
// tests/scenes/good.
int scene_tachyon(const std::uint8_t* data, std::size_t size);

// parse_scene_ac3d on the bytes.
int scene_ac3d(const std::uint8_t* data, std::size_t size);

// read_obj_mesh on the bytes, through an istream.
int obj(const std::uint8_t* data, std::size_t size);

}  // namespace fastrt::fuzz
