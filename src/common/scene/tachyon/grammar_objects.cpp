// The geometry blocks: SPHERE, PLANE, RING, CYLINDER, FCYLINDER, POLYCYLINDER, BOX, TRI, STRI,
// VCSTRI and VERTEXARRAY. A degenerate object is an error, or with --lenient a warning and no
// object; its texture is read (and its Material made) either way.
#include <algorithm>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "common/scene/coordinate_limits.h"
#include "common/scene/radiometric_limits.h"
#include "common/scene/tachyon/grammar.h"

namespace fastrt::tachyon {

namespace {

// Tachyon squares a sphere's radius, so a negative RAD draws the sphere of its magnitude (and
// RAD 0 draws nothing, as a JSON sphere of radius 0). Said once, since it is likely a slip.
float sphere_radius(TokenCursor& in, std::size_t at, const char* object, float radius) {
    if (radius >= 0.0f) return radius;
    in.warn_once(at, "negative RAD",
                 std::string(object) + " RAD " + format_float(radius) +
                     " is negative: its magnitude is used, as Tachyon does");
    return -radius;
}

// Tachyon's cylinders of RAD <= 0 and of zero length are never hit: such a file renders without
// them there, so here they are skipped (with one warning) rather than refused.
bool visible_cylinder(TokenCursor& in, std::size_t at, const char* object, float radius,
                      Vec3 axis) {
    if (radius > 0.0f && !is_zero(axis)) return true;
    in.warn_once(at, std::string(object) + " invisible",
                 std::string(object) + (radius > 0.0f ? " of zero length" : " with RAD <= 0") +
                     ": not drawn, as in Tachyon");
    return false;
}

// A radius or ring size, clamped into the coordinate range (coordinate_limits.h) with a
// warning; what a negative one means is the caller's (Tachyon takes any).
float read_size(TokenCursor& in, const char* after) {
    return in.number(after, Bounds::closed(-kMaxCoordinate, kMaxCoordinate));
}

// True when `v` is a direction; false when --lenient skips the object.
bool non_zero(TokenCursor& in, std::size_t at, Vec3 v, const char* message) {
    return !is_zero(v) || in.degenerate(at, message);
}

// RAD r: the radius and where it was written.
std::pair<float, std::size_t> read_radius(TokenCursor& in, const char* object) {
    in.expect("RAD", object);
    const float radius = read_size(in, "RAD");
    return {radius, in.last_offset()};
}

// `keyword` x y z: the vector and where it was written.
std::pair<Vec3, std::size_t> read_keyword_vec3(TokenCursor& in, const char* keyword,
                                               const char* object) {
    const Vec3 v = in.keyword_vec3(keyword, object);
    return {v, in.last_offset()};
}

// CYLINDER CENTER c AXIS a RAD r <texture> and FCYLINDER BASE b APEX a RAD r <texture>.
struct CylinderKeywords {
    DVec3 start;  // CENTER or BASE
    DVec3 end;    // AXIS or APEX
    std::size_t end_at = 0;
    float radius = 0.0f;
    std::size_t radius_at = 0;
    std::uint32_t material = 0;
};

CylinderKeywords read_cylinder_keywords(Reader& r, const char* object, const char* start,
                                        const char* end) {
    CylinderKeywords c;
    c.start = r.in->keyword_point(start, object);
    c.end = r.in->keyword_point(end, object);
    c.end_at = r.in->last_offset();
    std::tie(c.radius, c.radius_at) = read_radius(*r.in, object);
    c.material = read_material(r);
    return c;
}

enum class TriangleKind { Flat, Smooth, VertexColoured };

void read_triangle(Reader& r, TriangleKind kind, const char* object) {
    TokenCursor& in = *r.in;
    DVec3 v[3];
    Vec3 n[3];
    Vec3 c[3];
    v[0] = in.keyword_point("V0", object);
    v[1] = in.keyword_point("V1", object);
    v[2] = in.keyword_point("V2", object);
    if (kind != TriangleKind::Flat) {
        n[0] = in.keyword_vec3("N0", object);
        n[1] = in.keyword_vec3("N1", object);
        n[2] = in.keyword_vec3("N2", object);
    }
    if (kind == TriangleKind::VertexColoured) {
        static const char* const kColours[] = {"C0", "C1", "C2"};
        for (int i = 0; i < 3; ++i) {
            in.expect(kColours[i], object);
            c[i] = in.colour(kColours[i], kMaxReflectance);
        }
        const std::uint32_t material = r.builder.material(read_texture_body(r, true), true, {});
        r.builder.triangle(material, v, n, c);
        return;
    }
    const std::uint32_t material = read_material(r);
    r.builder.triangle(material, v, kind == TriangleKind::Smooth ? n : nullptr, nullptr);
}

// `count` vectors (Vec3) or positions (DVec3); the reservation is bounded by what the rest of
// the file could hold.
template <class V>
std::vector<V> read_array(TokenCursor& in, long long count, const char* after) {
    std::vector<V> out;
    out.reserve(static_cast<std::size_t>(
        std::min<long long>(count, static_cast<long long>(in.remaining() / 6 + 1))));
    for (long long i = 0; i < count; ++i) {
        // No token is held here: the window need not hold the whole array's text.
        if (i % kElementsPerCompact == kElementsPerCompact - 1) in.compact(kWindowKeep);
        if constexpr (std::is_same_v<V, DVec3>) {
            out.push_back(in.point(after));
        } else {
            out.push_back(in.vec3(after));
        }
    }
    return out;
}

// TRIMESH n (3n indices) or TRISTRIP n (n indices), each < the array's vertex count.
std::vector<std::uint32_t> read_indices(TokenCursor& in, bool strip, std::size_t vertex_count) {
    const char* what = strip ? "TRISTRIP" : "TRIMESH";
    const long long n = in.integer(what, 0, 1LL << 31);
    const long long count = strip ? n : 3 * n;
    std::vector<std::uint32_t> indices;
    // At most one index per two bytes of what the file still holds.
    indices.reserve(static_cast<std::size_t>(
        std::min<long long>(count, static_cast<long long>(in.remaining() / 2 + 1))));
    for (long long k = 0; k < count; ++k) {
        if (k % kElementsPerCompact == kElementsPerCompact - 1) in.compact(kWindowKeep);
        const long long i = in.integer(what, 0, 1LL << 31);
        if (i >= static_cast<long long>(vertex_count)) {
            in.fail(in.last_offset(), std::string(what) + " index " + std::to_string(i) +
                                          " out of range; the array has " +
                                          std::to_string(vertex_count) + " vertices");
        }
        indices.push_back(static_cast<std::uint32_t>(i));
    }
    return indices;
}

}  // namespace

void read_sphere(Reader& r) {
    TokenCursor& in = *r.in;
    const DVec3 center = in.keyword_point("CENTER", "SPHERE");
    const auto [radius, radius_at] = read_radius(in, "SPHERE");
    const std::uint32_t material = read_material(r);
    r.builder.sphere(center, sphere_radius(in, radius_at, "SPHERE", radius), material);
}

void read_plane(Reader& r) {
    TokenCursor& in = *r.in;
    const DVec3 point = in.keyword_point("CENTER", "PLANE");
    const auto [normal, normal_at] = read_keyword_vec3(in, "NORMAL", "PLANE");
    const std::uint32_t material = read_material(r);
    if (!non_zero(in, normal_at, normal, "PLANE NORMAL must be non-zero")) return;
    r.builder.plane(point, normal, material);
}

void read_ring(Reader& r) {
    static constexpr const char* kIn = "RING";
    TokenCursor& in = *r.in;
    const DVec3 center = in.keyword_point("CENTER", kIn);
    const auto [normal, normal_at] = read_keyword_vec3(in, "NORMAL", kIn);
    in.expect("INNER", kIn);
    const float inner = read_size(in, "INNER");
    const std::size_t inner_at = in.last_offset();
    in.expect("OUTER", kIn);
    const float outer = read_size(in, "OUTER");
    const std::uint32_t material = read_material(r);
    if (!non_zero(in, normal_at, normal, "RING NORMAL must be non-zero")) return;
    // Tachyon keeps the points whose distance d has INNER <= d <= OUTER: a negative INNER
    // acts as 0, and INNER > OUTER leaves nothing to draw.
    if (inner > outer) {
        in.warn_once(inner_at, "RING empty",
                     "RING with INNER " + format_float(inner) + " > OUTER " + format_float(outer) +
                         ": not drawn, as in Tachyon");
        return;
    }
    r.builder.ring(center, normal, std::max(inner, 0.0f), std::max(outer, 0.0f), material);
}

void read_cylinder(Reader& r) {
    const CylinderKeywords c = read_cylinder_keywords(r, "CYLINDER", "CENTER", "AXIS");
    const Vec3 axis(c.end);
    if (!non_zero(*r.in, c.end_at, axis, "CYLINDER AXIS must be non-zero") ||
        !visible_cylinder(*r.in, c.radius_at, "CYLINDER", c.radius, axis)) {
        return;
    }
    r.builder.cylinder(c.start, axis, c.radius, c.material);
}

void read_fcylinder(Reader& r) {
    const CylinderKeywords c = read_cylinder_keywords(r, "FCYLINDER", "BASE", "APEX");
    if (!visible_cylinder(*r.in, c.end_at, "FCYLINDER", c.radius, Vec3(c.end - c.start))) return;
    r.builder.fcylinder(c.start, c.end, c.radius, c.material);
}

void read_polycylinder(Reader& r) {
    TokenCursor& in = *r.in;
    in.expect("POINTS", "POLYCYLINDER");
    const auto n = in.integer("POINTS", 0, 1LL << 28);
    std::vector<DVec3> points;
    points.reserve(static_cast<std::size_t>(std::min<long long>(n, 1 << 16)));
    for (long long i = 0; i < n; ++i) points.push_back(in.point("POINTS"));
    const auto [radius, radius_at] = read_radius(in, "POLYCYLINDER");
    const std::uint32_t material = read_material(r);
    // Tachyon's POLYCYLINDER is its spheres and cylinders: with RAD < 0 the spheres show their
    // magnitude and the cylinders nothing; the builder draws a cylinder only where RAD > 0.
    r.builder.polycylinder(points, radius, material);
    if (radius < 0.0f) sphere_radius(in, radius_at, "POLYCYLINDER", radius);
}

void read_box(Reader& r) {
    const DVec3 a = r.in->keyword_point("MIN", "BOX");
    const DVec3 b = r.in->keyword_point("MAX", "BOX");
    r.builder.box(a, b, read_material(r));
}

void read_tri(Reader& r) {
    read_triangle(r, TriangleKind::Flat, "TRI");
}

void read_stri(Reader& r) {
    read_triangle(r, TriangleKind::Smooth, "STRI");
}

void read_vcstri(Reader& r) {
    read_triangle(r, TriangleKind::VertexColoured, "VCSTRI");
}

// NUMVERTS n COORDS ... NORMALS ... then COLORS, TEXTURE, TRIMESH and TRISTRIP blocks in any
// order until END_VERTEXARRAY; each index block uses the texture and colours given before it.
void read_vertex_array(Reader& r) {
    static constexpr const char* kIn = "VERTEXARRAY";
    TokenCursor& in = *r.in;
    in.expect("NUMVERTS", kIn);
    const auto count = in.integer("NUMVERTS", 0, 1LL << 31);
    in.expect("COORDS", kIn);
    std::vector<DVec3> positions = read_array<DVec3>(in, count, "COORDS");
    in.expect("NORMALS", kIn);
    VertexArray vertices(std::move(positions), read_array<Vec3>(in, count, "NORMALS"));
    Texture tex;  // Tachyon's default texture until a TEXTURE block
    while (true) {
        const TachyonToken t = in.need("END_VERTEXARRAY");
        if (keyword_is(t.text, "END_VERTEXARRAY")) break;
        if (keyword_is(t.text, "COLORS")) {
            std::vector<Vec3> colours = read_array<Vec3>(in, count, "COLORS");
            const Bounds bounds = Bounds::closed(0, kMaxReflectance);
            for (Vec3& c : colours) {
                if (!bounds.contains(c.x) || !bounds.contains(c.y) || !bounds.contains(c.z)) {
                    in.warn_once(t.offset, "COLORS range",
                                 "COLORS must be " + bounds.describe() + ", got " +
                                     format_float(c.x) + " " + format_float(c.y) + " " +
                                     format_float(c.z) +
                                     ": each is clamped into that range (one warning for all)");
                    for (int i = 0; i < 3; ++i) c[i] = static_cast<float>(bounds.clamp(c[i]));
                }
            }
            vertices.set_colours(std::move(colours));
        } else if (keyword_is(t.text, "TEXTURE")) {
            tex = read_texture_body(r, false);
        } else if (keyword_is(t.text, "TRIMESH") || keyword_is(t.text, "TRISTRIP")) {
            const bool strip = keyword_is(t.text, "TRISTRIP");
            const std::uint32_t material = r.builder.material(tex, vertices.has_colours(), {});
            r.builder.vertex_array_triangles(vertices, material,
                                             read_indices(in, strip, vertices.size()), strip);
        } else {
            in.fail(t.offset, "unknown keyword '" + shown(t.text) + "' in VERTEXARRAY");
        }
    }
    r.builder.finish_vertex_array(vertices);
}

}  // namespace fastrt::tachyon
