#include "common/base/file_io.h"

#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace fastrt {

namespace fs = std::filesystem;

std::string lower_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

std::string temporary_path(const std::string& path) {
    return temporary_path(path, static_cast<long>(::getpid()));
}

std::string temporary_path(const std::string& path, long pid) {
    return path + ".tmp-" + std::to_string(pid);
}

std::string probe_path(const std::string& path, long pid) {
    return path + ".probe-" + std::to_string(pid);
}

void check_not_special(const std::string& path) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);  // follows symlinks
    if (fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status)) {
        throw FileError(path + ": cannot write (exists and is not a regular file)");
    }
}

int flush_and_close(std::FILE* file) {
    int err = 0;
    if (std::fflush(file) != 0) err = errno;
    if (!err && ::fsync(::fileno(file)) != 0 && errno != EINVAL && errno != EROFS) err = errno;
    if (std::fclose(file) != 0 && !err) err = errno;
    return err;
}

void commit_temporary(const std::string& tmp, const std::string& path, int err) {
    if (!err && std::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
    if (err) {
        std::remove(tmp.c_str());
        throw FileError(path + ": cannot write (" + std::strerror(err) + ")");
    }
}

void write_file_atomically(const std::string& path, const void* data, std::size_t size) {
    check_not_special(path);
    const std::string tmp = temporary_path(path);
    std::FILE* file = std::fopen(tmp.c_str(), "wb");
    if (!file) throw FileError(path + ": cannot write (" + std::strerror(errno) + ")");
    errno = 0;
    int err = 0;
    if (size > 0 && std::fwrite(data, 1, size, file) != size) err = errno ? errno : EIO;
    const int close_err = flush_and_close(file);
    if (!err) err = close_err;
    commit_temporary(tmp, path, err);
}

}  // namespace fastrt
