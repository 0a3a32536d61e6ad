#include "common/scene/tachyon/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <string>
#include <utility>

#include "common/base/huge_pages.h"

namespace fastrt::tachyon {

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 normalized(Vec3 v) {
    const glm::dvec3 d(v);
    return Vec3(d / glm::length(d));
}

Vec3 geometric_normal(DVec3 a, DVec3 b, DVec3 c) {
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    if (!(len > 0.0) || !std::isfinite(len)) return Vec3(0.0f, 0.0f, 1.0f);
    return Vec3(n / len);
}

// A vertex normal as fastrt wants it: unit length, or zero when the file's is unusable (the
// caller then uses the triangle's geometric normal).
Vec3 clean_normal(Vec3 n) {
    const double len = glm::length(glm::dvec3(n));
    if (!(len > 0.0) || !std::isfinite(len)) return Vec3(0.0f);
    return Vec3(glm::dvec3(n) / len);
}

}  // namespace

bool is_zero(Vec3 v) {
    return v.x == 0.0f && v.y == 0.0f && v.z == 0.0f;
}

const char* camera_fault_message(CameraFault fault) {
    switch (fault) {
        case CameraFault::None:
            break;
        case CameraFault::ViewZero:
            return "CAMERA VIEWDIR must be non-zero";
        case CameraFault::UpZero:
            return "CAMERA UPDIR must be non-zero";
        case CameraFault::UpParallelToView:
            return "CAMERA UPDIR must not be parallel to VIEWDIR";
        case CameraFault::CenterTooLarge:
            return "CAMERA CENTER is too large for single precision to look along VIEWDIR";
    }
    return "";
}

VertexArray::VertexArray(std::vector<DVec3> positions, std::vector<Vec3> normals)
    : positions_(std::move(positions)), normals_(std::move(normals)) {
    for (Vec3& n : normals_) n = clean_normal(n);
}

void VertexArray::set_colours(std::vector<Vec3> colours) {
    colours_ = std::move(colours);
    has_colours_ = true;
    first_vertex_in_mesh_.clear();  // the copies made so far have the old colours
}

std::size_t SceneBuilder::MaterialKeyHash::operator()(const MaterialKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t b : k.bits) {
        h ^= b;
        h *= 1099511628211ull;
    }
    return static_cast<std::size_t>(h);
}

SceneBuilder::MaterialKey SceneBuilder::key_of(const Material& m) {
    const float r3d = m.raster3d ? 1.0f : 0.0f;
    const float f[19] = {
        m.diffuse.x,    m.diffuse.y,    m.diffuse.z,    m.ambient.x,  m.ambient.y,
        m.ambient.z,    m.specular.x,   m.specular.y,   m.specular.z, m.shininess,
        m.reflect,      m.transmit,     m.ior,          m.outline,    m.outline_width,
        m.flat_color.x, m.flat_color.y, m.flat_color.z, r3d};
    MaterialKey k;
    static_assert(sizeof f + 3 * sizeof(std::uint32_t) == sizeof k.bits, "every field has a slot");
    std::memcpy(k.bits.data(), f, sizeof f);
    k.bits[19] = m.texture;
    k.bits[20] = m.clip_group;
    k.bits[21] = m.light_tints_highlight ? 1u : 0u;  // METAL and PLASTIC of white look alike
    return k;
}

SceneBuilder::SceneBuilder(Scene& scene) : scene_(scene) {
    scene_.ambient = Vec3(1.0f);  // Tachyon has no ambient light colour: Ka alone scales it
    scene_.background = Vec3(0.0f);
    scene_.materials.clear();
    scene_.textures.clear();
    scene_.images.clear();
    scene_.clip_groups.clear();
    scene_.shader_mode.transparency = TransparencyModel::Orig;  // Tachyon's default
    // Tachyon's lights cast hard shadows whatever their RAD, so that is a .dat file's default
    // look; --soft-shadows gives its sphere lights fastrt's penumbra instead.
    scene_.settings.hard_shadows = true;
    scene_.settings.aa_samples = 1;  // ANTIALIASING 0 unless the camera says otherwise
    scene_.settings.adaptive_aa = false;
    material(Texture{}, false, "default");
}

