// Reading the 24-bit image files Tachyon's image-map textures name: binary PPM (P6) and
// uncompressed true-colour TGA, as Tachyon's own readers accept them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fastrt {

// An 8-bit RGB raster in the row order Tachyon keeps in memory, which is the order its texture
// lookups index (v = 0 is row 0): a PPM's first row first; a TGA's bottom row first, whatever
// its origin bit says (a top-origin TGA is flipped on reading, as Tachyon does).
struct RgbRaster {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;  // 3 bytes a pixel, x fastest
};

// What became of reading one file. Unreadable: nothing usable (`problem` says why; Tachyon
// would fake the image as solid white). Truncated: the file ended inside the pixel data; the
// missing bytes are zero, as Tachyon renders such a file, and `problem` says so.
enum class RasterStatus : std::uint8_t { Ok, Truncated, Unreadable };

struct RasterRead {
    RasterStatus status = RasterStatus::Unreadable;
    RgbRaster raster;
    std::string problem;  // empty when Ok; otherwise one phrase, no file name
};

// Which reader a name picks, as Tachyon's readimage does, by the first of ".ppm", ".tga",
// ".jpg", ".png", ".gif", ".tiff", ".rgb", ".xpm" that the name contains (anywhere, not only at
// its end); a name with none of them is read as a PPM. Other: a format fastrt does not read.
enum class ImageFileKind : std::uint8_t { Ppm, Tga, Other };
ImageFileKind image_file_kind(const std::string& name);

// Reads the image at `path`, choosing the format by `name` (image_file_kind). A file that
// declares more than `max_texels` pixels, or that would have more than `max_fill_bytes` of its
// pixel data zero-filled, is Unreadable: nothing larger than the limits is allocated.
RasterRead read_ppm_tga(const std::string& path, const std::string& name, std::int64_t max_texels,
                        std::uint64_t max_fill_bytes);

// The same from bytes already in memory (the readers proper; read_ppm_tga loads the file).
RasterRead decode_ppm(const std::vector<std::uint8_t>& bytes, std::int64_t max_texels,
                      std::uint64_t max_fill_bytes);
RasterRead decode_tga(const std::vector<std::uint8_t>& bytes, std::int64_t max_texels,
                      std::uint64_t max_fill_bytes);

}  // namespace fastrt
