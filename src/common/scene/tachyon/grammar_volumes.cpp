// SCALARVOL: Tachyon's volume rendering of a grid of 8-bit scalars read from a raw file.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "common/base/input_limits.h"
#include "common/scene/tachyon/grammar.h"

namespace fastrt::tachyon {

namespace {

constexpr const char* kScalarvol = "SCALARVOL";

// The grid's bytes, the first `voxels` of the file (a longer file is fine, as in Tachyon), or
// why they cannot be read. The size is checked before anything is allocated.
std::string read_voxels(const std::string& path, std::uint64_t voxels,
                        std::vector<std::uint8_t>& out) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) return "cannot be read";
    if (std::filesystem::is_directory(path, ec)) return "is a folder";
    if (size < voxels) {
        return "holds " + std::to_string(size) + " bytes, fewer than the " +
               std::to_string(voxels) + " voxels of DIM";
    }
    std::ifstream file(path, std::ios::binary);
    if (!file) return "cannot be opened";
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(voxels));
    file.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(voxels));
    if (static_cast<std::uint64_t>(file.gcount()) != voxels) return "could not be read in full";
    out = std::move(bytes);
    return {};
}

}  // namespace

// SCALARVOL MIN v MAX v DIM x y z FILE name, then a texture whose COLOR is the fallback's and
// whose OPACITY scales the density (its other coefficients are Tachyon's fixed ones: the box is
// unlit). Where the file cannot give DIM's voxels Tachyon warns and draws the box in COLOR;
// fastrt does the same.
void read_scalarvol(Reader& r) {
    TokenCursor& in = *r.in;
    ScalarVolume v;
    const DVec3 a = in.keyword_point("MIN", kScalarvol);
    const DVec3 b = in.keyword_point("MAX", kScalarvol);
    // Tachyon's box is the one its two corners span, in whichever order they are written.
    v.min = glm::min(a, b);
    v.max = glm::max(a, b);
    in.expect("DIM", kScalarvol);
    long long dims[3];
    for (long long& d : dims) d = in.integer("DIM", -(1LL << 31), (1LL << 31) - 1);
    const std::size_t dim_at = in.last_offset();
    in.expect("FILE", kScalarvol);
    const TachyonToken name = in.need("a file name after FILE");
    r.volume_texture = true;
    const Texture texture = read_texture(r);
    r.volume_texture = false;
    v.density = texture.opacity;
    v.color = texture.color;

    std::string why;
    const long long voxels = dims[0] * dims[1] * dims[2];
    if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1) {
        // Tachyon reads nothing for a zero side; a negative one would index outside its grid.
        why = "DIM " + std::to_string(dims[0]) + " " + std::to_string(dims[1]) + " " +
              std::to_string(dims[2]) + " has a side below 1";
    } else if (dims[0] * dims[1] > kMaxScalarVolumeVoxels || voxels > kMaxScalarVolumeVoxels) {
        in.fail(dim_at, "SCALARVOL DIM gives " + std::to_string(voxels) +
                            " voxels, more than the limit of " +
                            std::to_string(kMaxScalarVolumeVoxels));
    } else {
        v.dim_x = static_cast<int>(dims[0]);
        v.dim_y = static_cast<int>(dims[1]);
        v.dim_z = static_cast<int>(dims[2]);
        std::filesystem::path path(std::string(name.text));
        if (path.is_relative() && !r.base_dir.empty())
            path = std::filesystem::path(r.base_dir) / path;
        why = read_voxels(path.string(), static_cast<std::uint64_t>(voxels), v.values);
        if (why.empty() && r.files_read) r.files_read->push_back(path.string());
        if (!why.empty()) why = "file '" + shown(name.text) + "' " + why;
    }
    if (!why.empty()) {
        in.warn(name.offset, "SCALARVOL " + why +
                                 ": the box is drawn in its flat COLOR, as "
                                 "Tachyon does");
        v.values.clear();
        v.dim_x = v.dim_y = v.dim_z = 1;
    }
    r.builder.scene().scalar_volumes.push_back(std::move(v));
}

}  // namespace fastrt::tachyon
