#include "common/codec/scene_codec.h"

#include <cstring>
#include <limits>
#include <sstream>

#include "common/base/hash.h"

namespace fastrt {

// Tripwires: a field added to one of these structs must be added to the codec (and so to the
// fingerprint), or a resumed render could silently mix images made with different settings.
// The sizes are those of the x86-64 and AArch64 ABIs.
static_assert(sizeof(RenderSettings) == 48, "RenderSettings changed: update scene_codec.cpp");
static_assert(sizeof(Camera) == 68, "Camera changed: update scene_codec.cpp");
static_assert(sizeof(Light) == 100, "Light changed: update scene_codec.cpp");
static_assert(sizeof(Sphere) == 20, "Sphere changed: update scene_codec.cpp");
static_assert(sizeof(Plane) == 28, "Plane changed: update scene_codec.cpp");
static_assert(sizeof(Cylinder) == 32, "Cylinder changed: update scene_codec.cpp");
static_assert(sizeof(InfiniteCylinder) == 32, "InfiniteCylinder changed: update scene_codec.cpp");
static_assert(sizeof(Ring) == 36, "Ring changed: update scene_codec.cpp");
static_assert(sizeof(BackgroundGradient) == 48,
              "BackgroundGradient changed: update scene_codec.cpp");
static_assert(sizeof(Fog) == 28, "Fog changed: update scene_codec.cpp");
static_assert(sizeof(AmbientOcclusion) == 24, "AmbientOcclusion changed: update scene_codec.cpp");

namespace {

constexpr char kMagic[4] = {'F', 'R', 'T', 'S'};

// Smallest encoded size of each element, for the count checks in decode_scene.
constexpr std::size_t kVec3Bytes = 12;
constexpr std::size_t kMaterialMinBytes = 4 + 3 * kVec3Bytes + 4 * 4;
constexpr std::size_t kLightBytes = 1 + 7 * kVec3Bytes + 3 * 4;
constexpr std::size_t kCylinderBytes = 2 * kVec3Bytes + 4 + 4;
constexpr std::size_t kRingBytes = 2 * kVec3Bytes + 2 * 4 + 4;
constexpr std::size_t kSphereBytes = kVec3Bytes + 4 + 4;
constexpr std::size_t kPlaneBytes = 2 * kVec3Bytes + 4;
constexpr std::size_t kMeshMinBytes = 4 * 4 + 4;

// Settings travel as their field list says (render_settings.h): bools u8, ints i32, floats f32,
// the seed u64, each read back checked against the field's range.
void write_setting(ByteWriter& w, bool v) {
    w.boolean(v);
}
void write_setting(ByteWriter& w, int v) {
    w.i32(v);
}
void write_setting(ByteWriter& w, float v) {
    w.f32(v);
}
void write_setting(ByteWriter& w, std::uint64_t v) {
    w.u64(v);
}

void read_setting(ByteReader& r, bool& v) {
    v = r.boolean();
}
void read_setting(ByteReader& r, int& v) {
    v = r.i32();
}
void read_setting(ByteReader& r, float& v) {
    v = r.f32();
}
void read_setting(ByteReader& r, std::uint64_t& v) {
    v = r.u64();
}

void write_settings(ByteWriter& w, const RenderSettings& s) {
    for_each_setting([&](const auto& f) { write_setting(w, s.*f.member); });
}

RenderSettings read_settings(ByteReader& r) {
    RenderSettings s;
    for_each_setting([&](const auto& f) {
        auto& v = s.*f.member;
        read_setting(r, v);
        if (!f.accepts(static_cast<double>(v))) {
            std::ostringstream text;
            text << "setting " << f.key << " " << +v << " is not " << f.range_text();
            r.fail(text.str());
        }
    });
    return s;
}

std::uint32_t read_material_index(ByteReader& r, std::size_t material_count) {
    const std::uint32_t m = r.u32();
    if (m >= material_count) {
        r.fail("material index " + std::to_string(m) + " out of range (" +
               std::to_string(material_count) + " materials)");
    }
    return m;
}

template <typename Enum>
Enum read_enum(ByteReader& r, Enum last, const char* what) {
    const std::uint8_t v = r.u8();
    if (v > static_cast<std::uint8_t>(last))
        r.fail(std::string("invalid ") + what + " " + std::to_string(v));
    return static_cast<Enum>(v);
}

}  // namespace

// ---- ByteWriter ----

void ByteWriter::u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void ByteWriter::u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void ByteWriter::f32(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);  // the IEEE bits, never a printed decimal
    u32(bits);
}

