// Identifies this build: version, a hash of every source file, compiler and flags. Ranks with
// different build ids may compute different bits, so the master refuses a mix, and a
// checkpoint records the id of the build that wrote it.
#pragma once

#include <string_view>

namespace fastrt {

std::string_view build_id();

}  // namespace fastrt
