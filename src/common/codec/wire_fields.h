// One field list per struct that crosses the wire (the scene) or the disk (the checkpoint). The
// encoder, the checked decoder, the minimum sizes behind its count checks and the tests'
// bit-exact comparator all walk these lists, so a new field is a member, an entry here, and the
// code that uses it. The order of the entries is the order of the bytes: changing it changes
// the format (bump kSceneCodecVersion or kCheckpointVersion).
//
// A list is `visit_fields(s, v)` for `s` a T or a const T: one call v(parts...), in order, of
//   field(name, x)              bool u8, int i32, uint32 u32, uint64 u64, float (IEEE bits) u32,
//                               double (IEEE bits) u64, Vec3 and UVec3 3 x 32 bits, DVec3
//                               3 x 64 bits, std::string u32 length and bytes,
//                               or a struct with its own list, inline
//   enumeration(name, x, last)  a u8 that the reader accepts up to `last`; `name` is the noun
//                               of its message ("invalid light type 9")
//   material(x)                 a u32 index that the reader checks against scene.materials
//   setting(x, field)           a RenderSettings member, as for_each_setting describes it
//   list(name, items, count_name[, check])
//                               a u32 count, then the items; a list of structs is also what
//                               decoder errors name ("in lights", "in meshes[2]" where the items
//                               vary in size); `check` holds what the reader checks of the
//                               count and of each item
//   require(error)              the reader fails with error() unless it is empty, once the
//                               parts before it have been read
//   pixels(pixels, refined)     a tile's u64 pixel count, its RGB floats, its mask bytes
// Parts refer to the members; nothing is read or written until the visitor takes them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "common/base/input_limits.h"
#include "common/scene/render_settings.h"
#include "common/scene/scene.h"
#include "common/tile/tile.h"

namespace fastrt::wire {

// The return type of a field list: enables visit_fields(s, v) where `s` is a T or a const T.
template <class Self, class T>
using FieldsOf = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, T>>;

// ---- the parts of a list (T is const when the list is walked to write) ----

template <class T>
struct Field {
    const char* name;
    T& value;
};
template <class T>
Field<T> field(const char* name, T& value) {
    return {name, value};
}

template <class Enum>
struct EnumField {
    const char* name;
    Enum& value;
    std::remove_const_t<Enum> last;
};
template <class Enum>
EnumField<Enum> enumeration(const char* name, Enum& value, std::remove_const_t<Enum> last) {
    return {name, value, last};
}

template <class Index>
struct MaterialField {
    Index& value;
};
template <class Index>
MaterialField<Index> material(Index& value) {
    return {value};
}

template <class T>
struct SettingPart {
    T& value;
    const SettingField<std::remove_const_t<T>>& field;
};
template <class T>
SettingPart<T> setting(T& value, const SettingField<std::remove_const_t<T>>& f) {
    return {value, f};
}

// Any count the bytes can hold, any item.
struct AnyItems {
    std::string count_error(std::size_t) const { return {}; }
    template <class T>
    bool accepts(const T&) const {
        return true;
    }
    std::string item_error() const { return {}; }
};

template <class Items, class Check>
struct ListField {
    const char* name;
    Items& items;  // a std::vector
    const char* count_name;
    Check check;
};
template <class Items, class Check = AnyItems>
ListField<Items, Check> list(const char* name, Items& items, const char* count_name,
                             Check check = Check()) {
    return {name, items, count_name, check};
}

template <class Error>
struct Requirement {
    Error error;  // () -> std::string, empty when the fields read so far are valid
};
template <class Error>
Requirement<Error> require(Error error) {
    return {error};
}

template <class Pixels, class Mask>
struct PixelsField {
    Pixels& pixels;
    Mask& refined;
};
template <class Pixels, class Mask>
PixelsField<Pixels, Mask> pixels(Pixels& pixels, Mask& refined) {
    return {pixels, refined};
}

// ---- checks the reader applies to a list ----

// Either no items or one per mesh position (normals, colours).
struct OnePerPosition : AnyItems {
    const std::vector<DVec3>& positions;
    const char* what;

    OnePerPosition(const std::vector<DVec3>& p, const char* w) : positions(p), what(w) {}
    std::string count_error(std::size_t n) const {
        if (n == 0 || n == positions.size()) return {};
        return std::to_string(n) + " " + what + " for " + std::to_string(positions.size()) +
               " positions";
    }
};

// Triangles whose corners are indices into the mesh's positions.
struct IndexesPositions : AnyItems {
    const std::vector<DVec3>& positions;

