// The JSON scene reader's parts, shared by json_scene.cpp (the scene's blocks) and
// json_objects.cpp (objects, meshes, transforms). Internal to common/scene: the public entry
// point is parse_scene_json (scene_loader.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "common/scene/json_reader.h"
#include "common/scene/scene.h"

namespace fastrt::json_scene {

// Why a file a scene names could not be opened: `cannot open "model.obj" at "scenes/model.obj"
// (No such file or directory)`, the name as the scene gives it, the path it was looked for at
// (relative names are relative to the scene file; left out when the same) and the system's
// reason.
std::string cannot_open_message(const std::string& file, const std::string& path,
                                const std::string& reason);

// A colour: [r, g, b], each in [0, max] (radiometric_limits.h).
Vec3 read_color(const JsonCursor& c, double max);
// A colour, or one number s meaning [s, s, s].
Vec3 read_color_or_grey(const JsonCursor& c, double max);
// A position: each coordinate within coordinate_bounds() (coordinate_limits.h).
DVec3 read_point(const JsonCursor& c);
// A radius or length within size_bounds().
float read_size(const JsonCursor& c);
float read_float(const JsonCursor& c, const Bounds& bounds = Bounds::any());
int read_int(const JsonCursor& c, int lo, int hi);
// A vector that must not be zero, as written; each component within coordinate_bounds().
Vec3 read_nonzero_vec3(const JsonCursor& c);
// A non-zero vector, normalised (in double precision, so tiny vectors survive).
Vec3 read_direction(const JsonCursor& c);
bool parallel(DVec3 a, DVec3 b);
// Index of the string at `c` in `names`; an unknown name fails with the nearest suggestion.
std::size_t read_enum(const JsonCursor& c, std::string_view what,
                      const std::vector<std::string>& names);
// The scene's materials and their indices by name: a scene may define tens of thousands, and
// every object names one.
struct MaterialNames {
    explicit MaterialNames(const std::vector<Material>& list);
    const std::vector<Material>& materials;
    std::unordered_map<std::string, std::uint32_t> index;
};
// The index of the material named at `object.material`, or 0 when there is no such key.
std::uint32_t read_material_ref(const JsonCursor& object, const MaterialNames& materials);

// ---- json_textures.cpp ----
// Names of images or textures, and their indices.
using NameIndex = std::unordered_map<std::string, std::uint32_t>;
// "images": {name: {"size": [w, h, d], "rgb": [3 codes a texel] or "file": raw RGB bytes}}.
// Exactly `size` bytes from the raw file the string at `c` names (relative to base_dir), each
// `per_byte` ("3 a texel", "1 a voxel"), its size checked before a byte is read.
void read_raw_file(const JsonCursor& c, const std::string& base_dir,
                   std::vector<std::string>* files_read, std::uint8_t* data, std::uint64_t size,
                   const char* per_byte);

void read_images(const std::optional<JsonCursor>& c, const std::string& base_dir,
                 std::vector<std::string>* files_read, Scene& scene, NameIndex& names);
// "textures": {name: {"type": "volume", "image": name, "center", "offset", "scale", "u_axis",
// "v_axis", "w_axis"}}, or a procedural "type" ("checker", "grit", "marble", "wood",
// "gradient", "cylindrical_checker") with "center", "offset", "scale" and, for grit and
// gradient, "color".
void read_textures(const std::optional<JsonCursor>& c, const NameIndex& images, Scene& scene,
                   NameIndex& names);
// A material's "texture": the index of the texture it names.
std::uint32_t read_texture_ref(const JsonCursor& c, const NameIndex& textures);

// ---- json_volumes.cpp ----
// "scalar_volumes": [{"min", "max", "size": [x, y, z], "values": [codes] or "file": raw bytes
// (neither: the box in flat "color"), "density", "color"}].
void read_scalar_volumes(const std::optional<JsonCursor>& c, const std::string& base_dir,
                         std::vector<std::string>* files_read, Scene& scene);

// Where mesh files named in the scene are looked up.
struct LoadContext {
    std::string base_dir;
    const MaterialNames* materials;
    std::vector<std::string>* files_read = nullptr;  // SceneLoadOptions::files_read
};

// One element of "objects", appended to the scene.
void read_object(const JsonCursor& c, const LoadContext& ctx, Scene& scene);

}  // namespace fastrt::json_scene
