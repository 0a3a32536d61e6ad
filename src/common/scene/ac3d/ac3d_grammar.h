// AC3D's grammar (the "AC3Db" format of AC3D 4 and Tachyon's reader, demosrc/ac3dparse.c):
// the header, then MATERIAL lines and OBJECT blocks in any order; an OBJECT's lines, then its
// kids. Every count is checked against the bytes left before anything is allocated.
#pragma once

#include <string>
#include <string_view>

#include "common/scene/ac3d/ac3d_model.h"
#include "common/scene/scene_loader.h"

namespace fastrt::ac3d {

// OBJECTs nested deeper than this are refused (each level is a frame of the reader's stack).
inline constexpr int kMaxObjectDepth = 256;

Model read_model(std::string_view text, const std::string& source, const SceneLoadOptions& options);

}  // namespace fastrt::ac3d
