// --frame-range: the render-farm convention for choosing frames of a movie by number.
#pragma once

#include <string>
#include <vector>

namespace fastrt {

// The frames `spec` selects from a movie of `frame_count` frames (numbered from 1), in
// increasing order without repeats. `spec` is a comma-separated list of parts: "N" (one frame),
// "A-B" (A to B) or "A-BxS" (A, A+S, ... up to B). An empty spec selects every frame. A zero, a
// reversed range, a step of zero, a frame past the movie's end, an empty selection or any other
// text throws std::invalid_argument("--frame-range: ...") naming the offending part.
std::vector<int> parse_frame_range(const std::string& spec, int frame_count);

}  // namespace fastrt
