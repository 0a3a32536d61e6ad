// What an input may make fastrt allocate: the largest image a run makes or reads, and the
// largest file of each kind it reads. Each file is checked against its limit (stat) before a
// byte of it is read, so a sparse 100 GB file is refused at once; docs/robustness.md ("Class
// 3") lists them with the reasons for each number.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace fastrt {

// An image side, in pixels.
inline constexpr std::int64_t kMaxImageSide = 65536;
// width x height: 2^28 pixels, 3.2 GiB of float film; bounds what a small input can allocate.
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{1} << 28;

// Texels of one texture image (width x height x depth): 768 MiB of RGB, which a Tachyon
// IMAGEDEF can only ask for with at least 1 GiB of hexadecimal text.
inline constexpr std::int64_t kMaxTextureTexels = std::int64_t{1} << 28;

// Voxels (bytes) of one scalar volume (Tachyon's SCALARVOL): 1 GiB, four times a 512^3 grid;
// the file is checked to hold them before they are allocated.
inline constexpr std::int64_t kMaxScalarVolumeVoxels = std::int64_t{1} << 30;

inline constexpr std::uint64_t kGiB = std::uint64_t{1} << 30;

// A JSON scene is held as a DOM of a few times its size; meshes belong in OBJ files.
inline constexpr std::uint64_t kMaxJsonSceneBytes = 1 * kGiB;
// A Tachyon scene or INCLUDE file: VMD writes about 180 bytes an atom, so 4 GiB holds some
// 20 million atoms (a 10M-atom export, about 1.8 GB, loads).
inline constexpr std::uint64_t kMaxTachyonFileBytes = 4 * kGiB;
// An OBJ mesh: about 40 million triangles.
inline constexpr std::uint64_t kMaxObjMeshBytes = 2 * kGiB;
// A checkpoint: the largest film's tiles take 3.25 GiB (13 bytes a pixel); the rest is room for
// records written twice (re-issued tiles).
inline constexpr std::uint64_t kMaxCheckpointBytes = 16 * kGiB;
// A --reference image: an uncompressed 32-bit RGBA EXR of the largest image is 4 GiB.
inline constexpr std::uint64_t kMaxReferenceBytes = 8 * kGiB;

// "1 GiB", or the byte count when it is not a whole number of GiB.
std::string byte_limit_text(std::uint64_t bytes);

// When the file at `path` is a regular file larger than `limit` bytes: "is N bytes, more than
// the <limit> limit for <kind>" (kind: "a JSON scene", ...). Nothing when it is within the
// limit or cannot be stat'ed (opening it then reports why).
std::optional<std::string> file_size_excess(const std::string& path, std::uint64_t limit,
                                            const std::string& kind);

}  // namespace fastrt