void ByteWriter::vec3(Vec3 v) {
    f32(v.x);
    f32(v.y);
    f32(v.z);
}

void ByteWriter::uvec3(UVec3 v) {
    u32(v.x);
    u32(v.y);
    u32(v.z);
}

void ByteWriter::string(std::string_view s) {
    count(s.size(), "string length");
    raw(s.data(), s.size());
}

void ByteWriter::count(std::size_t n, const char* what) {
    if (n > std::numeric_limits<std::uint32_t>::max()) {
        throw SceneCodecError(std::string("scene codec: ") + what + " " + std::to_string(n) +
                              " does not fit the format's 32-bit count");
    }
    u32(static_cast<std::uint32_t>(n));
}

void ByteWriter::raw(const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + size);
}

// ---- ByteReader ----

void ByteReader::fail(const std::string& what) const {
    std::string msg = "scene data: " + what + " at byte " + std::to_string(offset_) + " of " +
                      std::to_string(size_);
    if (!context_.empty()) msg += " (in " + context_ + ")";
    throw SceneCodecError(msg);
}

const std::uint8_t* ByteReader::take(std::size_t n) {
    if (n > remaining()) {
        fail("truncated: need " + std::to_string(n) + " bytes, " + std::to_string(remaining()) +
             " left");
    }
    const std::uint8_t* p = data_ + offset_;
    offset_ += n;
    return p;
}

std::uint8_t ByteReader::u8() {
    return *take(1);
}

std::uint32_t ByteReader::u32() {
    const std::uint8_t* p = take(4);
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
    return v;
}

std::uint64_t ByteReader::u64() {
    const std::uint8_t* p = take(8);
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
    return v;
}

