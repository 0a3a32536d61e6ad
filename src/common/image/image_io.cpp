#include "common/image/image_io.h"

#include <png.h>
#include <unistd.h>
#include <zlib.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <new>
#include <optional>
#include <system_error>
#include <utility>
#include <vector>

#include "common/base/input_limits.h"
#include "common/image/srgb8_table.h"

namespace fastrt {
namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(float), "Image pixels must be three packed floats");

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw ImageIoError(path + ": " + what);
}

// Library messages (OpenEXR's in particular) may span lines; ours are one line.
std::string one_line(std::string text) {
    for (char& c : text) {
        if (c == '\n' || c == '\r') c = ' ';
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

std::string errno_text(int err) {
    return std::strerror(err);
}

void check_image_shape(const Image& image, const std::string& path) {
    if (image.width <= 0 || image.height <= 0) {
        fail(path, "cannot write an empty image (" + std::to_string(image.width) + "x" +
                       std::to_string(image.height) + ")");
    }
    const std::size_t expected = static_cast<std::size_t>(image.width) * image.height;
    if (image.pixels.size() != expected) {
        fail(path, "image has " + std::to_string(image.pixels.size()) + " pixels, expected " +
                       std::to_string(image.width) + "x" + std::to_string(image.height));
    }
}

std::string size_text(std::int64_t width, std::int64_t height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

// Before any pixel buffer is allocated: a header is a few bytes and may claim anything.
void check_decodable_size(const std::string& path, std::int64_t width, std::int64_t height) {
    if (width <= 0 || height <= 0) fail(path, "image is " + size_text(width, height) + ", empty");
    if (width > kMaxImageSide || height > kMaxImageSide || width * height > kMaxImagePixels) {
        fail(path, "image is " + size_text(width, height) + ", more than fastrt reads (" +
                       std::to_string(kMaxImageSide) + " a side, " +
                       std::to_string(kMaxImagePixels) + " pixels)");
    }
}

// The fewest bytes a PNG of this size can take: its rows at 1 bit a pixel with their filter
// bytes, deflated at zlib's best ratio (1032:1), plus the signature and the IHDR and IEND
// chunks. A header that claims more than the file can hold is refused before decoding.
std::uint64_t png_min_file_bytes(std::int64_t width, std::int64_t height) {
    const auto raw = static_cast<std::uint64_t>(height) * (1 + (width + 7) / 8);
    return 8 + 25 + 12 + raw / 1032;
}

std::optional<std::uint64_t> file_size(const std::string& path) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec) return std::nullopt;
    return static_cast<std::uint64_t>(size);
}

[[noreturn]] void fail_out_of_memory(const std::string& path, std::int64_t width,
                                     std::int64_t height) {
    fail(path, "out of memory decoding a " + size_text(width, height) + " image");
}

// OpenEXR sizes its line buffers and offset tables from the data window as soon as a file is
// opened, so the window is read here by hand first. Layout: magic 76 2f 31 01, a version word,
// then attributes (name NUL, type NUL, int32 size, value) up to an empty name; for a multi-part
// file the first part's header comes first.
ImageSize read_exr_data_window(const std::string& path) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) fail(path, "cannot read (" + errno_text(errno) + ")");
    struct Closer {
        std::FILE* f;
        ~Closer() { std::fclose(f); }
    } closer{file};
    const auto malformed = [&path](const char* why) {
        fail(path, std::string("cannot read EXR (") + why + ")");
    };
    unsigned char start[8];
    if (std::fread(start, 1, 8, file) != 8) malformed("file too short");
    if (start[0] != 0x76 || start[1] != 0x2f || start[2] != 0x31 || start[3] != 0x01) {
        malformed("not an OpenEXR file");
    }
    const auto read_name = [&](std::string& out) {
        out.clear();
        for (int c = std::fgetc(file); c != 0; c = std::fgetc(file)) {
            if (c == EOF || out.size() >= 255) malformed("bad header");
            out += static_cast<char>(c);
        }
    };
    const auto read_int32 = [&]() {
        unsigned char b[4];
        if (std::fread(b, 1, 4, file) != 4) malformed("bad header");
        const std::uint32_t u = b[0] | (b[1] << 8) | (b[2] << 16) | (std::uint32_t{b[3]} << 24);
        return static_cast<std::int32_t>(u);
    };
    std::string name;
    std::string type;
    while (true) {
        read_name(name);
        if (name.empty()) malformed("no data window in the header");
        read_name(type);
        const std::int32_t size = read_int32();
        if (size < 0) malformed("bad header");
        if (name == "dataWindow" && type == "box2i" && size == 16) {
            const std::int64_t min_x = read_int32();
            const std::int64_t min_y = read_int32();
            const std::int64_t max_x = read_int32();
            const std::int64_t max_y = read_int32();
            return {max_x - min_x + 1, max_y - min_y + 1};
        }
        if (std::fseek(file, size, SEEK_CUR) != 0) malformed("bad header");
    }
}

