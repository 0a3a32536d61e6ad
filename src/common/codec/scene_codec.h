// The scene as bytes: rank 0 loads and validates the scene once and broadcasts this encoding
// (invariant 3, docs/architecture.md), so workers need no shared file system; meshes travel as
// data.
//
// Format (all little-endian): "FRTS", format version u32, the schema id u64 (a hash of the
// field lists' names and types: bytes from a build with other lists are refused), then every
// Scene field as the lists of wire_fields.h give them (declaration order). Floats are their IEEE
// bits (u32), so a round trip is bit-exact; ints are i32, bools u8, counts and string lengths u32.
// Decoding checks every length against the bytes left before allocating, so a corrupt message
// throws SceneCodecError instead of crashing or allocating gigabytes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/codec/byte_stream.h"
#include "common/scene/render_settings.h"
#include "common/scene/scene.h"

namespace fastrt {

// 5: the header carries the schema id of the field lists (wire::schema_id<Scene>()).
// 6: the shader mode (shadow filter, quality, transparency, outline); texture images and texture
// maps, Material::texture; the camera's thin lens (depth of field); clip groups
// (Scene::clip_groups, Material::clip_group).
// 7: Tachyon's texture functions 1-9 (TextureMap::color), Projection::Fisheye, Light::visible,
// Material::light_tints_highlight, Scene::scalar_volumes.
// 8: positions in double (DVec3).
// 9: Light::two_sided; Light::visible also for rect lights; Material::emission.
constexpr std::uint32_t kSceneCodecVersion = 9;

std::vector<std::uint8_t> encode_scene(const Scene& scene);

// The inverse of encode_scene. Throws SceneCodecError on truncation, trailing bytes, a bad magic
// or version, a count larger than the remaining bytes could hold, an invalid enum or bool, or an
// out-of-range index (material, triangle vertex), and on a normals array whose size is neither 0
// nor the position count.
Scene decode_scene(const std::uint8_t* data, std::size_t size);
inline Scene decode_scene(const std::vector<std::uint8_t>& bytes) {
    return decode_scene(bytes.data(), bytes.size());
}

// A hash of everything that decides the rendered bits: the encoded scene (with its own settings
// block), the effective settings after command-line overrides, the image size and the build id.
// Two renders with the same fingerprint produce the same bits; checkpoints store it.
std::uint64_t render_fingerprint(const Scene& scene, const RenderSettings& effective_settings,
                                 std::string_view build_id);

}  // namespace fastrt
