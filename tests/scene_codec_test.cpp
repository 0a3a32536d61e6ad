// The scene codec that carries the validated scene to workers: a bit-exact round trip of every
// field (compared through the codec's own field lists), pinned bytes, clean errors (never a crash)
// for truncated or corrupt bytes, the render fingerprint, and hash_bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "common/base/hash.h"
#include "common/codec/field_codec.h"
#include "common/codec/scene_codec.h"
#include "float_bits.h"
#include "wire_fields_compare.h"

namespace fastrt {
namespace {

// The nearest other value a setting accepts: each must change the fingerprint.
bool nudged(const SettingField<bool>&, bool v) {
    return !v;
}
int nudged(const SettingField<int>& f, int v) {
    for (int next = v + 1; next <= f.max; ++next) {
        if (f.accepts(next)) return next;
    }
    for (int next = v - 1; next >= f.min; --next) {
        if (f.accepts(next)) return next;
    }
    ADD_FAILURE() << f.key << " accepts only " << v;
    return v;
}
float nudged(const SettingField<float>& f, float v) {
    return std::nextafter(v, static_cast<float>(std::min(f.max, 1e30)));
}
std::uint64_t nudged(const SettingField<std::uint64_t>&, std::uint64_t v) {
    return v ^ 1;
}

// Every field set to a value unlike its default, every light type, a mesh with normals and one
// without, and floats whose bits a printed decimal would lose.
Scene make_rich_scene() {
    Scene s;
    s.width = 321;
    s.height = 123;
    s.camera.position = Vec3(1.25f, -2.5f, 0.1f);
    s.camera.look_at = Vec3(0.3f, 0.7f, -0.0f);
    s.camera.up = Vec3(0.0f, 0.0f, 1.0f);
    s.camera.fov_deg = 37.123456f;
    s.camera.lens_radius = 0.0625f;
    s.camera.focal_distance = 3.5f;
    s.camera.lens_shape = LensShape::Window;
    s.camera.focus_surface = FocusSurface::Plane;
    s.background = Vec3(-0.0f, std::numeric_limits<float>::denorm_min(), 1e-30f);
    s.ambient = Vec3(0.05f, 0.06f, 0.07f);
    s.settings.adaptive_aa = false;
    s.settings.adaptive_shadows = false;
    s.settings.aa_samples = 25;
    s.settings.aa_threshold = 0.0123f;
    s.settings.shadow_samples = 16;
    s.settings.shadow_probes = 9;
    s.settings.corner_sample_factor = 3;
    s.settings.aa_noise_sigmas = 1.5f;
    s.settings.aa_corner_weight = 0.75f;
    s.settings.max_depth = 7;
    s.settings.seed = 0x123456789abcdef0ull;
    s.shader_mode.quality = ShadingQuality::Medium;
    s.shader_mode.transparency = TransparencyModel::Orig;
    s.shader_mode.raster3d = true;
    s.shader_mode.max_transparent_surfaces = 3;

    Material grey;
    grey.name = "default";
    Material glass;
    glass.name = "glass \xc3\xa9";  // UTF-8 passes through as bytes
    glass.diffuse = Vec3(0.1f, 0.2f, 0.3f);
    glass.specular = Vec3(0.4f, 0.5f, 0.6f);
    glass.shininess = 123.0f;
    glass.reflect = 0.1f;
    glass.transmit = 0.9f;
    glass.ior = 1.33f;
    glass.clip_group = 1;
    s.clip_groups.push_back(ClipGroup{{ClipPlane{Vec3(0.0f, 0.0f, -1.0f), 0.25f}}});
    s.clip_groups.push_back(ClipGroup{
        {ClipPlane{Vec3(1.0f, 2.0f, 3.0f), -1e-30f}, ClipPlane{Vec3(-0.5f, 0.0f, 1e-20f), 7.5f}}});
    glass.flat_color = Vec3(0.7f, 0.8f, 0.9f);
    glass.outline = 0.62f;
    glass.outline_width = 0.93f;
    glass.raster3d = true;
    glass.emission = Vec3(0.25f, 0.5f, 2.0f);
    Material unnamed;
    unnamed.name = "";
    unnamed.diffuse = Vec3(0.9f, 0.0f, 0.4f);
    s.materials = {grey, glass, unnamed};

    Light point;
    point.type = LightType::Point;
    point.position = Vec3(4.0f, 8.0f, -4.0f);
    point.color = Vec3(1.0f, 0.9f, 0.8f);
    point.radius = testing::float_from_bits(0x7fc01234u);  // unused field with a NaN payload
    Light directional;
    directional.type = LightType::Directional;
    directional.direction = Vec3(0.0f, -0.8f, 0.6f);
    directional.color = Vec3(0.2f);
    Light rect;
    rect.type = LightType::Rect;
    rect.corner = Vec3(-1.0f, 5.0f, -1.0f);
    rect.edge_u = Vec3(2.0f, 0.0f, 0.1f);
    rect.edge_v = Vec3(0.0f, 0.1f, 2.0f);
    rect.color = Vec3(3.0f, 2.0f, 1.0f);
    rect.visible = true;
    rect.two_sided = false;
    Light sphere;
    sphere.type = LightType::Sphere;
    sphere.position = Vec3(3.0f, 5.0f, 0.5f);
    sphere.radius = 0.5f;
    sphere.color = Vec3(0.7f);
    s.lights = {point, directional, rect, sphere};

    s.spheres = {Sphere{DVec3(0.0f, 1.0f, 2.0f), 1.0f, 1}, Sphere{DVec3(-2.0f), 0.25f, 2}};
    s.planes = {Plane{DVec3(0.0f, -1.0f, 0.0f), Vec3(0.0f, 1.0f, 0.0f), 0}};

    Mesh smooth;
    smooth.positions = {DVec3(0.0f), DVec3(1.0f, 0.0f, 0.0f), DVec3(0.0f, 1.0f, 0.0f),
                        DVec3(1.0f, 1.0f, 0.1f)};
    smooth.triangles = {UVec3(0, 1, 2), UVec3(1, 3, 2)};
    smooth.normals = {Vec3(0.0f, 0.0f, 1.0f), Vec3(0.0f, 0.6f, 0.8f), Vec3(0.6f, 0.0f, 0.8f),
                      Vec3(0.0f, 0.0f, -1.0f)};
    smooth.material = 2;
    Mesh flat;
    flat.positions = {DVec3(5.0f, 0.0f, 0.0f), DVec3(6.0f, 0.0f, 0.0f), DVec3(5.0f, 1.0f, 0.0f)};
    flat.triangles = {UVec3(2, 1, 0)};
    flat.material = 1;
    flat.colors = {Vec3(1.0f, 0.0f, 0.0f), Vec3(0.0f, 1.0f, 0.0f), Vec3(0.0f, 0.0f, 1.0f)};
    s.meshes = {smooth, flat};

    s.camera.projection = Projection::Orthographic;
    s.camera.use_frustum = true;
    s.camera.frustum_left = -0.75f;
    s.camera.frustum_right = 0.5f;
    s.camera.frustum_bottom = -0.25f;
    s.camera.frustum_top = 1.5f;
    s.camera.sample_offset_x = -0.5f;
    s.camera.sample_offset_y = 0.5f;
    s.background_gradient = {BackgroundMode::SkySphere, Vec3(0.0f, 0.0f, 1.0f), 0.9f, -0.2f,
                             Vec3(0.1f, 0.2f, 0.3f),    Vec3(0.4f, 0.5f, 0.6f)};
    s.fog = {FogMode::Exp2, true, 1.5f, 40.0f, 0.07f, Vec3(0.5f, 0.6f, 0.7f)};
    s.ambient_occlusion = {12, Vec3(0.9f, 0.8f, 0.7f), 0.3f, 17.5f};
    s.shader_mode.shadow_filter = false;
    s.settings.hard_shadows = true;
    s.materials[1].ambient = Vec3(0.01f, 0.02f, 0.03f);
    s.lights[0].attenuation = Vec3(1.0f, 0.2f, 0.05f);
    s.lights[0].spot_falloff_start_deg = 20.0f;
    s.lights[0].spot_falloff_end_deg = 45.0f;
    s.cylinders = {Cylinder{DVec3(1.0f, 2.0f, 3.0f), Vec3(0.0f, 9.0f, 0.0f), 0.5f, 1}};
    s.infinite_cylinders = {InfiniteCylinder{DVec3(-1.0f), Vec3(1.0f, 0.0f, 0.0f), 2.0f, 2}};
    s.rings = {Ring{DVec3(0.5f), Vec3(0.0f, 0.0f, 1.0f), 0.25f, 3.0f, 0},
               Ring{DVec3(2.0f), Vec3(0.0f, 1.0f, 0.0f), 0.0f, 1.0f, 2}};
    return s;
}

std::string decode_error(const std::vector<std::uint8_t>& bytes) {
    try {
        decode_scene(bytes);
    } catch (const SceneCodecError& e) {
        return e.what();
    }
    return "no error";
}

// The settings block's size, counted from the setting types (independently of wire::Sizer).
std::size_t wire_size(bool) {
    return 1;
}
std::size_t wire_size(int) {
    return 4;
}
std::size_t wire_size(float) {
    return 4;
}
std::size_t wire_size(std::uint64_t) {
    return 8;
}
const std::size_t kSettingsBytes = [] {
    std::size_t n = 0;
    for_each_setting([&](const auto& f) { n += wire_size(RenderSettings{}.*f.member); });
    return n;
}();
// Byte offset of the image count: magic 4, version 4, schema id 8, size 8, camera (64 +
// projection, frustum and sample offset 26, thin lens 10), background (12 + gradient 53), ambient
// 12, fog 26, ambient occlusion 24, shader mode 8, settings; then the image and texture counts
// (4 each), the clip group count and (the scenes here having no clip groups) the material count.
const std::size_t kImageCountOffset =
    4 + 4 + 8 + 8 + 100 + 12 + 53 + 12 + 26 + 24 + 8 + kSettingsBytes;
const std::size_t kClipGroupCountOffset = kImageCountOffset + 8;
const std::size_t kMaterialCountOffset = kClipGroupCountOffset + 4;

void put_u32(std::vector<std::uint8_t>& bytes, std::size_t offset, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes.at(offset + i) = static_cast<std::uint8_t>(v >> (8 * i));
}

// ---- round trip ----

TEST(SceneCodec, RoundTripIsBitExact) {
    const Scene s = make_rich_scene();
    const std::vector<std::uint8_t> bytes = encode_scene(s);
    ASSERT_GE(bytes.size(), 8u);
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "FRTS");
    EXPECT_EQ(bytes[4], kSceneCodecVersion);  // little-endian u32
    const Scene back = decode_scene(bytes);
    wire::expect_same_fields(s, back);
    EXPECT_EQ(encode_scene(back), bytes);
}

TEST(SceneCodec, RoundTripOfDefaultAndEmptyScenes) {
    const Scene s;
    wire::expect_same_fields(s, decode_scene(encode_scene(s)));
    Scene one;
    one.materials.resize(1);
    one.meshes.resize(1);  // an empty mesh is legal data
    wire::expect_same_fields(one, decode_scene(encode_scene(one)));
}

TEST(SceneCodec, HeaderCarriesTheSchemaOfTheFieldLists) {
    // The schema id follows the version; bytes with another id (a build whose field lists
    // differ) are refused with one line, whatever their version says.
    std::vector<std::uint8_t> bytes = encode_scene(make_rich_scene());
    std::uint64_t id = 0;
    for (int i = 0; i < 8; ++i) id |= std::uint64_t{bytes.at(8 + i)} << (8 * i);
    EXPECT_EQ(id, wire::schema_id<Scene>());
    bytes[8] ^= 1;
    const std::string error = decode_error(bytes);
    EXPECT_EQ(error.rfind("scene data: written with other field lists (schema ", 0), 0u) << error;
    EXPECT_NE(error.find("all ranks must run the same build"), std::string::npos) << error;
}

TEST(SceneCodec, SchemaNamesEveryFieldAndSettingInOrder) {
    // What the id hashes: each field's name and type, nested structs and list items included,
    // so adding, removing, retyping or reordering a field or a setting changes it.
    const std::string text = wire::schema_text<Scene>();
    std::size_t at = 0;
    for_each_setting([&](const auto& f) {
        const std::size_t found = text.find(std::string(f.key) + " ", at);
        ASSERT_NE(found, std::string::npos) << f.key << " is not in the schema after " << at;
        at = found;
    });
    for (const char* name :
         {"materials", "lights", "spheres", "meshes", "positions", "triangles"}) {
        EXPECT_NE(text.find(std::string(name) + " list"), std::string::npos) << name;
    }
    EXPECT_NE(wire::schema_id<Scene>(), wire::schema_id<Material>());
    EXPECT_NE(wire::schema_id<Sphere>(), wire::schema_id<Ring>());
}

TEST(SceneCodec, MinimumSizesFollowTheFieldLists) {
    // The bounds of the decoder's count checks: the fewest bytes an element can take.
    EXPECT_EQ(wire::shape<Material>().min_bytes,
              4u + 4 * 12 + 6 * 4 + 1 + 1 + 4 + 4 + 12);  // an empty name; emission last
    EXPECT_FALSE(wire::shape<Material>().fixed);
    EXPECT_EQ(wire::shape<Light>().min_bytes,
              1u + 2 * 24 + 5 * 12 + 3 * 4 + 1 + 1 + 4);  // ..., visible, two_sided, clip_group
    EXPECT_TRUE(wire::shape<Light>().fixed);
    EXPECT_EQ(wire::shape<Mesh>().min_bytes, 4u * 4 + 4 + 1);
    EXPECT_EQ(wire::shape<Ring>().min_bytes, 24u + 12 + 2 * 4 + 4);  // a double centre
    EXPECT_EQ(wire::shape<RenderSettings>().min_bytes, kSettingsBytes);
    const Scene empty;  // every list empty
    EXPECT_EQ(encode_scene(empty).size(), 16 + wire::shape<Scene>().min_bytes);
    EXPECT_EQ(wire::shape<Scene>().min_bytes, kClipGroupCountOffset - 16 + 10 * 4);
}

TEST(SceneCodec, ComparatorSeesASingleBit) {
    const Scene a = make_rich_scene();
    Scene b = a;
    b.meshes[1].colors[2].z = -b.meshes[1].colors[2].z;
    EXPECT_NE(wire::dump_fields(a), wire::dump_fields(b));
    b = a;
    b.lights[0].radius = testing::float_from_bits(0x7fc01235u);  // another NaN payload
    EXPECT_NE(wire::dump_fields(a), wire::dump_fields(b));
}

// ---- corrupt input ----

TEST(SceneCodec, EveryTruncationThrows) {
    const std::vector<std::uint8_t> bytes = encode_scene(make_rich_scene());
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        EXPECT_THROW(decode_scene(bytes.data(), n), SceneCodecError) << "prefix of " << n;
    }
    EXPECT_THROW(decode_scene(nullptr, 0), SceneCodecError);
}

