// Reading and writing images: 8-bit sRGB PNG and 32-bit float linear OpenEXR.
//
// Conventions: an Image holds linear RGB floats (see common/image/image.h). PNG files hold
// sRGB-encoded 8-bit values; EXR files hold the linear floats unchanged (channels R, G, B,
// 32-bit FLOAT, ZIP compression).
//
// Writes are atomic at the file level: the data goes to temporary_path(path) (common/base/
// file_io.h: ".<name>.<pid>.tmp" in the same folder),
// is flushed to disk, and is then renamed onto <path>. A crash never leaves a partial image under
// the final name; on failure the temporary file is removed. Consequences of the rename: a
// symlink at <path> is replaced by a regular file (not written through), and a device, FIFO or
// socket at <path> (/dev/null, /dev/stdout) is refused. Two threads of one process must not write
// the same path at the same time (they would share the temporary name).
//
// Every failure throws ImageIoError with a one-line message that starts with the file name, e.g.
// "out/x.png: cannot write (Permission denied)".
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "common/base/file_io.h"
#include "common/base/staged_outputs.h"
#include "common/image/image.h"
#include "common/image/png_pieces.h"

namespace fastrt {

// Image files fail as every file does (common/base/file_io.h).
using ImageIoError = FileError;

// Exact sRGB transfer functions (IEC 61966-2-1). linear_to_srgb clamps its input to [0, 1]
// first and maps NaN to 0; srgb_to_linear applies the curve as is (meant for [0, 1]).
float linear_to_srgb(float linear);
float srgb_to_linear(float srgb);

// Clamp to [0, 1], sRGB-encode, round to the nearest of 0..255. Non-finite values (NaN and
// +-infinity) give 0, so one bad pixel shows up black instead of crashing or saturating.
std::uint8_t to_srgb8(float linear);

// A linear value as a display value in [0, 1] (clamped; NaN gives 0), and as an 8-bit code.
float encode_display(float linear, DisplayEncoding encoding);
std::uint8_t to_display8(float linear, DisplayEncoding encoding);

// Writes an 8-bit RGB PNG row by row as the rows become available, so that no whole image need
// be held: the rows go to temporary_path(path) (see above), which finish() renames onto path. An
// unfinished writer (an error, an exception, an interrupted render) removes its temporary file
// when destroyed, so path never holds a partial image. Throws ImageIoError as write_png does;
// after a throw the writer is closed and only its destructor may be called.
class PngStreamWriter {
  public:
    PngStreamWriter(const std::string& path, int width, int height,
                    DisplayEncoding encoding = DisplayEncoding::Srgb, PngOptions options = {});
    ~PngStreamWriter();
    PngStreamWriter(const PngStreamWriter&) = delete;
    PngStreamWriter& operator=(const PngStreamWriter&) = delete;

    // The next row from the top: `width` linear pixels, encoded as write_png encodes them.
    void write_row(const Vec3* pixels);
    // The next rows as a piece (common/image/png_pieces.h) that a PngPieceEncoder with this
    // writer's encoding and options made, on any thread or rank: `bytes` holds piece.bytes
    // bytes. Only at a piece's start (rows_written() a multiple of kPngPieceRows).
    void write_piece(const PngPiece& piece, const std::uint8_t* bytes);
    int rows_written() const { return rows_written_; }
    int width() const { return width_; }

    // After the last row: ends the PNG, flushes it to disk and renames it onto path, or onto
    // `other_path` in the same file system (fastrt's preview of an interrupted render).
    void finish();
    void finish_as(const std::string& other_path);
    // The same, but the rename is left to `outputs` (renamed with the run's other outputs).
    void finish_staged(StagedOutputs& outputs);

    // Closes and removes the temporary file (what the destructor does when not finished).
    void abandon() noexcept;

  private:
    struct State;  // the file and the zlib stream, kept out of this header
    void write_chunk(const char type[4], const std::uint8_t* data, std::size_t bytes);
    void write_idat(bool all);  // the buffered stream as IDAT chunks (all: the partial last one)
    [[noreturn]] void fail_and_close(int err);
    void complete(const std::string& target);  // ends, flushes and closes; errors name target

    std::string path_;
    std::string tmp_;
    int width_;
    int height_;
    DisplayEncoding encoding_;
    int rows_written_ = 0;
    State* state_ = nullptr;  // owned; null once finished or abandoned
};

// 8-bit RGB PNG (with an sRGB chunk): codes from to_display8. Non-finite values are written as 0.
// Direct is only for tools that copy 8-bit codes unchanged (fastrt_montage): fastrt's images
// are always sRGB. A PngStreamWriter fed the image's rows writes the same bytes.
void write_png(const Image& image, const std::string& path,
               DisplayEncoding encoding = DisplayEncoding::Srgb, PngOptions options = {});

// Linear float RGB OpenEXR: channels R, G, B as 32-bit FLOAT, bit-exact.
void write_exr(const Image& image, const std::string& path);

// write_png and write_exr without the rename: the complete file waits under its temporary name
// in `outputs`, to be renamed with the run's other outputs (common/base/staged_outputs.h).
void stage_png(const Image& image, const std::string& path, StagedOutputs& outputs,
               DisplayEncoding encoding = DisplayEncoding::Srgb, PngOptions options = {});
void stage_exr(const Image& image, const std::string& path, StagedOutputs& outputs);

// Dispatch on the extension, case-insensitive: ".png" or ".exr". Any other extension throws
// "<path>: unknown image format (expected .png or .exr)".
void write_image(const Image& image, const std::string& path,
                 DisplayEncoding encoding = DisplayEncoding::Srgb);

// True when write_image / read_image understand the extension of path (.png or .exr, any case).
bool is_supported_image_path(const std::string& path);

// Call before a long render so that a bad output path fails in the first second. Throws
// ImageIoError if path is empty, names a directory or a device/FIFO/socket, if its folder does not
// exist or is not a folder, or if a probe file cannot be created in that folder (the probe is
// probe_path(path, pid), removed at once). Refuses a file name longer than the folder allows
// (NAME_MAX, 255 bytes on Linux file systems), which no rename could create. Never creates, opens
// or truncates path itself. Does not look at the extension: see is_supported_image_path.
void check_output_writable(const std::string& path);

// The width and height an image file's header claims (.png or .exr, as read_image), read
// without decoding or allocating any pixel; nothing is checked against the limits. Throws
// ImageIoError as read_image does for a missing, unreadable or malformed file.
struct ImageSize {
    std::int64_t width = 0;
    std::int64_t height = 0;
};
ImageSize read_image_size(const std::string& path);

// The readers below check the header's size against kMaxImageSide and kMaxImagePixels
// (common/base/input_limits.h) before they allocate anything: "<path>: image is 37800x37800,
// more than fastrt reads (65536 a side, 268435456 pixels)"; running out of memory while
// decoding is "<path>: out of memory decoding a WxH image".

// Any PNG (grey, palette, 16-bit, with alpha...) converted by libpng to 8-bit sRGB RGB and
// decoded to linear floats (the inverse of `encoding`). Alpha is composited onto black.
Image read_png(const std::string& path, DisplayEncoding encoding = DisplayEncoding::Srgb);

// The R, G and B channels of an OpenEXR file as floats (half and uint channels converted);
// channels that are missing read as 0. The data window becomes the image; its origin is dropped.
Image read_exr(const std::string& path);

// Dispatch on the extension like write_image.
Image read_image(const std::string& path, DisplayEncoding encoding = DisplayEncoding::Srgb);

}  // namespace fastrt
