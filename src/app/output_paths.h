// Every file a run reads or writes, checked to be distinct before anything is written
// (docs/robustness.md, "Paths"): an output that names an input, or another output, would
// destroy data.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/cli_options.h"

namespace fastrt {

// One file of the run: what names it ("--stats", "the scene file") and the path as given.
struct RunPath {
    std::string role;
    std::string path;
    bool output = false;
};

// True when `a` and `b` are one file: the same path once symbolic links, "." and ".." are
// resolved (std::filesystem::weakly_canonical, so a file yet to be written compares too), or,
// when both exist, the same device and inode (hard links).
bool same_file(const std::string& a, const std::string& b);

// The first pair of `paths` that name one file where at least one of the two is an output
// (two inputs may share a file: reading twice destroys nothing). Each output brings its
// temporary name and its writability probe (temporary_path and probe_path of file_io.h for
// `pid`), since those are written, renamed and removed too.
struct PathClash {
    RunPath first;
    RunPath second;
};
std::optional<PathClash> find_path_clash(const std::vector<RunPath>& paths, long pid);

// "--stats and the scene file name the same file 'scene.json'; give each output its own file"
std::string path_clash_message(const PathClash& clash);

// The run's files from the command line and the scene's files (`scene_files`: the scene file
// and every mesh or INCLUDE file it read), in the order errors should name them.
std::vector<RunPath> run_paths(const CliOptions& options,
                               const std::vector<std::string>& scene_files);

// Throws std::invalid_argument with path_clash_message when two of the run's files clash.
void check_distinct_paths(const CliOptions& options, const std::vector<std::string>& scene_files);

}  // namespace fastrt
