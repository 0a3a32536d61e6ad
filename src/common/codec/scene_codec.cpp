#include "common/codec/scene_codec.h"

#include <cstring>

#include "common/base/hash.h"
#include "common/base/huge_pages.h"
#include "common/codec/field_codec.h"

namespace fastrt {

// Tripwires: a field added to one of these structs must be added to its list in wire_fields.h
// (and so to the encoding and the fingerprint), or a resumed render could silently mix images made
// with different settings. The sizes are those of the x86-64 and AArch64 ABIs. RenderSettings has
// its own, beside its list (render_settings.h).
static_assert(sizeof(Camera) == 104, "Camera changed: update wire_fields.h");
static_assert(sizeof(Light) == 136, "Light changed: update wire_fields.h");
static_assert(sizeof(Sphere) == 32, "Sphere changed: update wire_fields.h");
static_assert(sizeof(Plane) == 40, "Plane changed: update wire_fields.h");
static_assert(sizeof(Cylinder) == 48, "Cylinder changed: update wire_fields.h");
static_assert(sizeof(InfiniteCylinder) == 48, "InfiniteCylinder changed: update wire_fields.h");
static_assert(sizeof(Ring) == 48, "Ring changed: update wire_fields.h");
static_assert(sizeof(BackgroundGradient) == 56, "BackgroundGradient changed: update wire_fields.h");
static_assert(sizeof(Fog) == 28, "Fog changed: update wire_fields.h");
static_assert(sizeof(AmbientOcclusion) == 24, "AmbientOcclusion changed: update wire_fields.h");

namespace {

constexpr char kMagic[4] = {'F', 'R', 'T', 'S'};

}  // namespace

namespace {

// At least the bytes of the scene's large arrays (each field is written at its size, without
// padding): reserved at once, so that a VMD-sized scene's bytes are written once, not copied
// as the vector doubles (and its pages touched twice over).
std::size_t array_bytes(const Scene& scene) {
    std::size_t n = scene.spheres.size() * sizeof(Sphere) +
                    scene.cylinders.size() * sizeof(Cylinder) + scene.rings.size() * sizeof(Ring);
    for (const Mesh& m : scene.meshes) {
        n += m.positions.size() * sizeof(DVec3) + m.triangles.size() * sizeof(UVec3) +
             (m.normals.size() + m.colors.size()) * sizeof(Vec3);
    }
    return n;
}

}  // namespace

std::vector<std::uint8_t> encode_scene(const Scene& scene) {
    ByteWriter w;
    const std::size_t reserved = array_bytes(scene) + (std::size_t{64} << 10);
    w.reserve(reserved);
    advise_huge_pages(w.bytes().data(), reserved);
    w.raw(kMagic, sizeof kMagic);
    w.u32(kSceneCodecVersion);
    w.u64(wire::schema_id<Scene>());
    wire::Writer(w).value(scene);
    return w.take();
}

Scene decode_scene(const std::uint8_t* data, std::size_t size) {
    ByteReader r(data, size);
    r.set_context("header");
    if (std::memcmp(r.raw(sizeof kMagic), kMagic, sizeof kMagic) != 0) {
        throw SceneCodecError("scene data: bad magic (not an encoded fastrt scene)");
    }
    const std::uint32_t version = r.u32();
    if (version != kSceneCodecVersion) {
        throw SceneCodecError("scene data: format version " + std::to_string(version) +
                              ", this build reads version " + std::to_string(kSceneCodecVersion) +
                              " (all ranks must run the same build)");
    }
    const std::uint64_t schema = r.u64();
    if (schema != wire::schema_id<Scene>()) {
        throw SceneCodecError("scene data: written with other field lists (schema " +
                              hex64(schema) + ", this build's " + hex64(wire::schema_id<Scene>()) +
                              "; all ranks must run the same build)");
    }

    Scene scene;
    r.set_context("image, camera and settings");
    wire::Reader(r, &scene.materials).value(scene);

    r.set_context("");
    if (r.remaining() != 0) r.fail(std::to_string(r.remaining()) + " trailing bytes");
    return scene;
}

std::uint64_t render_fingerprint(const Scene& scene, const RenderSettings& effective_settings,
                                 std::string_view build_id) {
    // Hashed in two parts so a large mesh is not copied once more: the scene's bytes, then the
    // rest keyed by that hash.
    const std::vector<std::uint8_t> scene_bytes = encode_scene(scene);
    const std::uint64_t scene_hash =
        hash_bytes(scene_bytes.data(), scene_bytes.size(), 0x4652545346503031ull);  // "FRTSFP01"

    ByteWriter w;
    wire::Writer(w).value(effective_settings);
    w.i32(scene.width);
    w.i32(scene.height);
    w.string(build_id);
    return hash_bytes(w.bytes().data(), w.size(), scene_hash);
}

}  // namespace fastrt
