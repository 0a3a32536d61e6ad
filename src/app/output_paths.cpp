#include "app/output_paths.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "common/base/file_io.h"

namespace fastrt {
namespace {

namespace fs = std::filesystem;

// weakly_canonical resolves what exists and normalizes the rest lexically; a relative result
// (when even the current folder cannot be resolved) is made absolute so that spellings meet.
// A dangling symbolic link is followed by hand first: weakly_canonical stops at it, yet an
// output opened through it (the checkpoint) creates its target.
std::string canonical_name(const std::string& path) {
    std::error_code ec;
    fs::path p(path);
    for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
        const fs::path target = fs::read_symlink(p, ec);
        if (ec) break;
        p = target.is_absolute() ? target : p.parent_path() / target;
    }
    const fs::path resolved = fs::weakly_canonical(p, ec);
    if (!ec) p = resolved;
    if (p.is_relative()) {
        const fs::path absolute = fs::absolute(p, ec);
        if (!ec) p = absolute;
    }
    return p.lexically_normal().string();
}

// What a file is known by, computed once per path rather than per pair.
struct FileIdentity {
    std::string canonical;
    bool exists = false;
    dev_t device = 0;
    ino_t inode = 0;
};

FileIdentity identify(const std::string& path) {
    FileIdentity id;
    id.canonical = canonical_name(path);
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        id.exists = true;
        id.device = st.st_dev;
        id.inode = st.st_ino;
    }
    return id;
}

bool same_identity(const FileIdentity& a, const FileIdentity& b) {
    if (a.canonical == b.canonical) return true;
    return a.exists && b.exists && a.device == b.device && a.inode == b.inode;
}

}  // namespace

bool same_file(const std::string& a, const std::string& b) {
    return same_identity(identify(a), identify(b));
}

std::optional<PathClash> find_path_clash(const std::vector<RunPath>& paths, long pid) {
    std::vector<RunPath> all;
    for (const RunPath& p : paths) {
        all.push_back(p);
        if (!p.output) continue;
        all.push_back({"the temporary file of " + p.role, temporary_path(p.path, pid), true});
        all.push_back({"the probe file of " + p.role, probe_path(p.path, pid), true});
    }
    std::vector<FileIdentity> ids;
    ids.reserve(all.size());
    for (const RunPath& p : all) ids.push_back(identify(p.path));
    for (std::size_t i = 0; i < all.size(); ++i) {
        for (std::size_t j = i + 1; j < all.size(); ++j) {
            if (!all[i].output && !all[j].output) continue;
            if (same_identity(ids[i], ids[j])) return PathClash{all[i], all[j]};
        }
    }
    return std::nullopt;
}

std::string path_clash_message(const PathClash& clash) {
    // The output first: it is the option the user has to change.
    const bool swap = !clash.first.output;
    const RunPath& a = swap ? clash.second : clash.first;
    const RunPath& b = swap ? clash.first : clash.second;
    std::string names = "'" + a.path + "'";
    if (b.path != a.path) names += " and '" + b.path + "'";
    return a.role + " and " + b.role + " name the same file " + names +
           "; give each output its own file";
}

std::vector<RunPath> run_paths(const CliOptions& opt, const std::vector<std::string>& scene_files) {
    std::vector<RunPath> paths;
    for (std::size_t i = 0; i < scene_files.size(); ++i) {
        paths.push_back(
            {i == 0 ? "the scene file" : "a file the scene reads", scene_files[i], false});
    }
    if (!opt.reference_path.empty()) paths.push_back({"--reference", opt.reference_path, false});
    paths.push_back({opt.output.empty() ? "the default output" : "-o", output_png_path(opt), true});
    paths.push_back({"the preview", preview_png_path(opt), true});
    const std::pair<const char*, const std::string*> optional_outputs[] = {
        {"--exr", &opt.exr_path},
        {"--stats", &opt.stats_path},
        {"--heatmap", &opt.heatmap_path},
        {"--checkpoint", &opt.checkpoint_path}};
    for (const auto& [role, path] : optional_outputs) {
        if (!path->empty()) paths.push_back({role, *path, true});
    }
    return paths;
}

void check_distinct_paths(const CliOptions& opt, const std::vector<std::string>& scene_files) {
    const std::optional<PathClash> clash =
        find_path_clash(run_paths(opt, scene_files), static_cast<long>(::getpid()));
    if (clash) throw std::invalid_argument(path_clash_message(*clash));
}

}  // namespace fastrt