std::uint32_t SceneBuilder::material(const Texture& t, bool vertex_coloured,
                                     std::string_view name) {
    // A texture map or the vertices supply the colour (Tachyon's texture function replaces
    // COLOR); the material keeps the coefficients.
    const Vec3 base = vertex_coloured || t.map != kNoTexture ? Vec3(1.0f) : t.color;
    Material m;
    m.diffuse = t.diffuse * base;
    m.ambient = t.ambient * base;
    m.reflect = t.specular;
    m.transmit = 1.0f - std::clamp(t.opacity, 0.0f, 1.0f);  // the grammar warns below 0
    m.ior = 1.0f;
    m.specular = t.phong * (t.metal ? base : Vec3(1.0f));
    m.light_tints_highlight = !t.metal;  // measured: tachyon-nox's METAL ignores the light's colour
    m.shininess = t.phong > 0.0f ? t.phong_size : 50.0f;
    m.flat_color = base;
    m.outline = t.outline;
    m.outline_width = t.outline_width;
    m.raster3d = t.raster3d;
    m.texture = t.map;
    m.clip_group = clip_group_;
    // One hash a texture: VMD writes a texture inline on every atom, nearly all alike.
    const auto index = static_cast<std::uint32_t>(scene_.materials.size());
    const auto [it, added] = materials_.try_emplace(key_of(m), index);
    if (!added) return it->second;
    m.name = name.empty() ? "tachyon" + std::to_string(index) : std::string(name);
    scene_.materials.push_back(std::move(m));
    return index;
}

std::uint32_t SceneBuilder::texture_map(const TextureMap& map) {
    // Every member is 32 bits wide or the one-byte kind: the bytes of the members, no padding.
    std::string key(1, static_cast<char>(map.kind));
    auto add = [&key](const auto& x) { key.append(reinterpret_cast<const char*>(&x), sizeof x); };
    add(map.image);
    add(map.center);
    add(map.offset);
    add(map.scale);
    add(map.u_axis);
    add(map.v_axis);
    add(map.w_axis);
    add(map.color);
    const auto index = static_cast<std::uint32_t>(scene_.textures.size());
    const auto [it, added] = texture_maps_.emplace(std::move(key), index);
    if (added) scene_.textures.push_back(map);
    return it->second;
}

void SceneBuilder::begin_clip_group(std::vector<ClipPlane> planes) {
    if (planes.empty()) {  // every plane was degenerate (--lenient): nothing is clipped
        clip_group_ = kNoClipGroup;
        return;
    }
    clip_group_ = static_cast<std::uint32_t>(scene_.clip_groups.size());
    scene_.clip_groups.push_back(ClipGroup{std::move(planes)});
}

void SceneBuilder::sphere(DVec3 center, float radius, std::uint32_t material) {
    scene_.spheres.push_back({center, radius, material});
}

void SceneBuilder::reserve_for_text(std::size_t bytes) {
    // The shortest sphere: "SPHERE CENTER 0 0 0 RAD 1 T" and a separator after each token.
    constexpr std::size_t kMinSphereBytes = 28;
    const std::size_t most = bytes / kMinSphereBytes + 1;
    if (most <= scene_.spheres.capacity()) return;
    try {
        scene_.spheres.reserve(most);
    } catch (const std::exception&) {
        return;  // no such address space here: the array grows as it fills
    }
    advise_huge_pages(scene_.spheres.data(), most * sizeof(Sphere));
}

void SceneBuilder::plane(DVec3 point, Vec3 normal, std::uint32_t material) {
    scene_.planes.push_back({point, normalized(normal), material});
}

void SceneBuilder::ring(DVec3 center, Vec3 normal, float inner, float outer,
                        std::uint32_t material) {
    scene_.rings.push_back({center, normalized(normal), inner, outer, material});
}

void SceneBuilder::cylinder(DVec3 point, Vec3 axis, float radius, std::uint32_t material) {
    scene_.infinite_cylinders.push_back({point, normalized(axis), radius, material});
}

void SceneBuilder::fcylinder(DVec3 base, DVec3 apex, float radius, std::uint32_t material) {
    scene_.cylinders.push_back({base, Vec3(apex - base), radius, material});
}

void SceneBuilder::polycylinder(const std::vector<DVec3>& points, float radius,
                                std::uint32_t material) {
    for (std::size_t i = 0; i < points.size(); ++i) {
        sphere(points[i], std::abs(radius), material);
        if (radius > 0.0f && i > 0 && !(points[i] == points[i - 1])) {
            fcylinder(points[i - 1], points[i], radius, material);
        }
    }
}

