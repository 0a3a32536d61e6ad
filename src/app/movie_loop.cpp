#include "app/movie_loop.h"

#include <cstdio>
#include <exception>

#include "app/console_report.h"
#include "app/exit_codes.h"
#include "common/base/message_text.h"
#include "common/base/staged_outputs.h"

namespace fastrt {
namespace {

nlohmann::ordered_json frame_entry(const MovieFrame& frame, const CliOptions& f, bool skipped) {
    nlohmann::ordered_json j;
    j["frame"] = frame.number;
    j["scene"] = frame.scene.empty() ? std::string("(default scene)") : frame.scene;
    j["output"] = output_png_path(f);
    j["skipped"] = skipped;
    return j;
}

}  // namespace

MovieOutcome run_movie_frames(const CliOptions& opt, const MoviePlan& plan, const char* program,
                              const RenderFrame& render, const NextFrame& next_frame) {
    MovieOutcome movie;
    double rendered_seconds = 0.0;
    const int total = static_cast<int>(plan.frames.size());
    for (int i = 0; i < total; ++i) {
        const MovieFrame& frame = plan.frames[static_cast<std::size_t>(i)];
        CliOptions f = frame_options(opt, frame);
        const std::string label = plan.movie ? frame_label(plan, frame) : std::string();
        if (plan.movie && !opt.overwrite && frame_is_finished(f)) {
            ++movie.skipped;
            movie.frames.push_back(frame_entry(frame, f, true));
            if (!opt.quiet) {
                std::fprintf(stderr, "%s: %s: skipped, %s exists (--overwrite renders it)\n",
                             program, label.c_str(),
                             quote_text(output_png_path(f), kMaxQuotedPathChars).c_str());
            }
            continue;
        }
        if (plan.movie) {
            f.movie_progress.frame_text = "frame " + std::to_string(frame.number) + ", " +
                                          std::to_string(i) + "/" + std::to_string(total) +
                                          " frames done";
            f.movie_progress.frames_after = total - i - 1;
            f.movie_progress.frame_cost_seconds =
                movie.rendered > 0 ? rendered_seconds / movie.rendered : -1.0;
        }
        if (next_frame && plan.movie) {
            for (int j = i + 1; j < total; ++j) {
                const MovieFrame& next = plan.frames[static_cast<std::size_t>(j)];
                const CliOptions n = frame_options(opt, next);
                if (!opt.overwrite && frame_is_finished(n)) continue;
                next_frame(n, next.number);
                break;
            }
        }
        nlohmann::ordered_json report;
        FrameOutcome outcome;
        try {
            outcome = render(f, frame.number, plan.movie ? &report : nullptr);
        } catch (const std::exception& e) {
            const int code = report_error(program, e, label);
            if (code == kExitBadInput && plan.movie && opt.keep_going) {
                ++movie.failed;
                nlohmann::ordered_json j = frame_entry(frame, f, false);
                j["error"] = one_line(e.what());
                movie.frames.push_back(j);
                movie.code = kExitBadInput;
                continue;
            }
            movie.code = code;
            return movie;
        }
        if (outcome.code != kExitOk) {
            movie.code = outcome.code;
            return movie;
        }
        ++movie.rendered;
        rendered_seconds += outcome.wall_seconds;
        if (plan.movie) {
            remove_frame_leftovers(f);
            nlohmann::ordered_json j = frame_entry(frame, f, false);
            if (report.is_object()) j.update(report);
            movie.frames.push_back(j);
        }
    }
    movie.finished = true;
    return movie;
}

void write_movie_stats(const std::string& path, const nlohmann::ordered_json& frames,
                       const nlohmann::ordered_json& job) {
    nlohmann::ordered_json j;
    j["frames"] = frames;
    j["job"] = job;
    StagedOutputs outputs;
    outputs.add_file(path, j.dump(2) + "\n");
    outputs.commit();
}

nlohmann::ordered_json movie_job_json(const MovieOutcome& movie, const MoviePlan& plan,
                                      double wall_seconds) {
    nlohmann::ordered_json j;
    j["wall_seconds"] = wall_seconds;
    j["frames"] = plan.frames.size();
    j["frames_rendered"] = movie.rendered;
    j["frames_skipped"] = movie.skipped;
    j["frames_failed"] = movie.failed;
    return j;
}

}  // namespace fastrt
