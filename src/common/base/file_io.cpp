#include "common/base/file_io.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "common/base/hash.h"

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

namespace {

// The length of the longest prefix of `name` of at most `max_bytes` bytes that does not end in
// the middle of a UTF-8 sequence (continuation bytes are 10xxxxxx).
std::size_t utf8_prefix_length(const std::string& name, std::size_t max_bytes) {
    std::size_t n = std::min(max_bytes, name.size());
    while (n > 0 && n < name.size() && (static_cast<unsigned char>(name[n]) & 0xC0) == 0x80) --n;
    return n;
}

// ".<name>.<pid><suffix>" beside `path`. At most 1 + 200 + 1 + 16 + 1 + 20 + 6 = 245 bytes.
std::string sibling_name(const std::string& path, long pid, const char* suffix) {
    const fs::path p(path);
    std::string name = p.filename().string();
    if (name.size() > kMaxKeptNameBytes) {
        // The hash keeps two long names that share their first 200 bytes apart.
        const std::uint64_t h = hash_bytes(name.data(), name.size());
        name = name.substr(0, utf8_prefix_length(name, kMaxKeptNameBytes)) + "~" + hex64(h);
    }
    const std::string hidden = "." + name + "." + std::to_string(pid) + suffix;
    return p.has_parent_path() ? (p.parent_path() / hidden).string() : hidden;
}

}  // namespace

std::string temporary_path(const std::string& path, long pid) {
    return sibling_name(path, pid, ".tmp");
}

std::string probe_path(const std::string& path, long pid) {
    return sibling_name(path, pid, ".probe");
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

std::string write_temporary_file(const std::string& path, const void* data, std::size_t size) {
    check_not_special(path);
    const std::string tmp = temporary_path(path);
    std::FILE* file = std::fopen(tmp.c_str(), "wb");
    if (!file) throw FileError(path + ": cannot write (" + std::strerror(errno) + ")");
    errno = 0;
    int err = 0;
    if (size > 0 && std::fwrite(data, 1, size, file) != size) err = errno ? errno : EIO;
    const int close_err = flush_and_close(file);
    if (!err) err = close_err;
    if (err) {
        std::remove(tmp.c_str());
        throw FileError(path + ": cannot write (" + std::strerror(err) + ")");
    }
    return tmp;
}

}  // namespace fastrt
