// The lines both programs write on stderr: the plan (--verbose), the summary of a finished
// render, the line after a stop signal, the one line of an error.
#pragma once

#include <cstdint>
#include <exception>
#include <string>

#include "app/cli_options.h"
#include "app/render_job.h"
#include "common/image/image_metrics.h"
#include "common/render/render_context.h"
#include "master/frame_job.h"

namespace fastrt {

// fastrt --verbose: scene, size, threads, the scene plan, the settings, how the PNG is written.
void print_local_plan(const PreparedRender& job, const RenderContext& context, int threads,
                      bool streamed);

// fastrt's last line: what was written, the times, the rays, the refined pixels.
void print_local_summary(const PreparedRender& job, const FrameJob& frame, double render_seconds,
                         double wall_seconds);

// fastrt-mpi --verbose, from rank 0: scene, size, ranks, the tiles left, the scene plan.
void print_distributed_plan(const char* program, const PreparedRender& job, const FrameJob& frame,
                            int ranks);

// fastrt-mpi's last line: what was written, the frame's time and rays, the tiles.
void print_distributed_summary(const char* program, const PreparedRender& job,
                               const FrameJob& frame, double seconds);

// The last stderr line of a run with --reference.
void print_reference_error(const char* program, const CliOptions& options,
                           const PreparedRender& job, const ImageError& error, double seconds,
                           std::uint64_t rays);

// The line after a stop signal: how far the frame got, where the preview is, how to resume.
void print_interrupted(const char* program, const CliOptions& options, const FrameJob& frame);

// Prints `what` of an exception as the one error line and returns the exit code for it.
// `context` (a movie's "frame 2 of 3 ('f2.json')") leads the message where given.
int report_error(const char* program, const std::exception& e, const std::string& context = {});

}  // namespace fastrt
