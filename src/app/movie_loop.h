// The frame loop both programs share: each frame of a MoviePlan skipped (done before), or
// rendered by the program's own frame function with that frame's options; a bad frame ends
// the job before it renders, or with --keep-going is reported and passed over.
#pragma once

#include <functional>

#include <nlohmann/json.hpp>

#include "app/movie_plan.h"

namespace fastrt {

// What one frame's render gives the loop. Input errors found before the frame renders are
// thrown instead (the loop reports them, naming the frame).
struct FrameOutcome {
    int code = 0;                   // kExitOk, or the exit code that ends the job now
    nlohmann::ordered_json report;  // the frame's --stats object, in a movie with --stats
    double wall_seconds = 0.0;      // from the frame's start to its outputs' commit
};

// Renders one frame. `report`, when not null, receives the frame's --stats object instead of
// the frame writing a stats file of its own (a movie writes one for the job).
// `number` is the frame's number (1 for a single scene).
using RenderFrame = std::function<FrameOutcome(const CliOptions& frame, int number,
                                               nlohmann::ordered_json* report)>;

struct MovieOutcome {
    int code = 0;  // kExitOk; kExitBadInput after --keep-going passed over a frame; or the code
                   // of the frame that ended the job
    nlohmann::ordered_json frames = nlohmann::ordered_json::array();  // --stats "frames"
    int rendered = 0;
    int skipped = 0;
    int failed = 0;
    bool finished = false;  // every frame was rendered, skipped or (--keep-going) passed over
};

// Called before each frame is rendered with the options and number of the frame the loop will
// render after it (one not already finished), where there is one: the program may load it
// ahead, as long as an error in it is reported only when its turn comes.
using NextFrame = std::function<void(const CliOptions& next, int number)>;

MovieOutcome run_movie_frames(const CliOptions& options, const MoviePlan& plan, const char* program,
                              const RenderFrame& render, const NextFrame& next_frame = {});

// A movie's --stats file: {"frames": [...], "job": {...}}, written whole or not at all.
void write_movie_stats(const std::string& path, const nlohmann::ordered_json& frames,
                       const nlohmann::ordered_json& job);

// The "job" object's common part: the job's wall seconds and the frame counts.
nlohmann::ordered_json movie_job_json(const MovieOutcome& movie, const MoviePlan& plan,
                                      double wall_seconds);

}  // namespace fastrt
