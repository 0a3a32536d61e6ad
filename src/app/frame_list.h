// --frames LIST: a movie's scenes as a text file, the list format scripts/slurm's
// fastrt-frames.sbatch reads, without its per-line options.
#pragma once

#include <string>
#include <vector>

namespace fastrt {

// The scene paths of `list_path`, one per line, in order. Blank lines and lines whose first
// non-blank character is '#' are skipped; surrounding blanks are dropped; a relative path is
// taken from the list file's folder; "-" stays "-" (the bundled default scene). A line with
// more than one word (a path, then options) is refused, as are a list that cannot be read, is
// too large, or holds no scene: SceneError "LIST:LINE: ..." or "LIST: ...".
std::vector<std::string> read_frame_list(const std::string& list_path);

}  // namespace fastrt