TEST(SceneCodec, TruncationMessageNamesThePlace) {
    // Cut inside a variable-size element: the second mesh's material index, which comes just
    // before its normals flag and the four (empty) counts of cylinders, infinite cylinders,
    // rings and scalar volumes.
    Scene s = make_rich_scene();
    s.cylinders.clear();
    s.infinite_cylinders.clear();
    s.rings.clear();
    std::vector<std::uint8_t> bytes = encode_scene(s);
    const std::size_t cut = bytes.size() - 4 * 4 - 1 - 2;
    bytes.resize(cut);
    EXPECT_EQ(decode_error(bytes), "scene data: truncated: need 4 bytes, 2 left at byte " +
                                       std::to_string(cut - 2) + " of " + std::to_string(cut) +
                                       " (in meshes[1])");
    // A fixed-size list that cannot fit is caught at its count, which names the list.
    bytes = encode_scene(make_rich_scene());
    bytes.resize(bytes.size() - 4 - 2);  // the (empty) scalar volume count and 2 ring bytes
    EXPECT_NE(decode_error(bytes).find("remaining bytes can hold at byte"), std::string::npos);
    EXPECT_NE(decode_error(bytes).find("(in rings)"), std::string::npos);
}

TEST(SceneCodec, AbsurdCountThrowsWithoutAllocating) {
    std::vector<std::uint8_t> bytes = encode_scene(make_rich_scene());
    put_u32(bytes, kClipGroupCountOffset, 0xffffffffu);
    EXPECT_EQ(decode_error(bytes), "scene data: count 4294967295 is larger than the " +
                                       std::to_string(bytes.size() - kClipGroupCountOffset - 4) +
                                       " remaining bytes can hold at byte " +
                                       std::to_string(kClipGroupCountOffset) + " of " +
                                       std::to_string(bytes.size()) + " (in clip groups)");
}

