#include "common/codec/checkpoint.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <new>

#include "common/base/hash.h"
#include "common/base/input_limits.h"
#include "common/codec/field_codec.h"

namespace fastrt {

static_assert(sizeof(Tile) == 16, "Tile changed: update wire_fields.h");
static_assert(sizeof(RayStats) == 64, "RayStats changed: update wire_fields.h");

namespace {

constexpr char kMagic[8] = {'F', 'R', 'T', 'C', 'K', 'P', 'T', '1'};
constexpr std::uint32_t kRecordMagic = 0x52545246u;  // "FRTR" as little-endian bytes
constexpr std::size_t kChecksumBytes = 8;
// A build id is a version string or commit hash; anything longer is a corrupt header.
constexpr std::uint32_t kMaxBuildIdBytes = 4096;
constexpr std::size_t kBytesPerPixel = 3 * 4 + 1;  // RGB float32 + refined mask byte

// Magic, version and the header's fields with an empty build id.
std::size_t header_min_bytes() {
    return sizeof kMagic + 4 + wire::shape<wire::CheckpointHeader>().min_bytes;
}

// Magic, tile, stats and pixel count: what read_checkpoint reads before it checks the count.
std::size_t record_fixed_bytes() {
    return 4 + wire::shape<TileResult>().min_bytes;
}

[[noreturn]] void fail_errno(const std::string& path, const std::string& what) {
    throw CheckpointError(path + ": " + what + " (" + std::strerror(errno) + ")");
}

// Reads up to `n` bytes, fewer only at end of file.
std::size_t read_up_to(int fd, const std::string& path, std::uint8_t* buf, std::size_t n) {
    std::size_t done = 0;
    while (done < n) {
        const ssize_t got = ::read(fd, buf + done, n - done);
        if (got < 0) {
            if (errno == EINTR) continue;
            fail_errno(path, "read failed");
        }
        if (got == 0) break;
        done += static_cast<std::size_t>(got);
    }
    return done;
}

// Closes a descriptor on every path out of read_checkpoint.
struct FdGuard {
    int fd;
    ~FdGuard() { ::close(fd); }
};

bool tile_inside(const Tile& t, int width, int height) {
    return t.x0 >= 0 && t.y0 >= 0 && t.width > 0 && t.height > 0 &&
           static_cast<std::int64_t>(t.x0) + t.width <= width &&
           static_cast<std::int64_t>(t.y0) + t.height <= height;
}

std::uint64_t hash_of(const std::vector<std::uint8_t>& bytes, std::size_t size) {
    return hash_bytes(bytes.data(), size);
}

}  // namespace

// ---- writer ----

CheckpointWriter CheckpointWriter::create(const std::string& path, std::uint64_t fingerprint,
                                          int width, int height, std::string_view build_id) {
    if (build_id.size() > kMaxBuildIdBytes) {
        throw CheckpointError(path + ": build id longer than " + std::to_string(kMaxBuildIdBytes) +
                              " bytes");
    }
    ByteWriter w;
    w.raw(kMagic, sizeof kMagic);
    w.u32(kCheckpointVersion);
    wire::Writer(w).value(
        wire::CheckpointHeader{fingerprint, width, height, std::string(build_id)});
    w.u64(hash_of(w.bytes(), w.size()));

    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail_errno(path, "cannot create checkpoint");
    CheckpointWriter writer(path, fd, 0);
    writer.write_all(w.bytes());
    return writer;
}

CheckpointWriter CheckpointWriter::resume(const std::string& path, std::uint64_t valid_bytes) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) fail_errno(path, "cannot open checkpoint for appending");
    CheckpointWriter writer(path, fd, valid_bytes);
    struct stat st {};
    if (::fstat(fd, &st) != 0) fail_errno(path, "cannot stat checkpoint");
    // Growing the file would append zeros that read as a corrupt record, hiding later ones.
    if (static_cast<std::uint64_t>(st.st_size) < valid_bytes) {
        throw CheckpointError(path + ": checkpoint is " + std::to_string(st.st_size) +
                              " bytes, shorter than the " + std::to_string(valid_bytes) +
                              " valid bytes to resume from");
    }
    if (::ftruncate(fd, static_cast<off_t>(valid_bytes)) != 0) {
        fail_errno(path, "cannot truncate checkpoint");
    }
    if (::lseek(fd, static_cast<off_t>(valid_bytes), SEEK_SET) < 0) {
        fail_errno(path, "cannot seek in checkpoint");
    }
    return writer;
}

