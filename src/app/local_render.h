// Renders a FrameJob's tiles in this process, one after another, each with the renderer's
// threads: fastrt, and fastrt-mpi with a single rank.
#pragma once

#include <functional>

#include "master/frame_job.h"
#include "worker/tile_renderer.h"

namespace fastrt {

// Returns false when `interrupted()` stopped it before the last tile.
bool render_locally(FrameJob& job, TileRenderer& renderer,
                    const std::function<bool()>& interrupted);

}  // namespace fastrt
