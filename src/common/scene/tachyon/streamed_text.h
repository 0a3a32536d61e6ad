// A Tachyon file's text, read as the tokenizer reaches it into a window that the reader moves
// along: a VMD file of a million atoms is 168 MB of text against 32 MB of spheres, and holding
// it whole while the scene was built made it the largest thing in memory. The window holds
// what is not yet read and what the block being read needs (a block can be large: a vertex
// array), and its pages are used again and again, never touched beyond its largest extent.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "common/scene/scene_loader.h"

namespace fastrt::tachyon {

class StreamedText {
  public:
    // Opens `path`: a regular file of at most `max_bytes`, with the errors read_scene_text
    // gives (scene_loader.h) after `error_prefix`. Nothing is read yet; fill() reads
    // `chunk_bytes` at a time.
    StreamedText(const std::string& path, const std::string& error_prefix, std::uint64_t max_bytes,
                 const std::string& kind, std::size_t chunk_bytes = std::size_t{4} << 20);

    // The window: the file's bytes [base(), base() + available()).
    const char* data() const { return buffer_.get(); }
    std::size_t base() const { return base_; }
    std::size_t available() const { return read_ - base_; }
    // The file's size as opened; less once a read found it shorter.
    std::size_t size() const { return size_; }
    // Reads the next chunk into the window; false when the whole file is read. Throws
    // SceneError when the file cannot be read, or holds more than its size when opened (it
    // changed while read).
    bool fill();
    // Drops the window's first `n` bytes (the rest moves to its start).
    void discard(std::size_t n);
    // The first NUL byte read so far (a file offset), or npos.
    std::size_t first_nul() const { return first_nul_; }

  private:
    std::string error_prefix_;
    ScopedFile file_;
    std::unique_ptr<char[]> buffer_;  // room for the whole file; touched only as far as used
    std::size_t chunk_bytes_;
    std::size_t size_ = 0;
    std::size_t read_ = 0;  // file bytes read
    std::size_t base_ = 0;  // file offset of buffer_[0]
    std::size_t first_nul_;
};

}  // namespace fastrt::tachyon