// Reading a missing or unreadable file gives the same message for both formats.
void check_readable(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) fail(path, "cannot read (Is a directory)");
    // Opening a FIFO blocks until a writer comes, and a device may never end: refuse them
    // before any open.
    const fs::file_status status = fs::status(path, ec);
    if (fs::exists(status) && !fs::is_regular_file(status)) fail(path, "is not a regular file");
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) fail(path, "cannot read (" + errno_text(errno) + ")");
    std::fclose(file);
}

// An OpenEXR output stream into memory, so that file errors are handled (and reported with
// errno) in one place, write_temporary_file. OutputFile's destructor writes the line offset
// table and swallows any exception, which a file-backed stream could not report.
class MemoryOStream : public Imf::OStream {
  public:
    explicit MemoryOStream(const std::string& name) : Imf::OStream(name.c_str()) {}

    void write(const char c[], int n) override {
        if (n <= 0) return;
        const std::size_t end = pos_ + static_cast<std::size_t>(n);
        if (end > data_.size()) data_.resize(end);
        std::memcpy(data_.data() + pos_, c, static_cast<std::size_t>(n));
        pos_ = end;
    }
    uint64_t tellp() override { return pos_; }
    void seekp(uint64_t pos) override { pos_ = static_cast<std::size_t>(pos); }

    const std::vector<char>& data() const { return data_; }

  private:
    std::vector<char> data_;
    std::size_t pos_ = 0;
};

// Lookup table: 8-bit sRGB code -> linear float.
const std::array<float, 256>& srgb8_to_linear_table() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[i] = srgb_to_linear(static_cast<float>(i) / 255.0f);
        return t;
    }();
    return table;
}

}  // namespace

