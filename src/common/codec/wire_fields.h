// One field list per struct that crosses the wire (the scene) or the disk (the checkpoint). The
// encoder, the checked decoder, the minimum sizes behind its count checks and the tests'
// bit-exact comparator all walk these lists, so a new field is a member, a row here, and the
// code that uses it. The order of the rows is the order of the bytes: changing it changes the
// format (bump kSceneCodecVersion or kCheckpointVersion).
//
// A list is `visit_fields(s, v)` for `s` a T or a const T; it calls, on the visitor `v`:
//   v.field(name, x)              bool u8, int i32, uint32 u32, uint64 u64, float (IEEE bits)
//                                 u32, Vec3 and UVec3 3 x 32 bits, std::string u32 length and
//                                 bytes, or a struct with its own list, inline
//   v.enumeration(name, x, last)  a u8 that the reader accepts up to `last`
//   v.material(x)                 a u32 index that the reader checks against scene.materials
//   v.setting(x, field)           a RenderSettings member, as for_each_setting describes it
//   v.list(name, items, count_name[, check])
//                                 a u32 count, then the items; a list of structs is also the
//                                 part of the message that decoder errors name ("in lights",
//                                 "in meshes[2]" where the items vary in size); `check` holds
//                                 what the reader checks of the count and of each item
//   v.require(ok, message)        the reader fails with message() unless `ok`, once the fields
//                                 before have been read
//   v.pixels(pixels, refined)     a tile's u64 pixel count, its RGB floats, its mask bytes
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "common/scene/render_settings.h"
#include "common/scene/scene.h"
#include "common/tile/tile.h"

namespace fastrt {

// The return type of a field list: enables visit_fields(s, v) where `s` is a T or a const T.
template <class Self, class T>
using FieldsOf = std::enable_if_t<std::is_same_v<std::remove_const_t<Self>, T>>;

// ---- checks the reader applies to a list ----

// Any count the bytes can hold, any item.
struct AnyItems {
    std::string count_error(std::size_t) const { return {}; }
    template <class T>
    bool accepts(const T&) const {
        return true;
    }
    std::string item_error() const { return {}; }
};

// Either no items or one per mesh position (normals, colours).
struct OnePerPosition : AnyItems {
    const std::vector<Vec3>& positions;
    const char* what;

    OnePerPosition(const std::vector<Vec3>& p, const char* w) : positions(p), what(w) {}
    std::string count_error(std::size_t n) const {
        if (n == 0 || n == positions.size()) return {};
        return std::to_string(n) + " " + what + " for " + std::to_string(positions.size()) +
               " positions";
    }
};

// Triangles whose corners are indices into the mesh's positions.
struct IndexesPositions : AnyItems {
    const std::vector<Vec3>& positions;

