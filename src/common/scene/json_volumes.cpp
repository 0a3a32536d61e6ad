// The JSON scene's "scalar_volumes": Tachyon's SCALARVOL, a grid of 8-bit scalars in a box.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/base/input_limits.h"
#include "common/base/message_text.h"
#include "common/scene/json_scene_parts.h"
#include "common/scene/radiometric_limits.h"

namespace fastrt::json_scene {

namespace {

ScalarVolume read_scalar_volume(const JsonCursor& c, const std::string& base_dir,
                                std::vector<std::string>* files_read) {
    c.expect_object();
    c.check_keys({"min", "max", "size", "values", "file", "density", "color"});
    ScalarVolume v;
    v.min = read_point(c.require("min"));
    const JsonCursor max = c.require("max");
    v.max = read_point(max);
    if (!(v.min.x <= v.max.x && v.min.y <= v.max.y && v.min.z <= v.max.z)) {
        max.fail("must be at least \"min\" in every component");
    }
    const JsonCursor size = c.require("size");
    const std::vector<JsonCursor> sides = size.elements();
    if (sides.size() != 3) size.fail("expected [x, y, z] voxel counts");
    constexpr int kMaxSide = 1 << 30;
    v.dim_x = read_int(sides[0], 1, kMaxSide);
    v.dim_y = read_int(sides[1], 1, kMaxSide);
    v.dim_z = read_int(sides[2], 1, kMaxSide);
    const std::int64_t xy = std::int64_t{v.dim_x} * v.dim_y;
    if (xy > kMaxScalarVolumeVoxels || xy * v.dim_z > kMaxScalarVolumeVoxels) {
        size.fail("gives more voxels than the limit of " + std::to_string(kMaxScalarVolumeVoxels));
    }
    const auto voxels = static_cast<std::size_t>(xy * v.dim_z);
    if (auto d = c.find("density")) v.density = read_float(*d);
    if (auto col = c.find("color")) v.color = read_color(*col, kMaxRadiance);
    const std::optional<JsonCursor> values = c.find("values");
    const std::optional<JsonCursor> file = c.find("file");
    if (values && file) c.fail("takes at most one of \"values\" and \"file\"");
    if (values) {
        // The count is checked before anything is allocated for the voxels.
        const std::vector<JsonCursor> codes = values->elements();
        if (codes.size() != voxels) {
            values->fail("expected " + std::to_string(voxels) + " values (1 a voxel), got " +
                         std::to_string(codes.size()));
        }
        v.values.reserve(voxels);
        for (const JsonCursor& code : codes) {
            v.values.push_back(static_cast<std::uint8_t>(read_int(code, 0, 255)));
        }
    } else if (file) {
        v.values.resize(voxels);
        read_raw_file(*file, base_dir, files_read, v.values.data(), v.values.size(), "1 a voxel");
    }
    return v;
}

}  // namespace

void read_scalar_volumes(const std::optional<JsonCursor>& c, const std::string& base_dir,
                         std::vector<std::string>* files_read, Scene& scene) {
    if (!c) return;
    for (const JsonCursor& v : c->elements()) {
        scene.scalar_volumes.push_back(read_scalar_volume(v, base_dir, files_read));
    }
}

}  // namespace fastrt::json_scene
