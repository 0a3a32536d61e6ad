// fastrt: render a scene on this machine's cores (threads only, no MPI).
#include <chrono>
#include <cstdio>
#include <optional>

#include "app/cli_options.h"
#include "app/local_render.h"
#include "app/render_job.h"
#include "app/run_report.h"
#include "app/stop_signals.h"
#include "common/base/build_info.h"
#include "common/codec/scene_codec.h"
#include "common/render/render_context.h"
#include "master/tile_scheduler.h"
#include "worker/tile_renderer.h"

namespace fastrt {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void print_plan(const PreparedRender& job, const RenderContext& context, int threads,
                bool streamed) {
    const RenderSettings& s = context.settings();
    std::fprintf(stderr, "fastrt: %s, %dx%d, %d thread(s)\n%s\n", job.scene_name.c_str(),
                 context.width(), context.height(), threads, context.plan().describe().c_str());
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

int run(const CliOptions& opt) {
    const auto t_start = std::chrono::steady_clock::now();
    // From the start: a stop requested while the scene loads ends the render before its
    // first tile, with the same message, instead of killing the process.
    install_stop_signal_handlers();
    PreparedRender job = prepare_render(opt);
    const int threads = resolve_thread_count(opt);
    const int width = job.scene.width;
    const int height = job.scene.height;
    const std::uint64_t fingerprint = render_fingerprint(job.scene, job.scene.settings, build_id());
    // The PNG alone is encoded as the bands finish; anything else that needs the whole image
    // (EXR, reference, heat map, previews, checkpoints) keeps the film.
    std::optional<StreamedPng> stream;
    if (can_stream_png(opt)) stream.emplace(job.png_path, width, height);
    FrameJob frame(width, height, fingerprint, std::string(build_id()),
                   frame_job_options(opt, default_tile_shape(width, height, 1)),
                   stream ? &*stream : nullptr);
    const RenderContext context(job.scene, job.scene.settings);
    const double load_seconds = seconds_since(t_start);
    if (opt.verbose && !opt.quiet) print_plan(job, context, threads, stream.has_value());

    const auto t_render = std::chrono::steady_clock::now();
    TileRenderer renderer(context, threads);
    const bool complete = render_locally(frame, renderer, [] { return stop_signal() != 0; });
    frame.finish_progress();
    const double render_seconds = seconds_since(t_render);
    if (!complete) {
        frame.flush_for_interruption();
        if (stream) stream->finish_as_preview(frame.options().preview_path);
        print_interrupted("fastrt", opt, frame);
        return kExitInterrupted;
    }

    if (stream) {
        stream->finish();
    } else {
        write_images(opt, job, frame.film());
    }
    const double wall_seconds = seconds_since(t_start);
    std::optional<ImageError> error;
    if (!opt.reference_path.empty()) error = reference_error(job, frame.film().image());
    if (!opt.stats_path.empty()) {
        const nlohmann::ordered_json j =
            stats_json(opt, job, frame, threads, load_seconds, render_seconds, wall_seconds, error);
        write_text_file(opt.stats_path, j.dump(2) + "\n");
    }

    if (!opt.quiet) {
        const RayStats& rays = frame.rays();
        std::fprintf(stderr,
                     "fastrt: wrote %s (%dx%d) in %.2f s render, %.2f s total; %llu rays "
                     "(%.2f M rays/s), %llu refined pixels\n",
                     job.png_path.c_str(), width, height, render_seconds, wall_seconds,
                     static_cast<unsigned long long>(rays.total()),
                     render_seconds > 0.0 ? double(rays.total()) / render_seconds * 1e-6 : 0.0,
                     static_cast<unsigned long long>(rays.refined_pixels));
        if (error) print_reference_error("fastrt", opt, job, *error, render_seconds, rays.total());
    }
    return kExitOk;
}

}  // namespace
}  // namespace fastrt

int main(int argc, char** argv) {
    using namespace fastrt;
    CLI::App app("fastrt: a fast adaptive ray tracer (threads on one machine)", "fastrt");
    CliOptions options;
    add_cli_options(app, options);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "fastrt: %s\n", e.what());
        return kExitBadInput;
    }
    try {
        return run(options);
    } catch (const std::exception& e) {
        return report_error("fastrt", e);
    }
}
