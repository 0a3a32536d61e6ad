// The Scene side of Tachyon's reader, the seam Tachyon's own rt_* API is: it takes values the
// grammar has already read and checked, and knows no text. Textures become interned Materials,
// triangles are batched into Meshes, CAMERA's keywords become fastrt's Camera.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "common/scene/scene.h"

namespace fastrt::tachyon {

// Whether all three components are exactly zero: a direction the builder cannot take.
bool is_zero(Vec3 v);

// A Tachyon texture as written (before it becomes a Material).
struct Texture {
    float ambient = 0.1f;  // Tachyon's default texture: white, Ka 0.1, Kd 0.9
    float diffuse = 0.9f;
    float specular = 0.0f;
    float opacity = 1.0f;
    float phong = 0.0f;
    float phong_size = 100.0f;
    bool metal = false;
    float outline = 0.0f;  // OUTLINE o OUTLINE_WIDTH w
    float outline_width = 0.0f;
    bool raster3d = false;  // TRANSMODE R3D
    Vec3 color{1.0f, 1.0f, 1.0f};
    std::uint32_t map = kNoTexture;  // TEXFUNC 10: its scene.textures entry, whose colour is C
};

// A CAMERA block's keywords; the defaults are Tachyon's.
// PERSPECTIVE_DOF's two spellings, which two Tachyons read with different lenses.
//   FocalDist: VMD's exporter and Tachyon since 0.99.x: a disc of radius focal / (2 aperture),
//     aperture an f-number (below 0.01 taken as 0.01), focused `focal` along each ray.
//   FocalLength: Tachyon 0.99's parser (and tachyon-nox 0.99b6): a lens the shape of the image
//     window, `aperture` times its size, focused on the image plane at distance 1 (its camera
//     setup resets the focal length to 1 after reading it).
enum class DofSpelling { None, FocalDist, FocalLength };

struct CameraKeywords {
    Projection projection = Projection::Perspective;
    DofSpelling dof = DofSpelling::None;
    float focal = 1.0f;     // FocalDist: > 0
    float aperture = 0.0f;  // >= 0
    DVec3 center{0.0, 0.0, 0.0};
    Vec3 view{0.0f, 0.0f, 1.0f};
    Vec3 up{0.0f, 1.0f, 0.0f};
    float zoom = 1.0f;                            // > 0
    float aspect = 1.0f;                          // > 0
    std::optional<std::array<float, 4>> frustum;  // left < right, bottom < top
};

// Why CAMERA's keywords make no camera.
enum class CameraFault { None, ViewZero, UpZero, UpParallelToView, CenterTooLarge };
const char* camera_fault_message(CameraFault fault);

struct SpotKeywords {
    Vec3 direction{0.0f, -1.0f, 0.0f};  // non-zero
    float falloff_start_deg = 0.0f;     // <= falloff_end_deg, both in [0, 180]
    float falloff_end_deg = 0.0f;
};

// LIGHT or SPOTLIGHT: a point light, or a sphere light when the radius is > 0.
struct LightKeywords {
    DVec3 center{0.0, 0.0, 0.0};
    float radius = 0.0f;
    std::optional<SpotKeywords> spot;
    Vec3 attenuation = Light{}.attenuation;  // constant, linear, quadratic
    Vec3 colour{1.0f, 1.0f, 1.0f};
};

// One VERTEXARRAY's vertices. They are copied into a mesh the first time one of its TRIMESH or
// TRISTRIP blocks lands there, so that later blocks of the array index the same copy.
class VertexArray {
  public:
    // Normals that are zero or not finite are replaced by the geometric normal of a triangle
    // that uses the vertex.
    VertexArray(std::vector<DVec3> positions, std::vector<Vec3> normals);

    std::size_t size() const { return positions_.size(); }
    bool has_colours() const { return has_colours_; }
    // New colours for the blocks that follow (one per vertex, each >= 0).
    void set_colours(std::vector<Vec3> colours);

  private:
    friend class SceneBuilder;
    std::vector<DVec3> positions_;
    std::vector<Vec3> normals_;
    std::vector<Vec3> colours_;
    bool has_colours_ = false;
    std::unordered_map<std::size_t, std::uint32_t> first_vertex_in_mesh_;
};

class SceneBuilder {
  public:
    // Resets `scene` to Tachyon's defaults, with Tachyon's default texture as material 0.
    explicit SceneBuilder(Scene& scene);

