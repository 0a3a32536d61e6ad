// A movie: several scenes rendered one after another in one job, each a frame with its own
// outputs (docs/architecture.md, "The frame loop"). This file turns the command line into the
// frames to render and each frame's own options; the programs' frame loops do the rendering.
#pragma once

#include <string>
#include <vector>

#include "app/cli_options.h"

namespace fastrt {

struct MovieFrame {
    int number = 1;     // its 1-based position in the scene list
    std::string scene;  // as given (a list's relative paths made relative to its folder)
};

struct MoviePlan {
    // --frames, or more than one scene: frames that are done are skipped, messages name the
    // frame, --stats holds a list. One scene on the command line is not a movie.
    bool movie = false;
    int list_size = 1;
    std::vector<MovieFrame> frames;  // the selected ones, in order
};

// The frames the command line asks for, its patterns checked: -o, --exr, --heatmap and
// --checkpoint each hold at most one conversion (app/output_pattern.h); with more than one
// frame, -o is required and each of them given needs the conversion, and --reference is
// refused. Reads --frames. Throws std::invalid_argument ("-o: ...", "--frame-range: ...") or
// SceneError (the list).
MoviePlan plan_movie(const CliOptions& options);

// The options of one frame: its scene, and every output pattern made its name.
CliOptions frame_options(const CliOptions& options, const MovieFrame& frame);

// A movie's frame that an earlier run finished: its PNG exists and its checkpoint (if the
// frame has one) does not. `frame` is frame_options()'s.
bool frame_is_finished(const CliOptions& frame);

// After a movie's frame is written: its checkpoint and preview are removed, so that the frame
// counts as finished (frame_is_finished) when the movie is run again.
void remove_frame_leftovers(const CliOptions& frame);

// "frame 2 of 40 ('f0002.json')", naming a frame in its messages.
std::string frame_label(const MoviePlan& plan, const MovieFrame& frame);

}  // namespace fastrt