    explicit IndexesPositions(const std::vector<DVec3>& p) : positions(p) {}
    bool accepts(const UVec3& t) const {
        return t.x < positions.size() && t.y < positions.size() && t.z < positions.size();
    }
    std::string item_error() const {
        return "triangle index out of range (" + std::to_string(positions.size()) + " positions)";
    }
};

// An image's bytes: three per texel of the sides read before them.
struct ThreeBytesPerTexel : AnyItems {
    const TextureImage& image;

    explicit ThreeBytesPerTexel(const TextureImage& i) : image(i) {}
    std::string count_error(std::size_t n) const {
        const std::uint64_t texels =
            std::uint64_t(image.width) * std::uint64_t(image.height) * std::uint64_t(image.depth);
        if (n == 3 * texels) return {};
        return std::to_string(n) + " image bytes for " + std::to_string(texels) + " texels";
    }
};

// Textures whose image is one of the scene's.
struct IndexesImages : AnyItems {
    const std::vector<TextureImage>& images;

    explicit IndexesImages(const std::vector<TextureImage>& i) : images(i) {}
    bool accepts(const TextureMap& t) const {
        return !texture_has_image(t.kind) || t.image < images.size();
    }
    std::string item_error() const {
        return "texture image index out of range (" + std::to_string(images.size()) + " images)";
    }
};

// A scalar volume's bytes: none, or one per voxel of the sides read before them.
struct OneBytePerVoxel : AnyItems {
    const ScalarVolume& volume;