float ByteReader::f32() {
    const std::uint32_t bits = u32();
    float v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

Vec3 ByteReader::vec3() {
    const float x = f32();
    const float y = f32();
    const float z = f32();
    return Vec3(x, y, z);
}

UVec3 ByteReader::uvec3() {
    const std::uint32_t x = u32();
    const std::uint32_t y = u32();
    const std::uint32_t z = u32();
    return UVec3(x, y, z);
}

bool ByteReader::boolean() {
    const std::uint8_t b = u8();
    if (b > 1) {
        --offset_;
        fail("invalid boolean byte " + std::to_string(b));
    }
    return b == 1;
}

std::string ByteReader::string() {
    const std::size_t n = count(1);
    const std::uint8_t* p = take(n);
    return std::string(reinterpret_cast<const char*>(p), n);
}

std::size_t ByteReader::count(std::size_t min_element_bytes) {
    const std::size_t n = u32();
    const std::size_t left = remaining();
    if (n > left / min_element_bytes) {
        offset_ -= 4;  // report the place of the count itself
        fail("count " + std::to_string(n) + " is larger than the " + std::to_string(left) +
             " remaining bytes can hold");
    }
    return n;
}

const std::uint8_t* ByteReader::raw(std::size_t n) {
    return take(n);
}

// ---- the scene ----

std::vector<std::uint8_t> encode_scene(const Scene& scene) {
    ByteWriter w;
    w.raw(kMagic, sizeof kMagic);
    w.u32(kSceneCodecVersion);

    w.i32(scene.width);
    w.i32(scene.height);
    w.vec3(scene.camera.position);
    w.vec3(scene.camera.look_at);
    w.vec3(scene.camera.up);
    w.f32(scene.camera.fov_deg);
    w.u8(static_cast<std::uint8_t>(scene.camera.projection));
    w.boolean(scene.camera.use_frustum);
    w.f32(scene.camera.frustum_left);
    w.f32(scene.camera.frustum_right);
    w.f32(scene.camera.frustum_bottom);
    w.f32(scene.camera.frustum_top);
    w.f32(scene.camera.sample_offset_x);
    w.f32(scene.camera.sample_offset_y);
    w.vec3(scene.background);
    const BackgroundGradient& bg = scene.background_gradient;
    w.u8(static_cast<std::uint8_t>(bg.mode));
    w.vec3(bg.up);
    w.f32(bg.top_value);
    w.f32(bg.bottom_value);
    w.vec3(bg.top_color);
    w.vec3(bg.bottom_color);
    w.vec3(scene.ambient);
    w.u8(static_cast<std::uint8_t>(scene.fog.mode));
    w.boolean(scene.fog.planar);
    w.f32(scene.fog.start);
    w.f32(scene.fog.end);
    w.f32(scene.fog.density);
    w.vec3(scene.fog.color);
    w.i32(scene.ambient_occlusion.samples);
    w.vec3(scene.ambient_occlusion.color);
    w.f32(scene.ambient_occlusion.rescale_direct);
    w.f32(scene.ambient_occlusion.max_distance);
    write_settings(w, scene.settings);

    w.count(scene.materials.size(), "material count");
    for (const Material& m : scene.materials) {
        w.string(m.name);
        w.vec3(m.diffuse);
        w.vec3(m.ambient);
        w.vec3(m.specular);
        w.f32(m.shininess);
        w.f32(m.reflect);
        w.f32(m.transmit);
        w.f32(m.ior);
    }

    w.count(scene.lights.size(), "light count");
    for (const Light& l : scene.lights) {
        w.u8(static_cast<std::uint8_t>(l.type));
        w.vec3(l.color);
        w.vec3(l.position);
        w.vec3(l.direction);
        w.vec3(l.corner);
        w.vec3(l.edge_u);
        w.vec3(l.edge_v);
        w.f32(l.radius);
        w.vec3(l.attenuation);
        w.f32(l.spot_falloff_start_deg);
        w.f32(l.spot_falloff_end_deg);
    }

    w.count(scene.spheres.size(), "sphere count");
    for (const Sphere& s : scene.spheres) {
        w.vec3(s.center);
        w.f32(s.radius);
        w.u32(s.material);
    }

    w.count(scene.planes.size(), "plane count");
    for (const Plane& p : scene.planes) {
        w.vec3(p.point);
        w.vec3(p.normal);
        w.u32(p.material);
    }

    w.count(scene.meshes.size(), "mesh count");
    for (const Mesh& m : scene.meshes) {
        w.count(m.positions.size(), "mesh position count");
        for (const Vec3& v : m.positions) w.vec3(v);
        w.count(m.triangles.size(), "mesh triangle count");
        for (const UVec3& t : m.triangles) w.uvec3(t);
        w.count(m.normals.size(), "mesh normal count");
        for (const Vec3& n : m.normals) w.vec3(n);
        w.count(m.colors.size(), "mesh colour count");
        for (const Vec3& c : m.colors) w.vec3(c);
        w.u32(m.material);
    }

    w.count(scene.cylinders.size(), "cylinder count");
    for (const Cylinder& c : scene.cylinders) {
        w.vec3(c.base);
        w.vec3(c.axis);
        w.f32(c.radius);
        w.u32(c.material);
    }
    w.count(scene.infinite_cylinders.size(), "infinite cylinder count");
    for (const InfiniteCylinder& c : scene.infinite_cylinders) {
        w.vec3(c.point);
        w.vec3(c.axis);
        w.f32(c.radius);
        w.u32(c.material);
    }
    w.count(scene.rings.size(), "ring count");
    for (const Ring& g : scene.rings) {
        w.vec3(g.center);
        w.vec3(g.normal);
        w.f32(g.inner);
        w.f32(g.outer);
        w.u32(g.material);
    }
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

    Scene scene;
    r.set_context("image, camera and settings");
    scene.width = r.i32();
    scene.height = r.i32();
    if (scene.width <= 0 || scene.height <= 0) {
        r.fail("invalid image size " + std::to_string(scene.width) + "x" +
               std::to_string(scene.height));
    }
    scene.camera.position = r.vec3();
    scene.camera.look_at = r.vec3();
    scene.camera.up = r.vec3();
    scene.camera.fov_deg = r.f32();
    scene.camera.projection = read_enum(r, Projection::Orthographic, "projection");
    scene.camera.use_frustum = r.boolean();
    scene.camera.frustum_left = r.f32();
    scene.camera.frustum_right = r.f32();
    scene.camera.frustum_bottom = r.f32();
    scene.camera.frustum_top = r.f32();
    scene.camera.sample_offset_x = r.f32();
    scene.camera.sample_offset_y = r.f32();
    scene.background = r.vec3();
    BackgroundGradient& bg = scene.background_gradient;
    bg.mode = read_enum(r, BackgroundMode::SkyOrthoPlane, "background mode");
    bg.up = r.vec3();
    bg.top_value = r.f32();
    bg.bottom_value = r.f32();
    bg.top_color = r.vec3();
    bg.bottom_color = r.vec3();
    scene.ambient = r.vec3();
    scene.fog.mode = read_enum(r, FogMode::Exp2, "fog mode");
    scene.fog.planar = r.boolean();
    scene.fog.start = r.f32();
    scene.fog.end = r.f32();
    scene.fog.density = r.f32();
    scene.fog.color = r.vec3();
    scene.ambient_occlusion.samples = r.i32();
    if (scene.ambient_occlusion.samples < 0) r.fail("negative ambient occlusion sample count");
    scene.ambient_occlusion.color = r.vec3();
    scene.ambient_occlusion.rescale_direct = r.f32();
    scene.ambient_occlusion.max_distance = r.f32();
    scene.settings = read_settings(r);

    r.set_context("materials");
    scene.materials.resize(r.count(kMaterialMinBytes));
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        r.set_context("materials[" + std::to_string(i) + "]");
        Material& m = scene.materials[i];
        m.name = r.string();
        m.diffuse = r.vec3();
        m.ambient = r.vec3();
        m.specular = r.vec3();
        m.shininess = r.f32();
        m.reflect = r.f32();
        m.transmit = r.f32();
        m.ior = r.f32();
    }
    const std::size_t material_count = scene.materials.size();

    r.set_context("lights");
    scene.lights.resize(r.count(kLightBytes));
    for (Light& l : scene.lights) {
        const std::uint8_t type = r.u8();
        if (type > static_cast<std::uint8_t>(LightType::Sphere)) {
            r.fail("invalid light type " + std::to_string(type));
        }
        l.type = static_cast<LightType>(type);
        l.color = r.vec3();
        l.position = r.vec3();
        l.direction = r.vec3();
        l.corner = r.vec3();
        l.edge_u = r.vec3();
        l.edge_v = r.vec3();
        l.radius = r.f32();
        l.attenuation = r.vec3();
        l.spot_falloff_start_deg = r.f32();
        l.spot_falloff_end_deg = r.f32();
    }

    r.set_context("spheres");
    scene.spheres.resize(r.count(kSphereBytes));
    for (Sphere& s : scene.spheres) {
        s.center = r.vec3();
        s.radius = r.f32();
        s.material = read_material_index(r, material_count);
    }

    r.set_context("planes");
    scene.planes.resize(r.count(kPlaneBytes));
    for (Plane& p : scene.planes) {
        p.point = r.vec3();
        p.normal = r.vec3();
        p.material = read_material_index(r, material_count);
    }

    r.set_context("meshes");
    scene.meshes.resize(r.count(kMeshMinBytes));
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        r.set_context("meshes[" + std::to_string(i) + "]");
        Mesh& m = scene.meshes[i];
        m.positions.resize(r.count(kVec3Bytes));
        for (Vec3& v : m.positions) v = r.vec3();
        m.triangles.resize(r.count(kVec3Bytes));
        for (UVec3& t : m.triangles) {
            t = r.uvec3();
            if (t.x >= m.positions.size() || t.y >= m.positions.size() ||
                t.z >= m.positions.size()) {
                r.fail("triangle index out of range (" + std::to_string(m.positions.size()) +
                       " positions)");
            }
        }
        const std::size_t normal_count = r.count(kVec3Bytes);
        if (normal_count != 0 && normal_count != m.positions.size()) {
            r.fail(std::to_string(normal_count) + " normals for " +
                   std::to_string(m.positions.size()) + " positions");
        }
        m.normals.resize(normal_count);
        for (Vec3& n : m.normals) n = r.vec3();
        const std::size_t color_count = r.count(kVec3Bytes);
        if (color_count != 0 && color_count != m.positions.size()) {
            r.fail(std::to_string(color_count) + " colours for " +
                   std::to_string(m.positions.size()) + " positions");
        }
        m.colors.resize(color_count);
        for (Vec3& c : m.colors) c = r.vec3();
        m.material = read_material_index(r, material_count);
    }

    r.set_context("cylinders");
    scene.cylinders.resize(r.count(kCylinderBytes));
    for (Cylinder& c : scene.cylinders) {
        c.base = r.vec3();
        c.axis = r.vec3();
        c.radius = r.f32();
        c.material = read_material_index(r, material_count);
    }
    r.set_context("infinite cylinders");
    scene.infinite_cylinders.resize(r.count(kCylinderBytes));
    for (InfiniteCylinder& c : scene.infinite_cylinders) {
        c.point = r.vec3();
        c.axis = r.vec3();
        c.radius = r.f32();
        c.material = read_material_index(r, material_count);
    }
    r.set_context("rings");
    scene.rings.resize(r.count(kRingBytes));
    for (Ring& g : scene.rings) {
        g.center = r.vec3();
        g.normal = r.vec3();
        g.inner = r.f32();
        g.outer = r.f32();
        g.material = read_material_index(r, material_count);
    }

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
    write_settings(w, effective_settings);
    w.i32(scene.width);
    w.i32(scene.height);
    w.string(build_id);
    return hash_bytes(w.bytes().data(), w.size(), scene_hash);
}

}  // namespace fastrt
