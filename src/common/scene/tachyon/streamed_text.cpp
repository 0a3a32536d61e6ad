#include "common/scene/tachyon/streamed_text.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>
#include <string_view>

#include "common/base/input_limits.h"
#include "common/base/stop_request.h"
#include "common/scene/scene_loader.h"

namespace fastrt::tachyon {

StreamedText::StreamedText(const std::string& path, const std::string& error_prefix,
                           std::uint64_t max_bytes, const std::string& kind,
                           std::size_t chunk_bytes)
    : error_prefix_(error_prefix),
      file_(open_scene_file(path, error_prefix, max_bytes, kind)),
      chunk_bytes_(std::max<std::size_t>(chunk_bytes, 1)),
      first_nul_(std::string::npos) {
    struct stat st {};
    // fstat of the open file: the size read_scene_text's limit was checked against may already
    // be another file's.
    if (::fstat(::fileno(file_.get()), &st) != 0 ||
        static_cast<std::uint64_t>(st.st_size) > max_bytes) {
        throw SceneError(error_prefix + "grew past the " + byte_limit_text(max_bytes) +
                         " limit for " + kind + " while it was read");
    }
    size_ = static_cast<std::size_t>(st.st_size);
    try {
        // new char[] leaves the pages untouched: only what is read becomes resident.
        buffer_.reset(new char[size_ + 1]);
    } catch (const std::bad_alloc&) {
        throw SceneError(error_prefix + "out of memory reading it (" + std::to_string(size_) +
                         " bytes)");
    }
}

bool StreamedText::fill() {
    if (read_ >= size_) {
        // One byte more than the size it was opened with: the file changed under the reader.
        char extra;
        if (file_ && std::fread(&extra, 1, 1, file_.get()) == 1) {
            throw SceneError(error_prefix_ + "changed while it was read (it grew)");
        }
        file_.reset();
        return false;
    }
    throw_if_stop_requested();
    // In pieces of 64 KiB, each searched for a NUL while it is in the cache.
    constexpr std::size_t kPiece = 64 << 10;
    const std::size_t want = std::min(chunk_bytes_, size_ - read_);
    std::size_t n = 0;
    while (n < want) {
        char* piece = buffer_.get() + (read_ - base_) + n;
        const std::size_t got = std::fread(piece, 1, std::min(kPiece, want - n), file_.get());
        if (first_nul_ == std::string::npos) {
            if (const void* nul = std::memchr(piece, '\0', got)) {
                first_nul_ =
                    base_ + static_cast<std::size_t>(static_cast<const char*>(nul) - buffer_.get());
            }
        }
        n += got;
        if (got == 0) break;
    }
    if (n < want && std::ferror(file_.get())) {
        throw SceneError(error_prefix_ + "cannot read (" + std::strerror(errno) + ")");
    }
    read_ += n;
    if (n < want) size_ = read_;  // shorter than when opened: its end is here
    return n > 0;
}

void StreamedText::discard(std::size_t n) {
    n = std::min(n, available());
    std::memmove(buffer_.get(), buffer_.get() + n, available() - n);
    base_ += n;
}

}  // namespace fastrt::tachyon