    explicit OneBytePerVoxel(const ScalarVolume& v) : volume(v) {}
    std::string count_error(std::size_t n) const {
        const std::uint64_t voxels =
            std::uint64_t(volume.dim_x) * std::uint64_t(volume.dim_y) * std::uint64_t(volume.dim_z);
        if (n == 0 || n == voxels) return {};
        return std::to_string(n) + " volume bytes for " + std::to_string(voxels) + " voxels";
    }
};

// ---- the scene ----

template <class Self, class Visit>
FieldsOf<Self, Camera> visit_fields(Self& c, Visit&& v) {
    v(field("position", c.position), field("look_at", c.look_at), field("up", c.up),
      field("fov_deg", c.fov_deg), enumeration("projection", c.projection, Projection::Fisheye),
      field("use_frustum", c.use_frustum), field("frustum_left", c.frustum_left),
      field("frustum_right", c.frustum_right), field("frustum_bottom", c.frustum_bottom),
      field("frustum_top", c.frustum_top), field("sample_offset_x", c.sample_offset_x),
      field("sample_offset_y", c.sample_offset_y), field("lens_radius", c.lens_radius),
      field("focal_distance", c.focal_distance),
      enumeration("lens shape", c.lens_shape, LensShape::Window),
      enumeration("focus surface", c.focus_surface, FocusSurface::Plane));
}

template <class Self, class Visit>
FieldsOf<Self, BackgroundGradient> visit_fields(Self& g, Visit&& v) {
    v(enumeration("background mode", g.mode, BackgroundMode::SkyOrthoPlane), field("up", g.up),
      field("top_value", g.top_value), field("bottom_value", g.bottom_value),
      field("top_color", g.top_color), field("bottom_color", g.bottom_color));
}

template <class Self, class Visit>
FieldsOf<Self, Fog> visit_fields(Self& f, Visit&& v) {
    v(enumeration("fog mode", f.mode, FogMode::Exp2), field("planar", f.planar),
      field("start", f.start), field("end", f.end), field("density", f.density),
      field("color", f.color));
}

template <class Self, class Visit>
FieldsOf<Self, AmbientOcclusion> visit_fields(Self& ao, Visit&& v) {
    v(field("samples", ao.samples), require([&] {
          return std::string(ao.samples < 0 ? "negative ambient occlusion sample count" : "");
      }),
      field("color", ao.color), field("rescale_direct", ao.rescale_direct),
      field("max_distance", ao.max_distance));
}

template <class Self, class Visit>
FieldsOf<Self, ShaderMode> visit_fields(Self& m, Visit&& v) {
    v(field("shadow_filter", m.shadow_filter),
      enumeration("shading quality", m.quality, ShadingQuality::Lowest),
      enumeration("transparency model", m.transparency, TransparencyModel::Orig),
      field("raster3d", m.raster3d), field("max_transparent_surfaces", m.max_transparent_surfaces),
      require([&] {
          return std::string(
              m.max_transparent_surfaces < 0 ? "negative maximum of transparent surfaces" : "");
      }));
}

// The settings' own list is for_each_setting (render_settings.h), with the ranges the reader
// checks.
template <class Self, class Visit>
FieldsOf<Self, RenderSettings> visit_fields(Self& s, Visit&& v) {
    for_each_setting([&](const auto& f) { v(setting(s.*f.member, f)); });
}

template <class Self, class Visit>
FieldsOf<Self, ClipPlane> visit_fields(Self& p, Visit&& v) {
    v(field("normal", p.normal), field("distance", p.distance));
}

template <class Self, class Visit>
FieldsOf<Self, ClipGroup> visit_fields(Self& g, Visit&& v) {
    v(list("planes", g.planes, "clip plane count"));
}

template <class Self, class Visit>
FieldsOf<Self, Material> visit_fields(Self& m, Visit&& v) {
    v(field("name", m.name), field("diffuse", m.diffuse), field("ambient", m.ambient),
      field("specular", m.specular), field("light_tints_highlight", m.light_tints_highlight),
      field("shininess", m.shininess), field("reflect", m.reflect), field("transmit", m.transmit),
      field("ior", m.ior), field("flat_color", m.flat_color), field("outline", m.outline),
      field("outline_width", m.outline_width), field("raster3d", m.raster3d),
      field("texture", m.texture), field("clip_group", m.clip_group),
      field("emission", m.emission));
}

// The sides are checked before the bytes are read (at most kMaxTextureTexels texels), the
// byte count against them.
template <class Self, class Visit>
FieldsOf<Self, TextureImage> visit_fields(Self& i, Visit&& v) {
    v(field("name", i.name), field("width", i.width), field("height", i.height),
      field("depth", i.depth), require([&] {
          const bool ok = i.width >= 1 && i.height >= 1 && i.depth >= 1 && i.width <= 65536 &&
                          i.height <= 65536 && i.depth <= 65536 &&
                          std::int64_t{i.width} * i.height * i.depth <= kMaxTextureTexels;
          if (ok) return std::string();
          return "invalid image size " + std::to_string(i.width) + "x" + std::to_string(i.height) +
                 "x" + std::to_string(i.depth);
      }),
      list("rgb", i.rgb, "image byte count", ThreeBytesPerTexel(i)));
}

template <class Self, class Visit>
FieldsOf<Self, TextureMap> visit_fields(Self& t, Visit&& v) {
    v(enumeration("texture kind", t.kind, kLastTextureKind), field("image", t.image),
      field("center", t.center), field("offset", t.offset), field("scale", t.scale),
      field("u_axis", t.u_axis), field("v_axis", t.v_axis), field("w_axis", t.w_axis),
      field("color", t.color));
}

// Every material's texture is kNoTexture or an index into scene.textures, and its clip group
// (and every light's) kNoClipGroup or an index into scene.clip_groups.
inline std::string material_index_error(const Scene& s) {
    for (const Light& l : s.lights) {
        if (l.clip_group != kNoClipGroup && l.clip_group >= s.clip_groups.size()) {
            return "light clip group index " + std::to_string(l.clip_group) + " out of range (" +
                   std::to_string(s.clip_groups.size()) + " clip groups)";
        }
    }
    for (const Material& m : s.materials) {
        if (m.texture != kNoTexture && m.texture >= s.textures.size()) {
            return "material texture index " + std::to_string(m.texture) + " out of range (" +
                   std::to_string(s.textures.size()) + " textures)";
        }
        if (m.clip_group != kNoClipGroup && m.clip_group >= s.clip_groups.size()) {
            return "clip group index " + std::to_string(m.clip_group) + " out of range (" +
                   std::to_string(s.clip_groups.size()) + " clip groups)";
        }
    }
    return {};
}

template <class Self, class Visit>
FieldsOf<Self, Light> visit_fields(Self& l, Visit&& v) {
    v(enumeration("light type", l.type, LightType::Sphere), field("color", l.color),
      field("position", l.position), field("direction", l.direction), field("corner", l.corner),
      field("edge_u", l.edge_u), field("edge_v", l.edge_v), field("radius", l.radius),
      field("attenuation", l.attenuation),
      field("spot_falloff_start_deg", l.spot_falloff_start_deg),
      field("spot_falloff_end_deg", l.spot_falloff_end_deg), field("visible", l.visible),
      field("two_sided", l.two_sided), field("clip_group", l.clip_group));
}

template <class Self, class Visit>
FieldsOf<Self, Sphere> visit_fields(Self& s, Visit&& v) {
    v(field("center", s.center), field("radius", s.radius), material(s.material));
}

template <class Self, class Visit>
FieldsOf<Self, Plane> visit_fields(Self& p, Visit&& v) {
    v(field("point", p.point), field("normal", p.normal), material(p.material));
}

template <class Self, class Visit>
FieldsOf<Self, Mesh> visit_fields(Self& m, Visit&& v) {
    v(list("positions", m.positions, "mesh position count"),
      list("triangles", m.triangles, "mesh triangle count", IndexesPositions(m.positions)),
      list("normals", m.normals, "mesh normal count", OnePerPosition(m.positions, "normals")),
      list("colors", m.colors, "mesh colour count", OnePerPosition(m.positions, "colours")),
      material(m.material), field("normals_follow_winding", m.normals_follow_winding));
}

template <class Self, class Visit>
FieldsOf<Self, Cylinder> visit_fields(Self& c, Visit&& v) {
    v(field("base", c.base), field("axis", c.axis), field("radius", c.radius),
      material(c.material));
}

template <class Self, class Visit>
FieldsOf<Self, InfiniteCylinder> visit_fields(Self& c, Visit&& v) {
    v(field("point", c.point), field("axis", c.axis), field("radius", c.radius),
      material(c.material));
}

template <class Self, class Visit>
FieldsOf<Self, Ring> visit_fields(Self& g, Visit&& v) {
    v(field("center", g.center), field("normal", g.normal), field("inner", g.inner),
      field("outer", g.outer), material(g.material));
}

// The sides are checked before the bytes are read (at most kMaxScalarVolumeVoxels voxels).
template <class Self, class Visit>
FieldsOf<Self, ScalarVolume> visit_fields(Self& s, Visit&& v) {
    v(field("min", s.min), field("max", s.max), field("dim_x", s.dim_x), field("dim_y", s.dim_y),
      field("dim_z", s.dim_z), require([&] {
          const bool ok = s.dim_x >= 1 && s.dim_y >= 1 && s.dim_z >= 1 &&
                          std::int64_t{s.dim_x} * s.dim_y <= kMaxScalarVolumeVoxels &&
                          std::int64_t{s.dim_x} * s.dim_y * s.dim_z <= kMaxScalarVolumeVoxels;
          if (ok) return std::string();
          return "invalid scalar volume size " + std::to_string(s.dim_x) + "x" +
                 std::to_string(s.dim_y) + "x" + std::to_string(s.dim_z);
      }),
      field("density", s.density), field("color", s.color),
      list("values", s.values, "volume byte count", OneBytePerVoxel(s)));
}

// After the magic and the codec version. Materials come before everything that indexes them,
// clip groups before the materials.
template <class Self, class Visit>
FieldsOf<Self, Scene> visit_fields(Self& s, Visit&& v) {
    v(field("width", s.width), field("height", s.height), require([&] {
          if (s.width > 0 && s.height > 0) return std::string();
          return "invalid image size " + std::to_string(s.width) + "x" + std::to_string(s.height);
      }),
      field("camera", s.camera), field("background", s.background),
      field("background_gradient", s.background_gradient), field("ambient", s.ambient),
      field("fog", s.fog), field("ambient_occlusion", s.ambient_occlusion),
      field("shader_mode", s.shader_mode), field("settings", s.settings),
      list("images", s.images, "image count"),
      list("textures", s.textures, "texture count", IndexesImages(s.images)),
      list("clip groups", s.clip_groups, "clip group count"),
      list("materials", s.materials, "material count"),
      require([&] { return material_index_error(s); }), list("lights", s.lights, "light count"),
      list("spheres", s.spheres, "sphere count"), list("planes", s.planes, "plane count"),
      list("meshes", s.meshes, "mesh count"), list("cylinders", s.cylinders, "cylinder count"),
      list("infinite cylinders", s.infinite_cylinders, "infinite cylinder count"),
      list("rings", s.rings, "ring count"),
      list("scalar volumes", s.scalar_volumes, "scalar volume count"));
}

// ---- the checkpoint ----

// The checkpoint header after its magic and version, before its checksum.
struct CheckpointHeader {
    std::uint64_t fingerprint = 0;  // render_fingerprint
    int width = 0;
    int height = 0;
    std::string build_id;
};

template <class Self, class Visit>
FieldsOf<Self, CheckpointHeader> visit_fields(Self& h, Visit&& v) {
    v(field("fingerprint", h.fingerprint), field("width", h.width), field("height", h.height),
      field("build_id", h.build_id));
}

template <class Self, class Visit>
FieldsOf<Self, Tile> visit_fields(Self& t, Visit&& v) {
    v(field("x0", t.x0), field("y0", t.y0), field("width", t.width), field("height", t.height));
}

template <class Self, class Visit>
FieldsOf<Self, RayStats> visit_fields(Self& s, Visit&& v) {
    v(field("camera", s.camera), field("corner", s.corner), field("refinement", s.refinement),
      field("shadow", s.shadow), field("secondary", s.secondary),
      field("ambient_occlusion", s.ambient_occlusion), field("shading_points", s.shading_points),
      field("refined_pixels", s.refined_pixels));
}

// A checkpoint record after its magic, before its checksum.
template <class Self, class Visit>
FieldsOf<Self, TileResult> visit_fields(Self& r, Visit&& v) {
    v(field("tile", r.tile), field("stats", r.stats), pixels(r.pixels, r.refined));
}

}  // namespace fastrt::wire