float linear_to_srgb(float linear) {
    if (!(linear > 0.0f)) return 0.0f;  // also NaN
    if (linear >= 1.0f) return 1.0f;
    if (linear <= 0.0031308f) return 12.92f * linear;
    return 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

float srgb_to_linear(float srgb) {
    if (srgb <= 0.04045f) return srgb / 12.92f;
    return std::pow((srgb + 0.055f) / 1.055f, 2.4f);
}

std::uint8_t to_srgb8(float linear) {
    return srgb8_by_table(linear);  // linear_to_srgb(linear) * 255, rounded, to the bit
}

float encode_display(float linear, DisplayEncoding encoding) {
    if (encoding == DisplayEncoding::Srgb) return linear_to_srgb(linear);
    if (!(linear > 0.0f)) return 0.0f;  // also NaN
    return linear >= 1.0f ? 1.0f : linear;
}

std::uint8_t to_display8(float linear, DisplayEncoding encoding) {
    if (encoding == DisplayEncoding::Srgb) return to_srgb8(linear);
    if (!std::isfinite(linear)) return 0;
    const float code = encode_display(linear, encoding) * 255.0f;  // in [0, 255]
    return static_cast<std::uint8_t>(code + 0.5f);
}

// The writer's file and its stream. PNG layout (ISO/IEC 15948): the signature, IHDR, sRGB,
// the zlib stream in IDAT chunks, IEND; each chunk is its length, type, data and CRC-32.
struct PngStreamWriter::State {
    State(int width, DisplayEncoding encoding, const PngOptions& options)
        : encoder(width, encoding, options), stream(options) {}
    std::FILE* file = nullptr;
    PngPieceEncoder encoder;
    PngPieceStream stream;
    std::vector<std::uint8_t> idat;  // stream bytes not yet in a chunk
};

namespace {

// IDAT chunks of this size: any size decodes the same; this one keeps the writes few.
constexpr std::size_t kIdatChunkBytes = 1 << 16;

void put_be32(std::uint8_t* at, std::uint32_t v) {
    at[0] = static_cast<std::uint8_t>(v >> 24);
    at[1] = static_cast<std::uint8_t>(v >> 16);
    at[2] = static_cast<std::uint8_t>(v >> 8);
    at[3] = static_cast<std::uint8_t>(v);
}

}  // namespace

PngStreamWriter::PngStreamWriter(const std::string& path, int width, int height,
                                 DisplayEncoding encoding, PngOptions options)
    : path_(path), tmp_(temporary_path(path)), width_(width), height_(height), encoding_(encoding) {
    if (width <= 0 || height <= 0) {
        fail(path, "cannot write an empty image (" + std::to_string(width) + "x" +
                       std::to_string(height) + ")");
    }
    try {
        check_png_options(options);
    } catch (const std::invalid_argument& e) {
        fail(path, e.what());
    }
    check_not_special(path);
    state_ = new State(width, encoding, options);
    state_->file = std::fopen(tmp_.c_str(), "wb");
    if (!state_->file) {
        const int err = errno;
        delete std::exchange(state_, nullptr);
        fail(path, "cannot write (" + errno_text(err) + ")");
    }
    static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (std::fwrite(kSignature, 1, sizeof kSignature, state_->file) != sizeof kSignature) {
        fail_and_close(errno);
    }
    std::uint8_t ihdr[13] = {};
    put_be32(ihdr, static_cast<std::uint32_t>(width));
    put_be32(ihdr + 4, static_cast<std::uint32_t>(height));
    ihdr[8] = 8;  // bits per sample
    ihdr[9] = 2;  // truecolour RGB; compression, filter method and interlace stay 0
    write_chunk("IHDR", ihdr, sizeof ihdr);
    const std::uint8_t intent = 0;  // perceptual
    write_chunk("sRGB", &intent, 1);
    const std::uint8_t* header = state_->stream.header();
    state_->idat.assign(header, header + PngPieceStream::kHeaderBytes);
}

PngStreamWriter::~PngStreamWriter() {
    abandon();
}

void PngStreamWriter::write_chunk(const char type[4], const std::uint8_t* data, std::size_t bytes) {
    std::uint8_t head[8];
    put_be32(head, static_cast<std::uint32_t>(bytes));
    std::memcpy(head + 4, type, 4);
    uLong crc = crc32(0L, Z_NULL, 0);
    crc = crc32(crc, head + 4, 4);
    if (bytes > 0) crc = crc32(crc, data, static_cast<uInt>(bytes));
    std::uint8_t tail[4];
    put_be32(tail, static_cast<std::uint32_t>(crc));
    std::FILE* f = state_->file;
    if (std::fwrite(head, 1, 8, f) != 8 || (bytes > 0 && std::fwrite(data, 1, bytes, f) != bytes) ||
        std::fwrite(tail, 1, 4, f) != 4) {
        fail_and_close(errno);
    }
}

void PngStreamWriter::write_idat(bool all) {
    std::vector<std::uint8_t>& idat = state_->idat;
    std::size_t at = 0;
    while (idat.size() - at >= kIdatChunkBytes || (all && at < idat.size())) {
        const std::size_t n = std::min(kIdatChunkBytes, idat.size() - at);
        write_chunk("IDAT", idat.data() + at, n);
        at += n;
    }
    idat.erase(idat.begin(), idat.begin() + static_cast<std::ptrdiff_t>(at));
}

void PngStreamWriter::write_row(const Vec3* pixels) {
    if (state_ == nullptr || rows_written_ >= height_) {
        throw std::logic_error(path_ + ": PngStreamWriter::write_row after the last row");
    }
    PngPieceEncoder& encoder = state_->encoder;
    encoder.add_row(pixels, state_->idat);
    ++rows_written_;
    const int rows = encoder.rows_in_piece();
    if (rows == kPngPieceRows || rows_written_ == height_) {
        state_->stream.add(encoder.end_piece(state_->idat),
                           static_cast<std::size_t>(rows) * encoder.raw_row_bytes());
    }
    if (state_->idat.size() >= kIdatChunkBytes) write_idat(false);
}

void PngStreamWriter::write_piece(const PngPiece& piece, const std::uint8_t* bytes) {
    if (state_ == nullptr || rows_written_ >= height_ || state_->encoder.rows_in_piece() != 0 ||
        rows_written_ % kPngPieceRows != 0) {
        throw std::logic_error(path_ + ": PngStreamWriter::write_piece at row " +
                               std::to_string(rows_written_) + ", not at a piece's start");
    }
    const int rows = png_piece_rows(rows_written_, height_);
    state_->stream.add(piece, static_cast<std::size_t>(rows) * state_->encoder.raw_row_bytes());
    state_->idat.insert(state_->idat.end(), bytes, bytes + piece.bytes);
    if (state_->idat.size() >= kIdatChunkBytes) write_idat(false);
    rows_written_ += rows;
}

void PngStreamWriter::finish() {
    finish_as(path_);
}

void PngStreamWriter::complete(const std::string& target) {
    if (state_ == nullptr || rows_written_ != height_) {
        throw std::logic_error(path_ + ": PngStreamWriter::finish after " +
                               std::to_string(rows_written_) + " of " + std::to_string(height_) +
                               " rows");
    }
    const std::vector<std::uint8_t> trailer = state_->stream.trailer();
    state_->idat.insert(state_->idat.end(), trailer.begin(), trailer.end());
    write_idat(true);
    write_chunk("IEND", nullptr, 0);
    std::FILE* file = std::exchange(state_->file, nullptr);
    delete std::exchange(state_, nullptr);

    // As write_temporary_file: flush, make durable, close; on failure remove.
    const int err = flush_and_close(file);
    if (err) {
        std::remove(tmp_.c_str());
        fail(target, "cannot write (" + errno_text(err) + ")");
    }
}

void PngStreamWriter::finish_as(const std::string& target) {
    complete(target);
    if (target != path_) {
        try {
            check_not_special(target);
        } catch (const FileError&) {
            std::remove(tmp_.c_str());
            throw;
        }
    }
    commit_temporary(tmp_, target, 0);
}

void PngStreamWriter::finish_staged(StagedOutputs& outputs) {
    complete(path_);
    outputs.add(tmp_, path_);
}

void PngStreamWriter::abandon() noexcept {
    if (state_ == nullptr) return;
    if (state_->file != nullptr) std::fclose(state_->file);
    std::remove(tmp_.c_str());
    delete std::exchange(state_, nullptr);
}

void PngStreamWriter::fail_and_close(int err) {
    abandon();
    fail(path_, "cannot write (" + errno_text(err != 0 ? err : EIO) + ")");
}

void stage_png(const Image& image, const std::string& path, StagedOutputs& outputs,
               DisplayEncoding encoding, PngOptions options) {
    check_image_shape(image, path);
    PngStreamWriter out(path, image.width, image.height, encoding, options);
    for (int y = 0; y < image.height; ++y) {
        out.write_row(&image.pixels[static_cast<std::size_t>(y) * image.width]);
    }
    out.finish_staged(outputs);
}

void write_png(const Image& image, const std::string& path, DisplayEncoding encoding,
               PngOptions options) {
    StagedOutputs outputs;
    stage_png(image, path, outputs, encoding, options);
    outputs.commit();
}

void stage_exr(const Image& image, const std::string& path, StagedOutputs& outputs) {
    check_image_shape(image, path);
    MemoryOStream stream(path);
    try {
        Imf::Header header(image.width, image.height);
        header.channels().insert("R", Imf::Channel(Imf::FLOAT));
        header.channels().insert("G", Imf::Channel(Imf::FLOAT));
        header.channels().insert("B", Imf::Channel(Imf::FLOAT));

        // OpenEXR only reads through these pointers when writing.
        char* base = const_cast<char*>(reinterpret_cast<const char*>(image.pixels.data()));
        const std::size_t x_stride = sizeof(Vec3);
        const std::size_t y_stride = x_stride * static_cast<std::size_t>(image.width);
        Imf::FrameBuffer frame;
        frame.insert("R", Imf::Slice(Imf::FLOAT, base + 0 * sizeof(float), x_stride, y_stride));
        frame.insert("G", Imf::Slice(Imf::FLOAT, base + 1 * sizeof(float), x_stride, y_stride));
        frame.insert("B", Imf::Slice(Imf::FLOAT, base + 2 * sizeof(float), x_stride, y_stride));

        Imf::OutputFile file(stream, header);
        file.setFrameBuffer(frame);
        file.writePixels(image.height);
    } catch (const std::exception& e) {
        fail(path, "cannot encode EXR (" + one_line(e.what()) + ")");
    }
    outputs.add_file(path, stream.data().data(), stream.data().size());
}

void write_exr(const Image& image, const std::string& path) {
    StagedOutputs outputs;
    stage_exr(image, path, outputs);
    outputs.commit();
}

bool is_supported_image_path(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".png" || ext == ".exr";
}

void write_image(const Image& image, const std::string& path, DisplayEncoding encoding) {
    const std::string ext = lower_extension(path);
    if (ext == ".png") return write_png(image, path, encoding);
    if (ext == ".exr") return write_exr(image, path);
    fail(path, "unknown image format (expected .png or .exr)");
}

void check_output_writable(const std::string& path) {
    if (path.empty()) throw ImageIoError("(empty path): no output file name given");
    std::error_code ec;
    const fs::path target(path);
    if (fs::is_directory(target, ec)) fail(path, "is a directory, expected a file name");
    // "a/b/" has an empty file name: it names a folder whether or not it exists.
    if (!target.has_filename()) fail(path, "names a folder, expected a file name");
    check_not_special(path);

    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const fs::file_status status = fs::status(folder, ec);
    if (!fs::exists(status)) fail(path, "folder '" + folder.string() + "' does not exist");
    if (!fs::is_directory(status)) fail(path, "'" + folder.string() + "' is not a folder");

    // Temporary and probe names are short whatever the output's (file_io.h), so only the final
    // rename would fail on a name the folder cannot hold: after the render.
    const long name_max = ::pathconf(folder.c_str(), _PC_NAME_MAX);
    const std::size_t name_bytes = target.filename().string().size();
    if (name_bytes > static_cast<std::size_t>(name_max > 0 ? name_max : 255)) {
        fail(path, "file name is " + std::to_string(name_bytes) + " bytes, longer than the " +
                       std::to_string(name_max > 0 ? name_max : 255) + " its folder allows");
    }

    const std::string probe = probe_path(path, static_cast<long>(::getpid()));
    std::FILE* file = std::fopen(probe.c_str(), "wx");  // exclusive: never clobbers a file
    if (!file && errno == EEXIST) {
        // A stale probe from a crashed run with the same pid: it is ours to replace.
        std::remove(probe.c_str());
        file = std::fopen(probe.c_str(), "wx");
    }
    if (!file)
        fail(path, "cannot write in folder '" + folder.string() + "' (" + errno_text(errno) + ")");
    std::fclose(file);
    std::remove(probe.c_str());
}

namespace {

// Opens `path` with libpng's simplified API and reads its header only (no pixels yet); the
// caller frees `png`.
void begin_png_read(const std::string& path, png_image& png) {
    check_readable(path);
    std::memset(&png, 0, sizeof(png));
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&png, path.c_str())) {
        const std::string message = png.message;
        png_image_free(&png);
        fail(path, "cannot read PNG (" + message + ")");
    }
}

}  // namespace

