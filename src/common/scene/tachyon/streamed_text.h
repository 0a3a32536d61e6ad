// A Tachyon file's text, read as the tokenizer reaches it and given back to the system once
// read: a VMD file of a million atoms is 168 MB of text against 32 MB of spheres, and holding
// it whole while the scene is built made it the largest thing in memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

namespace fastrt::tachyon {

class StreamedText {
  public:
    // Opens `path`: a regular file of at most `max_bytes`, with the errors read_scene_text
    // gives (scene_loader.h) after `error_prefix`. Nothing is read yet; fill() reads
    // `chunk_bytes` at a time.
    StreamedText(const std::string& path, const std::string& error_prefix, std::uint64_t max_bytes,
                 const std::string& kind, std::size_t chunk_bytes = std::size_t{4} << 20);

    const char* data() const { return buffer_.get(); }
    // The file's size as opened; less once a read found it shorter.
    std::size_t size() const { return size_; }
    std::size_t available() const { return read_; }
    // Reads the next chunk; false when the whole file is read. Throws SceneError when the file
    // cannot be read, or holds more than its size when opened (it changed while read).
    bool fill();
    // The first NUL byte read so far, or npos.
    std::size_t first_nul() const { return first_nul_; }
    // Gives the whole pages before `offset` back: their bytes read as zero from then on.
    void release_before(std::size_t offset);
    std::size_t released() const { return released_; }

  private:
    std::string error_prefix_;
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
    std::unique_ptr<char[]> buffer_;  // size_ bytes, untouched (not resident) until read
    std::size_t chunk_bytes_;
    std::size_t size_ = 0;
    std::size_t read_ = 0;
    std::size_t released_ = 0;
    std::size_t first_nul_;
};

}  // namespace fastrt::tachyon