std::size_t SceneBuilder::mesh_index(std::uint32_t material, bool normals, bool colours) {
    const std::uint64_t key =
        (std::uint64_t{material} << 2) | (normals ? 2u : 0u) | (colours ? 1u : 0u);
    const auto it = meshes_.find(key);
    if (it != meshes_.end()) return it->second;
    Mesh m;
    m.material = material;
    m.normals_follow_winding = true;  // Tachyon's smooth-triangle rule (scene.h)
    scene_.meshes.push_back(std::move(m));
    const std::size_t index = scene_.meshes.size() - 1;
    meshes_.emplace(key, index);
    return index;
}

void SceneBuilder::box(DVec3 corner_a, DVec3 corner_b, std::uint32_t material) {
    const DVec3 lo = glm::min(corner_a, corner_b);
    const DVec3 hi = glm::max(corner_a, corner_b);
    Mesh& mesh = scene_.meshes[mesh_index(material, false, false)];
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    // Corner i has x from bit 0, y from bit 1, z from bit 2.
    for (int i = 0; i < 8; ++i) {
        mesh.positions.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    }
    static constexpr std::uint32_t kFaces[6][4] = {
        {0, 4, 6, 2}, {1, 3, 7, 5},  // -x, +x
        {0, 1, 5, 4}, {2, 6, 7, 3},  // -y, +y
        {0, 2, 3, 1}, {4, 5, 7, 6},  // -z, +z
    };
    for (const auto& f : kFaces) {
        mesh.triangles.emplace_back(base + f[0], base + f[1], base + f[2]);
        mesh.triangles.emplace_back(base + f[0], base + f[2], base + f[3]);
    }
}

void SceneBuilder::triangle(std::uint32_t material, const DVec3 (&positions)[3],
                            const Vec3* normals, const Vec3* colours) {
    Mesh& mesh = scene_.meshes[mesh_index(material, normals != nullptr, colours != nullptr)];
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    const Vec3 g =
        normals ? geometric_normal(positions[0], positions[1], positions[2]) : Vec3(0.0f);
    for (int i = 0; i < 3; ++i) {
        mesh.positions.push_back(positions[i]);
        if (normals) {
            const Vec3 clean = clean_normal(normals[i]);
            mesh.normals.push_back(is_zero(clean) ? g : clean);
        }
        if (colours) mesh.colors.push_back(colours[i]);
    }
    mesh.triangles.emplace_back(base, base + 1, base + 2);
}

void SceneBuilder::add_indexed_triangle(Mesh& mesh, std::uint32_t a, std::uint32_t b,
                                        std::uint32_t c) {
    const Vec3 g = geometric_normal(mesh.positions[a], mesh.positions[b], mesh.positions[c]);
    for (std::uint32_t k : {a, b, c}) {
        if (is_zero(mesh.normals[k])) mesh.normals[k] = g;
    }
    mesh.triangles.emplace_back(a, b, c);
}

void SceneBuilder::vertex_array_triangles(VertexArray& vertices, std::uint32_t material,
                                          const std::vector<std::uint32_t>& indices, bool strip) {
    const std::size_t mi = mesh_index(material, true, vertices.has_colours_);
    Mesh& mesh = scene_.meshes[mi];
    const auto [it, first_use] = vertices.first_vertex_in_mesh_.emplace(
        mi, static_cast<std::uint32_t>(mesh.positions.size()));
    if (first_use) {
        mesh.positions.insert(mesh.positions.end(), vertices.positions_.begin(),
                              vertices.positions_.end());
        mesh.normals.insert(mesh.normals.end(), vertices.normals_.begin(), vertices.normals_.end());
        if (vertices.has_colours_) {
            mesh.colors.insert(mesh.colors.end(), vertices.colours_.begin(),
                               vertices.colours_.end());
        }
    }
    const std::uint32_t base = it->second;
    if (!strip) {
        for (std::size_t f = 0; f + 2 < indices.size(); f += 3) {
            add_indexed_triangle(mesh, base + indices[f], base + indices[f + 1],
                                 base + indices[f + 2]);
        }
        return;
    }
    for (std::size_t k = 2; k < indices.size(); ++k) {
        const std::uint32_t v = base + indices[k];
        if (k % 2 == 0) {
            add_indexed_triangle(mesh, base + indices[k - 2], base + indices[k - 1], v);
        } else {
            add_indexed_triangle(mesh, base + indices[k - 1], base + indices[k - 2], v);
        }
    }
}

