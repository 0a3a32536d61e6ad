// Files on disk: the temporary-then-rename write every output uses (StagedOutputs commits
// them together), and the extension test every format dispatch uses. Errors are FileError with
// the path first ("out.png: cannot write (...)").
#pragma once

#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace fastrt {

// A file that cannot be read or written; the message starts with the path.
class FileError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// The extension of `path` with its dot, lower-cased: "scene.DAT" -> ".dat"; "" when none.
std::string lower_extension(const std::string& path);

// The longest file name (one path component) the names below start from whole: a longer name is
// cut to this many bytes (at a UTF-8 character boundary) and a hash of the whole name added, so
// that a temporary or probe name fits NAME_MAX (255 bytes) for any legal output name.
inline constexpr std::size_t kMaxKeptNameBytes = 200;

// ".<name>.<pid>.tmp" in the folder of `path` (name: its file name, cut as above): where an
// output is written before it is renamed onto `path` (pid: this process's unless given). Hidden
// and in the same folder, so the rename stays within one file system.
std::string temporary_path(const std::string& path);
std::string temporary_path(const std::string& path, long pid);

// ".<name>.<pid>.probe" likewise: the empty file that checks an output's folder is writable.
std::string probe_path(const std::string& path, long pid);

// Throws FileError when `path` exists and is neither a regular file nor a directory: renaming
// onto a device, FIFO or socket (say /dev/null) would replace it by a regular file.
void check_not_special(const std::string& path);

// Flushes `file`, makes it durable (fsync) and closes it; returns 0 or the first errno.
// (EINVAL and EROFS from fsync mean a file system that cannot sync: the data is as durable as
// it can be.)
int flush_and_close(std::FILE* file);

// Moves a finished temporary file onto `path`. `err` is the errno of writing it (0: none); on
// any error the temporary file is removed and FileError names `path`.
void commit_temporary(const std::string& tmp, const std::string& path, int err);

// Writes bytes to temporary_path(path) and makes them durable; returns that name. On failure
// the temporary file is removed and FileError names `path` and the reason.
std::string write_temporary_file(const std::string& path, const void* data, std::size_t size);

}  // namespace fastrt