    explicit IndexesPositions(const std::vector<Vec3>& p) : positions(p) {}
    bool accepts(const UVec3& t) const {
        return t.x < positions.size() && t.y < positions.size() && t.z < positions.size();
    }
    std::string item_error() const {
        return "triangle index out of range (" + std::to_string(positions.size()) + " positions)";
    }
};

// ---- the scene ----

template <class Self, class Visit>
FieldsOf<Self, Camera> visit_fields(Self& c, Visit&& v) {
    v.field("position", c.position);
    v.field("look_at", c.look_at);
    v.field("up", c.up);
    v.field("fov_deg", c.fov_deg);
    v.enumeration("projection", c.projection, Projection::Orthographic);
    v.field("use_frustum", c.use_frustum);
    v.field("frustum_left", c.frustum_left);
    v.field("frustum_right", c.frustum_right);
    v.field("frustum_bottom", c.frustum_bottom);
    v.field("frustum_top", c.frustum_top);
    v.field("sample_offset_x", c.sample_offset_x);
    v.field("sample_offset_y", c.sample_offset_y);
}

template <class Self, class Visit>
FieldsOf<Self, BackgroundGradient> visit_fields(Self& g, Visit&& v) {
    v.enumeration("background mode", g.mode, BackgroundMode::SkyOrthoPlane);
    v.field("up", g.up);
    v.field("top_value", g.top_value);
    v.field("bottom_value", g.bottom_value);
    v.field("top_color", g.top_color);
    v.field("bottom_color", g.bottom_color);
}

template <class Self, class Visit>
FieldsOf<Self, Fog> visit_fields(Self& f, Visit&& v) {
    v.enumeration("fog mode", f.mode, FogMode::Exp2);
    v.field("planar", f.planar);
    v.field("start", f.start);
    v.field("end", f.end);
    v.field("density", f.density);
    v.field("color", f.color);
}

template <class Self, class Visit>
FieldsOf<Self, AmbientOcclusion> visit_fields(Self& ao, Visit&& v) {
    v.field("samples", ao.samples);
    v.require(ao.samples >= 0,
              [] { return std::string("negative ambient occlusion sample count"); });
    v.field("color", ao.color);
    v.field("rescale_direct", ao.rescale_direct);
    v.field("max_distance", ao.max_distance);
}

// The settings' own list is for_each_setting (render_settings.h), with the ranges the reader
// checks.
template <class Self, class Visit>
FieldsOf<Self, RenderSettings> visit_fields(Self& s, Visit&& v) {
    for_each_setting([&](const auto& f) { v.setting(s.*f.member, f); });
}

template <class Self, class Visit>
FieldsOf<Self, Material> visit_fields(Self& m, Visit&& v) {
    v.field("name", m.name);
    v.field("diffuse", m.diffuse);
    v.field("ambient", m.ambient);
    v.field("specular", m.specular);
    v.field("shininess", m.shininess);
    v.field("reflect", m.reflect);
    v.field("transmit", m.transmit);
    v.field("ior", m.ior);
}

template <class Self, class Visit>
FieldsOf<Self, Light> visit_fields(Self& l, Visit&& v) {
    v.enumeration("light type", l.type, LightType::Sphere);
    v.field("color", l.color);
    v.field("position", l.position);
    v.field("direction", l.direction);
    v.field("corner", l.corner);
    v.field("edge_u", l.edge_u);
    v.field("edge_v", l.edge_v);
    v.field("radius", l.radius);
    v.field("attenuation", l.attenuation);
    v.field("spot_falloff_start_deg", l.spot_falloff_start_deg);
    v.field("spot_falloff_end_deg", l.spot_falloff_end_deg);
}

template <class Self, class Visit>
FieldsOf<Self, Sphere> visit_fields(Self& s, Visit&& v) {
    v.field("center", s.center);
    v.field("radius", s.radius);
    v.material(s.material);
}

template <class Self, class Visit>
FieldsOf<Self, Plane> visit_fields(Self& p, Visit&& v) {
    v.field("point", p.point);
    v.field("normal", p.normal);
    v.material(p.material);
}

template <class Self, class Visit>
FieldsOf<Self, Mesh> visit_fields(Self& m, Visit&& v) {
    v.list("positions", m.positions, "mesh position count");
    v.list("triangles", m.triangles, "mesh triangle count", IndexesPositions(m.positions));
    v.list("normals", m.normals, "mesh normal count", OnePerPosition(m.positions, "normals"));
    v.list("colors", m.colors, "mesh colour count", OnePerPosition(m.positions, "colours"));
    v.material(m.material);
}

template <class Self, class Visit>
FieldsOf<Self, Cylinder> visit_fields(Self& c, Visit&& v) {
    v.field("base", c.base);
    v.field("axis", c.axis);
    v.field("radius", c.radius);
    v.material(c.material);
}

template <class Self, class Visit>
FieldsOf<Self, InfiniteCylinder> visit_fields(Self& c, Visit&& v) {
    v.field("point", c.point);
    v.field("axis", c.axis);
    v.field("radius", c.radius);
    v.material(c.material);
}

template <class Self, class Visit>
FieldsOf<Self, Ring> visit_fields(Self& g, Visit&& v) {
    v.field("center", g.center);
    v.field("normal", g.normal);
    v.field("inner", g.inner);
    v.field("outer", g.outer);
    v.material(g.material);
}

// After the magic and the codec version. Materials come before everything that indexes them.
template <class Self, class Visit>
FieldsOf<Self, Scene> visit_fields(Self& s, Visit&& v) {
    v.field("width", s.width);
    v.field("height", s.height);
    v.require(s.width > 0 && s.height > 0, [&] {
        return "invalid image size " + std::to_string(s.width) + "x" + std::to_string(s.height);
    });
    v.field("camera", s.camera);
    v.field("background", s.background);
    v.field("background_gradient", s.background_gradient);
    v.field("ambient", s.ambient);
    v.field("fog", s.fog);
    v.field("ambient_occlusion", s.ambient_occlusion);
    v.field("settings", s.settings);
    v.list("materials", s.materials, "material count");
    v.list("lights", s.lights, "light count");
    v.list("spheres", s.spheres, "sphere count");
    v.list("planes", s.planes, "plane count");
    v.list("meshes", s.meshes, "mesh count");
    v.list("cylinders", s.cylinders, "cylinder count");
    v.list("infinite cylinders", s.infinite_cylinders, "infinite cylinder count");
    v.list("rings", s.rings, "ring count");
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
    v.field("fingerprint", h.fingerprint);
    v.field("width", h.width);
    v.field("height", h.height);
    v.field("build_id", h.build_id);
}

template <class Self, class Visit>
FieldsOf<Self, Tile> visit_fields(Self& t, Visit&& v) {
    v.field("x0", t.x0);
    v.field("y0", t.y0);
    v.field("width", t.width);
    v.field("height", t.height);
}

template <class Self, class Visit>
FieldsOf<Self, RayStats> visit_fields(Self& s, Visit&& v) {
    v.field("camera", s.camera);
    v.field("corner", s.corner);
    v.field("refinement", s.refinement);
    v.field("shadow", s.shadow);
    v.field("secondary", s.secondary);
    v.field("ambient_occlusion", s.ambient_occlusion);
    v.field("shading_points", s.shading_points);
    v.field("refined_pixels", s.refined_pixels);
}

// A checkpoint record after its magic, before its checksum.
template <class Self, class Visit>
FieldsOf<Self, TileResult> visit_fields(Self& r, Visit&& v) {
    v.field("tile", r.tile);
    v.field("stats", r.stats);
    v.pixels(r.pixels, r.refined);
}

}  // namespace fastrt