void SceneBuilder::finish_vertex_array(const VertexArray& vertices) {
    for (const auto& [mi, base] : vertices.first_vertex_in_mesh_) {
        Mesh& mesh = scene_.meshes[mi];
        for (std::size_t k = base; k < base + vertices.size(); ++k) {
            if (is_zero(mesh.normals[k])) mesh.normals[k] = Vec3(0.0f, 0.0f, 1.0f);
        }
    }
}

void SceneBuilder::light(const LightKeywords& keywords) {
    Light light;
    light.position = keywords.center;
    light.radius = keywords.radius;
    light.type = keywords.radius > 0.0f ? LightType::Sphere : LightType::Point;
    // Tachyon's lights are objects of the scene too: tachyon-nox draws them (docs/tachyon.md).
    light.visible = light.type == LightType::Sphere;
    // Its ball is clipped as the group's objects are (measured in tachyon-nox).
    if (light.visible) light.clip_group = clip_group_;
    if (keywords.spot) {
        light.direction = normalized(keywords.spot->direction);
        light.spot_falloff_start_deg = keywords.spot->falloff_start_deg;
        light.spot_falloff_end_deg = keywords.spot->falloff_end_deg;
    }
    light.attenuation = keywords.attenuation;
    light.color = keywords.colour;
    scene_.lights.push_back(light);
}

void SceneBuilder::directional_light(Vec3 direction, Vec3 colour) {
    Light light;
    light.type = LightType::Directional;
    light.direction = normalized(direction);
    light.color = colour;
    scene_.lights.push_back(light);
}

// Tachyon's camera_init: a window (w/h)/ASPECTRATIO/ZOOM wide and 1/ZOOM high, centred, at
// distance 1 in front of the eye (perspective) or in world units around the eye
// (orthographic), unless FRUSTUM gives it.
CameraFault SceneBuilder::camera(const CameraKeywords& k) {
    if (is_zero(k.view)) return CameraFault::ViewZero;
    if (is_zero(k.up)) return CameraFault::UpZero;
    const glm::dvec3 v = glm::normalize(glm::dvec3(k.view));
    const glm::dvec3 u = glm::normalize(glm::dvec3(k.up));
    if (glm::length(glm::cross(u, v)) < 1e-6) return CameraFault::UpParallelToView;
    const DVec3 look_at = k.center + v;
    if (look_at == k.center) return CameraFault::CenterTooLarge;
    std::array<float, 4> frustum{};
    if (k.frustum) {
        frustum = *k.frustum;
    } else {
        const double px = (double(scene_.width) / scene_.height) / k.aspect / k.zoom;
        const double py = 1.0 / k.zoom;
        frustum = {float(-0.5 * px), float(0.5 * px), float(-0.5 * py), float(0.5 * py)};
    }
    Camera& cam = scene_.camera;
    cam.projection = k.projection;
    cam.position = k.center;
    cam.look_at = look_at;
    cam.up = k.up;
    cam.use_frustum = true;
    cam.frustum_left = frustum[0];
    cam.frustum_right = frustum[1];
    cam.frustum_bottom = frustum[2];
    cam.frustum_top = frustum[3];
    // A fisheye's window is already angles.
    const double fov =
        k.projection == Projection::Fisheye
            ? (double(frustum[3]) - frustum[2]) * 180.0 / kPi
            : (std::atan(double(frustum[3])) - std::atan(double(frustum[2]))) * 180.0 / kPi;
    cam.fov_deg = static_cast<float>(std::clamp(fov, 0.001, 179.0));
    // Tachyon's pixels sit half a pixel right of and above fastrt's, as measured against
    // tachyon-nox on its examples (docs/tachyon.md).
    cam.sample_offset_x = 0.5f;
    cam.sample_offset_y = -0.5f;
    if (k.dof == DofSpelling::FocalDist) {
        cam.focal_distance = k.focal;
        cam.lens_radius =
            static_cast<float>(0.5 * double(k.focal) / std::max(0.01, double(k.aperture)));
        cam.lens_shape = LensShape::Disc;
        cam.focus_surface = FocusSurface::Sphere;
    } else if (k.dof == DofSpelling::FocalLength) {
        cam.focal_distance = 1.0f;
        cam.lens_radius =
            static_cast<float>(0.5 * double(k.aperture) * (double(frustum[3]) - frustum[2]));
        cam.lens_shape = LensShape::Window;
        cam.focus_surface = FocusSurface::Plane;
    }
    return CameraFault::None;
}

}  // namespace fastrt::tachyon
