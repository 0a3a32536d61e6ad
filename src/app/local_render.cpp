#include "app/local_render.h"

#include <chrono>
#include <optional>

#include "app/console_report.h"
#include "app/job_timeline.h"
#include "app/movie_loop.h"
#include "app/render_job.h"
#include "app/run_report.h"
#include "app/stop_signals.h"
#include "app/thread_policy.h"
#include "common/base/build_info.h"
#include "common/base/stop_request.h"
#include "common/codec/scene_codec.h"
#include "common/render/render_context.h"

namespace fastrt {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

bool render_locally(FrameJob& job, TileRenderer& renderer,
                    const std::function<bool()>& interrupted) {
    for (const Tile& tile : job.todo()) {
        if (interrupted()) return false;
        const auto t0 = Clock::now();
        try {
            const TileResult result = renderer.render(tile);
            job.accept(result, seconds_since(t0));
        } catch (const StopRequested&) {
            // The tile was abandoned inside: it is not counted done, so the checkpoint and
            // --resume stay exact.
            return false;
        }
    }
    return true;
}

namespace {

// One frame: load, render, write the images (and the report, or give it to `report`).
FrameOutcome render_local_frame(const CliOptions& opt, int /*number*/,
                                nlohmann::ordered_json* report) {
    const auto t_start = Clock::now();
    JobTimeline timeline(t_start);
    PreparedRender job = prepare_render(opt);
    timeline.mark("scene_loaded");
    const int threads = threads_for_process(opt.threads, affinity_cpu_count());
    const int width = job.scene.width;
    const int height = job.scene.height;
    const std::uint64_t fingerprint = render_fingerprint(job.scene, job.scene.settings, build_id());
    // Before any output or checkpoint is opened: a stop during the BVH build leaves nothing.
    const RenderSettings settings = job.scene.settings;
    const RenderContext context(job.take_scene(), settings);
    timeline.mark("bvh_built");
    // The PNG alone is encoded as the bands finish; anything else that needs the whole image
    // (EXR, reference, heat map, previews, checkpoints) keeps the film.
    std::optional<StreamedPng> stream;
    if (can_stream_png(opt)) stream.emplace(job.png_path, width, height);
    FrameJob frame(width, height, fingerprint, std::string(build_id()),
                   frame_job_options(opt, default_tile_shape(width, height, 1)),
                   stream ? &*stream : nullptr);
    const double load_seconds = seconds_since(t_start);
    if (opt.verbose && !opt.quiet) print_local_plan(job, context, threads, stream.has_value());

    const auto t_render = Clock::now();
    TileRenderer renderer(context, threads);
    const bool complete = render_locally(frame, renderer, [] { return stop_signal() != 0; });
    frame.finish_progress();
    const double render_seconds = seconds_since(t_render);
    if (complete) timeline.mark("last_tile_done");
    if (!complete) {
        frame.flush_for_interruption();
        if (stream) stream->finish_as_preview(frame.options().preview_path);
        print_interrupted("fastrt", opt, frame);
        return FrameOutcome{kExitInterrupted, {}, seconds_since(t_start)};
    }

    // Every output complete under its temporary name first, then all renamed: a failure on
    // the way (a full disk) leaves none of them under its name.
    StagedOutputs outputs;
    if (stream) {
        stream->finish(outputs);
    } else {
        stage_images(opt, job, frame.film(), outputs);
    }
    timeline.mark("image_encoded");
    const double wall_seconds = seconds_since(t_start);
    std::optional<ImageError> error;
    if (!opt.reference_path.empty()) error = reference_error(job, frame.film().image());
    if (!opt.stats_path.empty()) {
        nlohmann::ordered_json j =
            stats_json(opt, job, frame, threads, load_seconds, render_seconds, wall_seconds, error);
        timeline.mark("report");
        j["timeline"] = timeline_json(timeline.events());
        if (report != nullptr) {
            *report = std::move(j);
        } else {
            outputs.add_file(opt.stats_path, j.dump(2) + "\n");
        }
    }
    outputs.commit();
    timeline.mark("outputs_written");
    if (opt.verbose && !opt.quiet) print_timeline(stderr, "fastrt", "job", timeline.events());
    if (!opt.quiet) {
        print_local_summary(job, frame, render_seconds, wall_seconds);
        if (error) {
            print_reference_error("fastrt", opt, job, *error, render_seconds, frame.rays().total());
        }
    }
    return FrameOutcome{kExitOk, {}, seconds_since(t_start)};
}

}  // namespace

int run_local(const CliOptions& opt) {
    const auto t_start = Clock::now();
    // From the start: a stop requested while a scene loads ends the render before its first
    // tile, with the same message, instead of killing the process.
    install_stop_signal_handlers();
    const MoviePlan plan = plan_movie(opt);
    const MovieOutcome movie = run_movie_frames(opt, plan, "fastrt", render_local_frame);
    if (plan.movie && movie.finished && !opt.stats_path.empty()) {
        write_movie_stats(opt.stats_path, movie.frames,
                          movie_job_json(movie, plan, seconds_since(t_start)));
    }
    return movie.code;
}

}  // namespace fastrt