TEST(SceneCodec, EveryCorruptWordThrowsOrDecodes) {
    // Overwriting any 4 bytes with a huge value hits counts, lengths, indices and floats alike:
    // each decode must throw SceneCodecError or succeed, never crash or allocate wildly.
    const std::vector<std::uint8_t> good = encode_scene(make_rich_scene());
    for (std::size_t off = 0; off + 4 <= good.size(); ++off) {
        for (std::uint32_t v : {0xffffffffu, 0x7fffffffu, 0x00010000u}) {
            std::vector<std::uint8_t> bytes = good;
            put_u32(bytes, off, v);
            try {
                decode_scene(bytes);
            } catch (const SceneCodecError&) {
            }
        }
    }
}

TEST(SceneCodec, BadMagicVersionAndTrailingBytes) {
    std::vector<std::uint8_t> bytes = encode_scene(make_rich_scene());
    std::vector<std::uint8_t> magic = bytes;
    magic[0] = 'X';
    EXPECT_EQ(decode_error(magic), "scene data: bad magic (not an encoded fastrt scene)");
    std::vector<std::uint8_t> version = bytes;
    put_u32(version, 4, 99);
    EXPECT_EQ(decode_error(version), "scene data: format version 99, this build reads version " +
                                         std::to_string(kSceneCodecVersion) +
                                         " (all ranks must run the same build)");
    bytes.push_back(0);
    EXPECT_EQ(decode_error(bytes), "scene data: 1 trailing bytes at byte " +
                                       std::to_string(bytes.size() - 1) + " of " +
                                       std::to_string(bytes.size()));
}