CheckpointWriter::CheckpointWriter(CheckpointWriter&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)), size_(other.size_) {}

CheckpointWriter& CheckpointWriter::operator=(CheckpointWriter&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        path_ = std::move(other.path_);
        fd_ = std::exchange(other.fd_, -1);
        size_ = other.size_;
    }
    return *this;
}

CheckpointWriter::~CheckpointWriter() {
    if (fd_ >= 0) ::close(fd_);
}

void CheckpointWriter::write_all(const std::vector<std::uint8_t>& bytes) {
    if (fd_ < 0) throw CheckpointError(path_ + ": checkpoint is closed");
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int saved = errno;
            // Best effort: cut the torn record off so that later appends stay readable.
            if (::ftruncate(fd_, static_cast<off_t>(size_)) == 0) {
                ::lseek(fd_, static_cast<off_t>(size_), SEEK_SET);
            }
            errno = saved;
            fail_errno(path_, "write failed");
        }
        done += static_cast<std::size_t>(n);
    }
    size_ += bytes.size();
}

void CheckpointWriter::append(const TileResult& result) {
    const std::size_t count = result.tile.pixel_count();
    if (result.pixels.size() != count || result.refined.size() != count) {
        throw CheckpointError(path_ + ": tile at row " + std::to_string(result.tile.y0) + " has " +
                              std::to_string(result.pixels.size()) + " pixels and " +
                              std::to_string(result.refined.size()) + " mask bytes, expected " +
                              std::to_string(count));
    }
    ByteWriter w;
    w.reserve(record_fixed_bytes() + count * kBytesPerPixel + kChecksumBytes);
    w.u32(kRecordMagic);
    wire::Writer(w).value(result);
    w.u64(hash_of(w.bytes(), w.size()));
    write_all(w.bytes());  // one write() for the whole record when the kernel takes it all
}

void CheckpointWriter::sync() {
    if (fd_ < 0) throw CheckpointError(path_ + ": checkpoint is closed");
    if (::fdatasync(fd_) != 0) fail_errno(path_, "fdatasync failed");
}

void CheckpointWriter::close() {
    if (fd_ < 0) return;
    const int fd = std::exchange(fd_, -1);
    if (::close(fd) != 0) fail_errno(path_, "close failed");
}

// ---- reader ----