    // The fields no builder call covers (resolution, background, fog, render settings).
    Scene& scene() { return scene_; }

    // The Material of a texture, one per distinct value and clip group; `name` names a new one
    // (empty: a generated "tachyonN"). A vertex-coloured texture's colour is the vertices'.
    std::uint32_t material(const Texture& texture, bool vertex_coloured, std::string_view name);
    // The scene.textures index of a texture map, one per distinct value (VMD writes the same
    // TEXFUNC 10 block on every primitive of a representation).
    std::uint32_t texture_map(const TextureMap& map);

    // Tachyon's rt_clip_fv and rt_clip_off: the objects (the materials) made after
    // begin_clip_group are clipped by its planes (each normal non-zero), until end_clip_group.
    void begin_clip_group(std::vector<ClipPlane> planes);
    void end_clip_group() { clip_group_ = kNoClipGroup; }
    // The clip group of the materials made now.
    std::uint32_t clip_group() const { return clip_group_; }

    // Geometry; directions need not be unit but must be non-zero, radii > 0.
    void sphere(DVec3 center, float radius, std::uint32_t material);
    void plane(DVec3 point, Vec3 normal, std::uint32_t material);
    void ring(DVec3 center, Vec3 normal, float inner, float outer, std::uint32_t material);
    void cylinder(DVec3 point, Vec3 axis, float radius, std::uint32_t material);
    // From `base` to `apex` (different points).
    void fcylinder(DVec3 base, DVec3 apex, float radius, std::uint32_t material);
    // As Tachyon's rt_polycylinder: a sphere at every point, an open cylinder between each two.
    void polycylinder(const std::vector<DVec3>& points, float radius, std::uint32_t material);
    // An axis-aligned box between two corners, as 12 flat triangles wound outwards.
    void box(DVec3 corner_a, DVec3 corner_b, std::uint32_t material);
    // TRI (no normals or colours), STRI (normals) or VCSTRI (normals and colours).
    void triangle(std::uint32_t material, const DVec3 (&positions)[3], const Vec3* normals,
                  const Vec3* colours);
    // TRIMESH (3 indices a triangle) or TRISTRIP (Tachyon's winding: v0 v1 v2, v2 v1 v3, v2 v3
    // v4, ...); indices are < vertices.size().
    void vertex_array_triangles(VertexArray& vertices, std::uint32_t material,
                                const std::vector<std::uint32_t>& indices, bool strip);
    // After END_VERTEXARRAY: normals that no triangle fixed point along +z.
    void finish_vertex_array(const VertexArray& vertices);

    void light(const LightKeywords& light);
    // `direction` is the way the light travels.
    void directional_light(Vec3 direction, Vec3 colour);

    // The camera as Tachyon's camera_init computes its window; on a fault the scene's camera
    // is left as it was.
    CameraFault camera(const CameraKeywords& keywords);

    // The mesh that collects the triangles of this material and kind.
    std::size_t mesh_index(std::uint32_t material, bool normals, bool colours);

    // Room in scene.spheres for as many spheres as a text of `bytes` can hold (it grows past
    // that only for POLYCYLINDER points): a VMD file is mostly spheres, and an array that
    // doubles, or blocks copied into one array, touch twice its pages. Only the pages filled
    // become resident; huge pages are asked for (huge_pages.h).
    void reserve_for_text(std::size_t bytes);

  private:
    // A Material by value (names are not part of the key).
    struct MaterialKey {
        std::array<std::uint32_t, 22> bits{};
        bool operator==(const MaterialKey& o) const { return bits == o.bits; }
    };
    struct MaterialKeyHash {
        std::size_t operator()(const MaterialKey& k) const;
    };
    static MaterialKey key_of(const Material& m);

    void add_indexed_triangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c);

    Scene& scene_;
    std::unordered_map<MaterialKey, std::uint32_t, MaterialKeyHash> materials_;
    std::unordered_map<std::uint64_t, std::size_t> meshes_;
    std::unordered_map<std::string, std::uint32_t> texture_maps_;  // by their bytes
    std::uint32_t clip_group_ = kNoClipGroup;                      // of the materials made now
};

}  // namespace fastrt::tachyon
