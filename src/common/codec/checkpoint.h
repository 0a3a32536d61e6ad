// The checkpoint file (invariant 6, docs/architecture.md): finished tiles are appended as they
// arrive, so a killed or timed-out job resumes with only the missing tiles and ends with the same
// bits.
//
// Format (all little-endian; the field lists are CheckpointHeader and TileResult in
// wire_fields.h):
//   header:  "FRTCKPT1", format version u32, fingerprint u64 (render_fingerprint), width i32,
//            height i32, build id (u32 length + bytes), u64 hash_bytes of the header bytes before
//   records: record magic u32 ("FRTR"), tile x0, y0, width, height (i32), RayStats (8 u64 in
//            declaration order), pixel count u64, pixels (3 float32 each, IEEE bits), refined
//            mask (one byte per pixel), u64 hash_bytes of the record bytes before it.
// A record is written with one write() call, so after it returns it is in the page cache and
// survives kill -9 of the process; only a crash of the machine needs sync(). A truncated or
// corrupt record (a kill mid-write) ends the readable part: every record before it is kept.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/tile/tile.h"

namespace fastrt {

// I/O failures and unusable checkpoints; messages are one line starting with the path.
class CheckpointError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

constexpr std::uint32_t kCheckpointVersion = 2;  // 2: RayStats gained ambient_occlusion

class CheckpointWriter {
  public:
    // A new checkpoint holding only the header; an existing file is truncated.
    static CheckpointWriter create(const std::string& path, std::uint64_t fingerprint, int width,
                                   int height, std::string_view build_id);
    // Reopens a checkpoint for appending after cutting it to `valid_bytes` (the
    // CheckpointContents::valid_bytes of read_checkpoint), which drops a torn last record.
    static CheckpointWriter resume(const std::string& path, std::uint64_t valid_bytes);

    CheckpointWriter(CheckpointWriter&& other) noexcept;
    CheckpointWriter& operator=(CheckpointWriter&& other) noexcept;
    CheckpointWriter(const CheckpointWriter&) = delete;
    CheckpointWriter& operator=(const CheckpointWriter&) = delete;
    ~CheckpointWriter();  // closes without syncing; errors are ignored (call close() to see them)

    // Appends one record. Throws CheckpointError when the pixel or mask count does not match
    // the tile, or on a write error (the file then ends in a torn record that readers drop).
    void append(const TileResult& result);
    // fdatasync: the records so far survive a machine crash (on signals and at the end).
    void sync();
    // Closes the file, reporting errors; the destructor then does nothing.
    void close();

    const std::string& path() const { return path_; }
    // The file's size: header plus every record appended.
    std::uint64_t size() const { return size_; }

  private:
    CheckpointWriter(std::string path, int fd, std::uint64_t size)
        : path_(std::move(path)), fd_(fd), size_(size) {}
    void write_all(const std::vector<std::uint8_t>& bytes);

    std::string path_;
    int fd_ = -1;
    std::uint64_t size_ = 0;
};

struct CheckpointContents {
    std::uint64_t fingerprint = 0;
    int width = 0;
    int height = 0;
    std::string build_id;
    std::vector<TileResult> tiles;  // in file order
    std::uint64_t valid_bytes = 0;  // end of the last good record (or of the header)
    bool truncated_tail = false;    // bytes after valid_bytes were dropped (torn or corrupt)
};

// Reads a checkpoint. Throws CheckpointError when the file cannot be read or its header is not
// a valid fastrt checkpoint header ("path: not a fastrt checkpoint"). A record that is truncated,
// fails its checksum, or holds a tile outside width x height ends the tiles.
CheckpointContents read_checkpoint(const std::string& path);

// Throws CheckpointError with one line when the checkpoint was written by another build, for
// another image size, or for another scene or other settings (checked in that order, since
// each of the first two also changes the fingerprint).
void check_checkpoint_matches(const CheckpointContents& contents, const std::string& path,
                              std::uint64_t fingerprint, int width, int height,
                              std::string_view build_id);

}  // namespace fastrt
