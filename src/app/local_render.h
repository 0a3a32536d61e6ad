// Rendering in this process alone, each tile with the renderer's threads: fastrt's whole run,
// and the tile loop that fastrt-mpi with a single rank shares.
#pragma once

#include <functional>

#include "app/cli_options.h"
#include "master/frame_job.h"
#include "worker/tile_renderer.h"

namespace fastrt {

// Renders a FrameJob's tiles one after another. Returns false when `interrupted()` stopped it
// before the last tile.
bool render_locally(FrameJob& job, TileRenderer& renderer,
                    const std::function<bool()>& interrupted);

// fastrt: load, render, write the images and the report, print the summary. Returns the exit
// code (kExitInterrupted after a stop signal, with the checkpoint flushed and the preview
// written); input errors throw, for report_error.
int run_local(const CliOptions& options);

}  // namespace fastrt