Image read_png(const std::string& path, DisplayEncoding encoding) {
    png_image png;
    begin_png_read(path, png);
    try {
        check_decodable_size(path, png.width, png.height);
    } catch (const ImageIoError&) {
        png_image_free(&png);
        throw;
    }
    png.format = PNG_FORMAT_RGB;
    const int width = static_cast<int>(png.width);
    const int height = static_cast<int>(png.height);
    if (const auto bytes = file_size(path); bytes && *bytes < png_min_file_bytes(width, height)) {
        png_image_free(&png);
        fail(path, "cannot read PNG (" + std::to_string(*bytes) + " bytes cannot hold a " +
                       size_text(width, height) + " image)");
    }
    std::vector<png_byte> rgb;
    Image image;
    try {
        image = Image(width, height);  // the larger buffer first: it fails sooner
        // Zero-filled: with no background colour libpng composites alpha onto the buffer (black).
        rgb.assign(PNG_IMAGE_SIZE(png), 0);
    } catch (const std::bad_alloc&) {
        png_image_free(&png);
        fail_out_of_memory(path, width, height);
    }
    const png_int_32 stride = static_cast<png_int_32>(PNG_IMAGE_ROW_STRIDE(png));
    if (!png_image_finish_read(&png, nullptr, rgb.data(), stride, nullptr)) {
        const std::string message = png.message;
        png_image_free(&png);
        fail(path, "cannot read PNG (" + message + ")");
    }

    std::array<float, 256> direct{};
    for (int i = 0; i < 256; ++i) direct[i] = static_cast<float>(i) / 255.0f;
    const std::array<float, 256>& lut =
        encoding == DisplayEncoding::Srgb ? srgb8_to_linear_table() : direct;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        image.pixels[i] = Vec3(lut[rgb[3 * i + 0]], lut[rgb[3 * i + 1]], lut[rgb[3 * i + 2]]);
    }
    return image;
}

