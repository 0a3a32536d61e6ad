// Files on disk: the one atomic write every output uses, and the extension test every format
// dispatch uses. Errors are FileError with the path first ("out.png: cannot write (...)").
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

// "<path>.tmp-<pid>": where an output is written before it is renamed onto `path` (pid: this
// process's unless given).
std::string temporary_path(const std::string& path);
std::string temporary_path(const std::string& path, long pid);

// "<path>.probe-<pid>": the empty file that checks an output's folder is writable.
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

// Writes bytes to temporary_path(path), makes them durable and renames the file onto `path`;
// on any failure nothing is left under either name and FileError names `path`.
void write_file_atomically(const std::string& path, const void* data, std::size_t size);
inline void write_file_atomically(const std::string& path, const std::string& text) {
    write_file_atomically(path, text.data(), text.size());
}

}  // namespace fastrt