CheckpointContents read_checkpoint(const std::string& path) {
    // O_NONBLOCK: a FIFO must not block the open; it is refused by the fstat below (for a
    // regular file the flag changes nothing).
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) fail_errno(path, "cannot open checkpoint");
    FdGuard guard{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) fail_errno(path, "cannot stat checkpoint");
    if (!S_ISREG(st.st_mode)) throw CheckpointError(path + ": is not a regular file");
    const std::uint64_t file_size = static_cast<std::uint64_t>(st.st_size);
    if (file_size > kMaxCheckpointBytes) {
        throw CheckpointError(path + ": is " + std::to_string(file_size) +
                              " bytes, more than the " + byte_limit_text(kMaxCheckpointBytes) +
                              " limit for a checkpoint");
    }
    const std::string not_checkpoint = path + ": not a fastrt checkpoint";

    // The header, read whole: a build id is short, so this over-reads only a few kilobytes.
    std::vector<std::uint8_t> buf(header_min_bytes() + kMaxBuildIdBytes + kChecksumBytes);
    buf.resize(read_up_to(fd, path, buf.data(), buf.size()));
    if (buf.size() < header_min_bytes() || std::memcmp(buf.data(), kMagic, sizeof kMagic) != 0) {
        throw CheckpointError(not_checkpoint);
    }
    CheckpointContents out;
    wire::CheckpointHeader header;
    try {
        ByteReader r(buf.data(), buf.size());
        r.raw(sizeof kMagic);
        const std::uint32_t version = r.u32();
        if (version != kCheckpointVersion) {
            throw CheckpointError(path + ": checkpoint format version " + std::to_string(version) +
                                  ", this build reads version " +
                                  std::to_string(kCheckpointVersion));
        }
        wire::Reader(r).value(header);
        if (header.build_id.size() > kMaxBuildIdBytes) throw CheckpointError(not_checkpoint);
        const std::size_t hashed_bytes = r.offset();
        const std::uint64_t checksum = r.u64();
        if (checksum != hash_of(buf, hashed_bytes) || header.width <= 0 || header.height <= 0) {
            throw CheckpointError(not_checkpoint + " (corrupt header)");
        }
        out.valid_bytes = r.offset();
    } catch (const SceneCodecError&) {
        throw CheckpointError(not_checkpoint);  // truncated
    }
    out.fingerprint = header.fingerprint;
    out.width = header.width;
    out.height = header.height;
    out.build_id = std::move(header.build_id);
    if (::lseek(fd, static_cast<off_t>(out.valid_bytes), SEEK_SET) < 0) {
        fail_errno(path, "cannot seek in checkpoint");
    }

    // The records, until the end of the file or the first bad one.
    const std::size_t fixed_bytes = record_fixed_bytes();
    try {
        while (out.valid_bytes < file_size) {
            const std::uint64_t left = file_size - out.valid_bytes;
            if (left < fixed_bytes + kChecksumBytes) break;
            buf.resize(fixed_bytes);
            if (read_up_to(fd, path, buf.data(), buf.size()) != buf.size()) break;
            TileResult t;
            std::uint64_t count = 0;
            {
                ByteReader r(buf.data(), buf.size());
                if (r.u32() != kRecordMagic) break;
                wire::Reader head(r);
                head.value(t);
                count = head.pixel_count();
            }
            // Checked before allocating: a corrupt count must not ask for gigabytes.
            if (!tile_inside(t.tile, out.width, out.height) || count != t.tile.pixel_count() ||
                count > (left - fixed_bytes - kChecksumBytes) / kBytesPerPixel) {
                break;
            }
            const std::size_t record_bytes = fixed_bytes + count * kBytesPerPixel + kChecksumBytes;
            buf.resize(record_bytes);
            const std::size_t rest = record_bytes - fixed_bytes;
            if (read_up_to(fd, path, buf.data() + fixed_bytes, rest) != rest) break;

            // The rest of the pixels part (wire::Writer), then the checksum.
            ByteReader r(buf.data() + fixed_bytes, rest);
            t.pixels.resize(count);
            for (Vec3& p : t.pixels) p = r.vec3();
            const std::uint8_t* mask = r.raw(count);
            t.refined.assign(mask, mask + count);
            if (r.u64() != hash_of(buf, record_bytes - kChecksumBytes)) break;

            out.tiles.push_back(std::move(t));
            out.valid_bytes += record_bytes;
        }
    } catch (const std::bad_alloc&) {
        throw CheckpointError(path + ": out of memory at tile record " +
                              std::to_string(out.tiles.size() + 1));
    }
    out.truncated_tail = out.valid_bytes < file_size;
    return out;
}

void check_checkpoint_matches(const CheckpointContents& contents, const std::string& path,
                              std::uint64_t fingerprint, int width, int height,
                              std::string_view build_id) {
    const std::string advice = "; delete it or render without --resume";
    if (contents.build_id != build_id) {
        throw CheckpointError(path + ": checkpoint was written by another build (" +
                              contents.build_id + "), this is " + std::string(build_id) + advice);
    }
    if (contents.width != width || contents.height != height) {
        throw CheckpointError(path + ": checkpoint was made for a " +
                              std::to_string(contents.width) + "x" +
                              std::to_string(contents.height) + " image, this render is " +
                              std::to_string(width) + "x" + std::to_string(height) + advice);
    }
    if (contents.fingerprint != fingerprint) {
        throw CheckpointError(path +
                              ": checkpoint was made for another scene or other settings "
                              "(fingerprint " +
                              hex64(contents.fingerprint) + ", this render " + hex64(fingerprint) +
                              ")" + advice);
    }
}

}  // namespace fastrt