TEST(SceneCodec, OutOfRangeSettingsThrow) {
    Scene s = make_rich_scene();
    s.settings.corner_sample_factor = 0;
    EXPECT_NE(decode_error(encode_scene(s)).find("setting corner_sample_factor 0 is not [1, 16]"),
              std::string::npos);
    s = make_rich_scene();
    s.settings.aa_noise_sigmas = -1.0f;
    EXPECT_NE(decode_error(encode_scene(s)).find("setting aa_noise_sigmas"), std::string::npos);
    s = make_rich_scene();
    s.settings.aa_corner_weight = std::nanf("");
    EXPECT_NE(decode_error(encode_scene(s)).find("setting aa_corner_weight nan is not [0, 64]"),
              std::string::npos);
    s = make_rich_scene();
    s.settings.shadow_probes = 7;
    EXPECT_NE(decode_error(encode_scene(s)).find("setting shadow_probes 7 is not 4, 5 or 9"),
              std::string::npos);
    s = make_rich_scene();
    s.settings.max_depth = 65;
    EXPECT_NE(decode_error(encode_scene(s)).find("setting max_depth 65 is not [0, 64]"),
              std::string::npos);
}

TEST(SceneCodec, OutOfRangeIndicesThrow) {
    Scene s = make_rich_scene();
    s.spheres[1].material = 3;
    EXPECT_NE(decode_error(encode_scene(s)).find("material index 3 out of range (3 materials)"),
              std::string::npos);

    s = make_rich_scene();
    s.meshes[1].material = 7;
    EXPECT_NE(decode_error(encode_scene(s)).find("material index 7 out of range"),
              std::string::npos);

    s = make_rich_scene();
    s.meshes[0].triangles[1].y = 4;  // 4 positions
    EXPECT_NE(decode_error(encode_scene(s)).find("triangle index out of range (4 positions)"),
              std::string::npos);
    EXPECT_NE(decode_error(encode_scene(s)).find("(in meshes[0])"), std::string::npos);

    s = make_rich_scene();
    s.meshes[1].normals.resize(2);
    EXPECT_NE(decode_error(encode_scene(s)).find("2 normals for 3 positions"), std::string::npos);
}

