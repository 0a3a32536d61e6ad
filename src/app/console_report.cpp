#include "app/console_report.h"

#include <cstdio>
#include <new>
#include <stdexcept>
#include <string>

#include "app/exit_codes.h"
#include "app/stop_signals.h"
#include "common/base/message_text.h"
#include "common/base/stop_request.h"
#include "common/codec/checkpoint.h"
#include "common/render/scene_plan.h"
#include "common/scene/scene_loader.h"

namespace fastrt {

namespace {

// File names from the command line, shown escaped.
std::string shown_path(const std::string& path) {
    return printable(path, kMaxQuotedPathChars);
}

}  // namespace

void print_local_plan(const PreparedRender& job, const RenderContext& context, int threads,
                      bool streamed) {
    const RenderSettings& s = context.settings();
    std::fprintf(stderr, "fastrt: %s, %dx%d, %d thread(s)\n%s\n",
                 shown_path(job.scene_name).c_str(), context.width(), context.height(), threads,
                 context.plan().describe().c_str());
    std::fprintf(stderr,
                 "settings: aa %s (%d spp, threshold %g), shadows %s (%d samples), max depth %d, "
                 "seed %llu\n",
                 s.adaptive_aa ? "adaptive" : "jittered", s.aa_samples, s.aa_threshold,
                 s.hard_shadows ? "hard" : (s.adaptive_shadows ? "adaptive" : "sampled"),
                 s.shadow_samples, s.max_depth, static_cast<unsigned long long>(s.seed));
    if (s.adaptive_aa) {
        std::fprintf(stderr,
                     "refinement: corners take %dx the light and AO samples; differences within "
                     "%g sigma of their noise do not refine; a refined pixel's corners count as "
                     "%g samples\n",
                     s.corner_sample_factor, s.aa_noise_sigmas, s.aa_corner_weight);
    }
    std::fprintf(stderr, "output: %s\n",
                 streamed ? "PNG encoded as the bands finish (no film)"
                          : "whole film kept, images written at the end");
}

void print_local_summary(const PreparedRender& job, const FrameJob& frame, double render_seconds,
                         double wall_seconds) {
    const RayStats& rays = frame.rays();
    std::fprintf(stderr,
                 "fastrt: wrote %s (%dx%d) in %.2f s render, %.2f s total; %llu rays "
                 "(%.2f M rays/s), %llu refined pixels\n",
                 shown_path(job.png_path).c_str(), job.scene.width, job.scene.height,
                 render_seconds, wall_seconds, static_cast<unsigned long long>(rays.total()),
                 render_seconds > 0.0 ? double(rays.total()) / render_seconds * 1e-6 : 0.0,
                 static_cast<unsigned long long>(rays.refined_pixels));
}

void print_distributed_plan(const char* program, const PreparedRender& job, const FrameJob& frame,
                            int ranks) {
    std::fprintf(stderr, "%s: %s, %dx%d, %d rank(s), %zu tiles of %d rows to render%s\n", program,
                 shown_path(job.scene_name).c_str(), job.scene.width, job.scene.height, ranks,
                 frame.todo().size(), frame.options().tile_rows,
                 frame.resumed_tiles() > 0 ? " (resumed)" : "");
    std::fprintf(stderr, "%s\n", make_scene_plan(job.scene, job.scene.settings).describe().c_str());
}

void print_distributed_summary(const char* program, const PreparedRender& job,
                               const FrameJob& frame, double seconds) {
    const RayStats& rays = frame.rays();
    std::fprintf(stderr,
                 "%s: wrote %s (%dx%d) in %.2f s; %llu rays (%.2f M rays/s), %zu tiles "
                 "(%zu from the checkpoint)\n",
                 program, shown_path(job.png_path).c_str(), job.scene.width, job.scene.height,
                 seconds, static_cast<unsigned long long>(rays.total()),
                 seconds > 0 ? double(rays.total()) / seconds * 1e-6 : 0.0,
                 frame.done_tiles() + frame.resumed_tiles(), frame.resumed_tiles());
}

void print_reference_error(const char* program, const CliOptions& opt, const PreparedRender& job,
                           const ImageError& e, double seconds, std::uint64_t rays) {
    std::fprintf(stderr,
                 "%s: against %s (%s): RMSE %.6g, relative MSE %.6g, PSNR %.2f dB; %.3f s, %llu "
                 "rays\n",
                 program, shown_path(opt.reference_path).c_str(),
                 job.reference_srgb8 ? "8-bit sRGB" : "linear", e.rmse, e.relative_mse, e.psnr_db,
                 seconds, static_cast<unsigned long long>(rays));
}

void print_interrupted(const char* program, const CliOptions& opt, const FrameJob& frame) {
    const std::string how =
        opt.checkpoint_path.empty()
            ? "nothing is kept (use --checkpoint FILE to make renders resumable)"
            : "resume with the same command plus --resume (checkpoint " +
                  shown_path(opt.checkpoint_path) + ")";
    std::fprintf(stderr, "%s: stopped by %s after %zu of %zu tiles; preview in %s; %s\n", program,
                 signal_name(stop_signal()), frame.done_tiles() + frame.resumed_tiles(),
                 frame.todo().size() + frame.resumed_tiles(),
                 shown_path(frame.options().preview_path).c_str(), how.c_str());
}

int report_error(const char* program, const std::exception& e, const std::string& context) {
    // A movie's frame is named first, so that the line says which of many scenes failed.
    const std::string lead = context.empty() ? "" : context + ": ";
    // A stop before the first tile: nothing was rendered, no output was created, and a
    // checkpoint being resumed was only read, so the same command with --resume continues it.
    if (const auto* stop = dynamic_cast<const StopRequested*>(&e)) {
        std::fprintf(stderr,
                     "%s: %sstopped by %s before rendering; nothing written, any checkpoint is "
                     "unchanged\n",
                     program, lead.c_str(), signal_name(stop->signal()));
        return kExitInterrupted;
    }
    // Messages quote their inputs escaped already; one_line() is the net for any that does not.
    const std::string message = one_line(lead + e.what());
    // Input errors already name their file and place; others get the program's name.
    if (dynamic_cast<const SceneError*>(&e) || dynamic_cast<const ImageIoError*>(&e) ||
        dynamic_cast<const CheckpointError*>(&e)) {
        if (context.empty()) {
            std::fprintf(stderr, "%s\n", message.c_str());
        } else {
            std::fprintf(stderr, "%s: %s\n", program, message.c_str());
        }
        return kExitBadInput;
    }
    if (dynamic_cast<const std::invalid_argument*>(&e)) {
        std::fprintf(stderr, "%s: %s\n", program, message.c_str());
        return kExitBadInput;
    }
    // Loading and reading a reference turn bad_alloc into an input error naming the file; one
    // that gets here came later (the film, the BVH, the encoder), for a scene that was valid but
    // is too big for this machine: not the input's fault, nor a bug, so exit 1 and say so.
    if (dynamic_cast<const std::bad_alloc*>(&e)) {
        std::fprintf(stderr,
                     "%s: out of memory while rendering (the scene is valid but too big "
                     "for the memory this process may use)\n",
                     program);
        return kExitFailure;
    }
    std::fprintf(stderr, "%s: internal error: %s\n", program, message.c_str());
    return kExitFailure;
}

}  // namespace fastrt