Image read_exr(const std::string& path) {
    check_readable(path);
    const ImageSize claimed = read_exr_data_window(path);
    check_decodable_size(path, claimed.width, claimed.height);
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i window = file.header().dataWindow();
        const long long width = static_cast<long long>(window.max.x) - window.min.x + 1;
        const long long height = static_cast<long long>(window.max.y) - window.min.y + 1;
        check_decodable_size(path, width, height);
        Image image(static_cast<int>(width), static_cast<int>(height));
        char* base = reinterpret_cast<char*>(image.pixels.data());
        const std::size_t x_stride = sizeof(Vec3);
        const std::size_t y_stride = x_stride * static_cast<std::size_t>(width);
        Imf::FrameBuffer frame;
        const char* names[3] = {"R", "G", "B"};
        for (int c = 0; c < 3; ++c) {
            // Slice::Make offsets the base by the window origin; missing channels fill with 0.
            frame.insert(names[c], Imf::Slice::Make(Imf::FLOAT, base + c * sizeof(float), window,
                                                    x_stride, y_stride, 1, 1, 0.0));
        }
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        return image;
    } catch (const ImageIoError&) {
        throw;
    } catch (const std::bad_alloc&) {
        fail_out_of_memory(path, claimed.width, claimed.height);
    } catch (const std::exception& e) {
        fail(path, "cannot read EXR (" + one_line(e.what()) + ")");
    }
}

ImageSize read_image_size(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".exr") {
        check_readable(path);
        return read_exr_data_window(path);
    }
    if (ext != ".png") fail(path, "unknown image format (expected .png or .exr)");
    png_image png;
    begin_png_read(path, png);
    const ImageSize size{png.width, png.height};
    png_image_free(&png);
    return size;
}

Image read_image(const std::string& path, DisplayEncoding encoding) {
    const std::string ext = lower_extension(path);
    if (ext == ".png") return read_png(path, encoding);
    if (ext == ".exr") return read_exr(path);
    fail(path, "unknown image format (expected .png or .exr)");
}

}  // namespace fastrt