TEST(SceneCodec, InvalidEnumAndBoolThrow) {
    const Scene s = make_rich_scene();
    std::vector<std::uint8_t> bytes = encode_scene(s);
    std::vector<std::uint8_t> flag = bytes;
    flag[kImageCountOffset - kSettingsBytes] = 2;  // adaptive_aa
    EXPECT_NE(decode_error(flag).find("invalid boolean byte 2"), std::string::npos);

    // The first light's type byte follows the light count, after the clip groups and materials.
    Scene no_materials = s;
    no_materials.clip_groups.clear();
    no_materials.materials.clear();
    no_materials.spheres.clear();
    no_materials.planes.clear();
    no_materials.meshes.clear();
    bytes = encode_scene(no_materials);
    bytes[kClipGroupCountOffset + 4 + 4 + 4] = 9;
    EXPECT_NE(decode_error(bytes).find("invalid light type 9"), std::string::npos);
}

// ---- fingerprint ----

TEST(SceneCodec, FingerprintIsStable) {
    const Scene s = make_rich_scene();
    const std::uint64_t a = render_fingerprint(s, s.settings, "build-1");
    EXPECT_EQ(a, render_fingerprint(s, s.settings, "build-1"));
    EXPECT_EQ(a, render_fingerprint(decode_scene(encode_scene(s)), s.settings, "build-1"));
}

TEST(SceneCodec, FingerprintChangesWithEverythingThatDecidesTheBits) {
    const Scene base = make_rich_scene();
    const RenderSettings bs = base.settings;
    std::set<std::uint64_t> seen;
    auto add = [&](const Scene& s, const RenderSettings& r, const char* build, const char* what) {
        EXPECT_TRUE(seen.insert(render_fingerprint(s, r, build)).second) << what;
    };
    add(base, bs, "b", "base");
    add(base, bs, "c", "build id");
    add(base, bs, "", "empty build id");

    for_each_setting([&](const auto& f) {
        RenderSettings r = bs;
        r.*f.member = nudged(f, r.*f.member);
        add(base, r, "b", f.key);
    });

    Scene s = base;
    s.width += 1;
    add(s, bs, "b", "width");
    s = base;
    s.height += 1;
    add(s, bs, "b", "height");
    s = base;
    s.materials[1].diffuse.g = std::nextafter(s.materials[1].diffuse.g, 1.0f);
    add(s, bs, "b", "material colour");
    s = base;
    s.settings.seed += 1;  // the scene's own settings block counts, even when overridden
    add(s, bs, "b", "scene settings block");
    s = base;
    s.meshes[0].normals.clear();
    add(s, bs, "b", "mesh normals");
}

// ---- hash_bytes ----

TEST(SceneCodec, HashBytesIsPinned) {
    // Checkpoints store these hashes, so the algorithm is part of the file format.
    EXPECT_EQ(hash_bytes("", 0), 0xb068ed15f3f3988aull) << std::hex << hash_bytes("", 0);
    EXPECT_EQ(hash_bytes("fastrt", 6), 0xa192136de4a16cf8ull)
        << std::hex << hash_bytes("fastrt", 6);
}

TEST(SceneCodec, HashBytesSeesEveryBitLengthAndSeed) {
    std::vector<std::uint8_t> data(100);
    for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 7);
    std::set<std::uint64_t> seen;
    for (std::size_t n = 0; n <= data.size(); ++n) {
        EXPECT_TRUE(seen.insert(hash_bytes(data.data(), n)).second) << "length " << n;
    }
    const std::uint64_t h = hash_bytes(data.data(), data.size());
    for (std::size_t bit = 0; bit < data.size() * 8; ++bit) {
        std::vector<std::uint8_t> flipped = data;
        flipped[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
        const std::uint64_t f = hash_bytes(flipped.data(), flipped.size());
        EXPECT_TRUE(seen.insert(f).second) << "bit " << bit;
        // Avalanche: about half of the 64 output bits change; far from 0 or 64.
        const int changed = __builtin_popcountll(f ^ h);
        EXPECT_GT(changed, 12) << "bit " << bit;
        EXPECT_LT(changed, 52) << "bit " << bit;
    }
    EXPECT_NE(hash_bytes(data.data(), data.size(), 1), h);
    // Trailing zeros change the hash (the length is hashed).
    const std::uint8_t zeros[9] = {};
    EXPECT_NE(hash_bytes(zeros, 8), hash_bytes(zeros, 9));
}

}  // namespace
}  // namespace fastrt
