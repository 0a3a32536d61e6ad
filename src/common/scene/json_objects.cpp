// The "objects" of a JSON scene: spheres, planes, cylinders, rings, triangles and meshes
// (inline or OBJ files), with their transforms.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <optional>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "common/base/input_limits.h"
#include "common/base/message_text.h"
#include "common/scene/coordinate_limits.h"
#include "common/scene/json_scene_parts.h"
#include "common/scene/obj_mesh.h"
#include "common/scene/radiometric_limits.h"
#include "common/scene/scene_loader.h"

namespace fastrt::json_scene {

// ---- transforms ----

// Scale, then rotate about X, Y and Z (degrees, in that order), then translate. Points move in
// double precision, like the positions they are.
struct Transform {
    Vec3 scale{1.0f};
    Vec3 rotate_deg{0.0f};
    DVec3 translate{0.0};

    glm::dmat3 linear() const {
        glm::dmat4 r(1.0);
        r = glm::rotate(r, glm::radians(double(rotate_deg.z)), DVec3(0, 0, 1));
        r = glm::rotate(r, glm::radians(double(rotate_deg.y)), DVec3(0, 1, 0));
        r = glm::rotate(r, glm::radians(double(rotate_deg.x)), DVec3(1, 0, 0));
        return glm::dmat3(r) * glm::dmat3(glm::scale(glm::dmat4(1.0), DVec3(scale)));
    }
    DVec3 apply_to_point(DVec3 p) const { return linear() * p + translate; }
};

Vec3 read_scale(const JsonCursor& c) {
    if (c.is_number()) {
        const float s = read_float(c);
        if (s == 0.0f) c.fail("must be non-zero, got 0");
        return Vec3(s);
    }
    const Vec3 s = c.vec3(coordinate_bounds());
    const std::vector<JsonCursor> e = c.elements();
    for (int i = 0; i < 3; ++i) {
        if (s[i] == 0.0f) e[static_cast<std::size_t>(i)].fail("must be non-zero, got 0");
    }
    return s;
}

Transform read_transform(const JsonCursor& c) {
    c.check_keys({"scale", "rotate_deg", "translate"});
    Transform t;
    if (auto s = c.find("scale")) t.scale = read_scale(*s);
    if (auto r = c.find("rotate_deg")) t.rotate_deg = r->vec3();
    if (auto p = c.find("translate")) t.translate = read_point(*p);
    return t;
}

// A scale and a translation within range can still carry a point beyond it: the result is
// checked, at the transform.
void check_transformed(const JsonCursor& transform, std::string_view what, DVec3 p) {
    if (!within_coordinate_range(p)) {
        transform.fail("puts " + std::string(what) + " at " + format_vec3(p) +
                       ", beyond the usable range " + coordinate_bounds().describe().substr(3));
    }
}

void check_mesh_range(const JsonCursor& at, const Mesh& mesh, std::string_view prefix) {
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        if (!within_coordinate_range(mesh.positions[i])) {
            at.fail(std::string(prefix) + "vertex " + std::to_string(i + 1) + " lies at " +
                    format_vec3(mesh.positions[i]) + ", beyond the usable range " +
                    coordinate_bounds().describe().substr(3));
        }
    }
}

// Moves a mesh to world space. Normals go through the inverse transpose; a mirroring transform
// also flips the winding so that geometric and shading normals still agree.
void apply_transform(const Transform& t, Mesh& mesh) {
    const glm::dmat3 linear = t.linear();
    const glm::mat3 normal_matrix(glm::transpose(glm::inverse(linear)));
    for (DVec3& p : mesh.positions) p = linear * p + t.translate;
    for (Vec3& n : mesh.normals) n = glm::normalize(normal_matrix * n);
    if (glm::determinant(linear) < 0.0) {
        for (UVec3& tri : mesh.triangles) std::swap(tri.y, tri.z);
    }
}

// ---- objects ----

void read_sphere(const JsonCursor& c, const LoadContext& ctx, Scene& scene) {
    c.check_keys({"type", "center", "radius", "material", "transform"});
    Sphere sphere;
    sphere.center = read_point(c.require("center"));
    sphere.radius = read_size(c.require("radius"));
    sphere.material = read_material_ref(c, *ctx.materials);
    if (auto tc = c.find("transform")) {
        const Transform t = read_transform(*tc);
        if (t.scale.x != t.scale.y || t.scale.y != t.scale.z) {
            tc->require("scale").fail("spheres take a uniform scale only, got " +
                                      format_vec3(t.scale));
        }
        sphere.center = t.apply_to_point(sphere.center);
        sphere.radius *= std::fabs(t.scale.x);
        check_transformed(*tc, "the centre", sphere.center);
        if (!size_bounds().contains(sphere.radius)) {
            tc->fail("makes the radius " + format_float(sphere.radius) +
                     ", beyond the usable range " + size_bounds().describe().substr(3));
        }
    }
    scene.spheres.push_back(sphere);
}

void read_plane(const JsonCursor& c, const LoadContext& ctx, Scene& scene) {
    c.check_keys({"type", "point", "normal", "material"});
    Plane plane;
    plane.point = read_point(c.require("point"));
    plane.normal = read_direction(c.require("normal"));
    plane.material = read_material_ref(c, *ctx.materials);
    scene.planes.push_back(plane);
}

void read_cylinder(const JsonCursor& c, const LoadContext& ctx, Scene& scene) {
    c.check_keys({"type", "base", "axis", "radius", "material"});
    Cylinder cylinder;
    cylinder.base = read_point(c.require("base"));
    cylinder.axis = read_nonzero_vec3(c.require("axis"));
    cylinder.radius = read_size(c.require("radius"));
    cylinder.material = read_material_ref(c, *ctx.materials);
    scene.cylinders.push_back(cylinder);
}

void read_infinite_cylinder(const JsonCursor& c, const LoadContext& ctx, Scene& scene) {
    c.check_keys({"type", "point", "axis", "radius", "material"});
    InfiniteCylinder cylinder;
    cylinder.point = read_point(c.require("point"));
    cylinder.axis = read_direction(c.require("axis"));
    cylinder.radius = read_size(c.require("radius"));
    cylinder.material = read_material_ref(c, *ctx.materials);
    scene.infinite_cylinders.push_back(cylinder);
}

void read_ring(const JsonCursor& c, const LoadContext& ctx, Scene& scene) {
    c.check_keys({"type", "center", "normal", "inner", "outer", "material"});
    Ring ring;
    ring.center = read_point(c.require("center"));
    ring.normal = read_direction(c.require("normal"));
    if (auto i = c.find("inner")) ring.inner = read_size(*i);
    const JsonCursor outer = c.require("outer");
    ring.outer = read_size(outer);
    if (ring.outer < ring.inner) {
        outer.fail("must be >= inner (" + format_number(ring.inner) + "), got " +
                   format_number(ring.outer));
    }
    ring.material = read_material_ref(c, *ctx.materials);
    scene.rings.push_back(ring);
}

std::vector<DVec3> read_points(const JsonCursor& c) {
    std::vector<DVec3> points;
    for (const JsonCursor& e : c.elements()) points.push_back(read_point(e));
    return points;
}

void read_triangle(const JsonCursor& c, const LoadContext& ctx, Scene& scene) {
    c.check_keys({"type", "vertices", "material", "transform"});
    const JsonCursor vertices = c.require("vertices");
    Mesh mesh;
    mesh.positions = read_points(vertices);
    if (mesh.positions.size() != 3) {
        vertices.fail("expected 3 vertices, got " + std::to_string(mesh.positions.size()));
    }
    mesh.triangles.emplace_back(0, 1, 2);
    mesh.material = read_material_ref(c, *ctx.materials);
    if (auto t = c.find("transform")) {
        apply_transform(read_transform(*t), mesh);
        check_mesh_range(*t, mesh, "");
    }
    scene.meshes.push_back(std::move(mesh));
}

unsigned read_index(const JsonCursor& c, std::size_t num_positions) {
    const std::int64_t i = c.integer(Bounds::at_least(0));
    if (static_cast<std::uint64_t>(i) >= num_positions) {
        c.fail("index " + std::to_string(i) + " out of range; the mesh has " +
               std::to_string(num_positions) + " positions");
    }
    return static_cast<unsigned>(i);
}

// [[i, j, k], ...] or a flat [i, j, k, i, j, k, ...].
std::vector<UVec3> read_indices(const JsonCursor& c, std::size_t num_positions) {
    const std::vector<JsonCursor> e = c.elements();
    if (e.empty()) c.fail("must not be empty");
    std::vector<unsigned> flat;
    if (e[0].is_array()) {
        for (const JsonCursor& triple : e) {
            if (!triple.is_array()) triple.fail_type("an array of 3 indices");
            const std::vector<JsonCursor> t = triple.elements();
            if (t.size() != 3) {
                triple.fail("expected an array of 3 indices, got " + std::to_string(t.size()) +
                            " elements");
            }
            for (const JsonCursor& i : t) flat.push_back(read_index(i, num_positions));
        }
    } else {
        if (e.size() % 3 != 0) {
            c.fail("expected a multiple of 3 indices, got " + std::to_string(e.size()));
        }
        for (const JsonCursor& i : e) flat.push_back(read_index(i, num_positions));
    }
    std::vector<UVec3> triangles;
    for (std::size_t i = 0; i < flat.size(); i += 3) {
        triangles.emplace_back(flat[i], flat[i + 1], flat[i + 2]);
    }
    return triangles;
}

Mesh read_inline_mesh(const JsonCursor& c) {
    Mesh mesh;
    const JsonCursor positions = c.require("positions");
    mesh.positions = read_points(positions);
    if (mesh.positions.empty()) positions.fail("must not be empty");
    mesh.triangles = read_indices(c.require("indices"), mesh.positions.size());
    if (auto normals = c.find("normals")) {
        for (const JsonCursor& n : normals->elements()) mesh.normals.push_back(read_direction(n));
        if (mesh.normals.size() != mesh.positions.size()) {
            normals->fail("expected " + std::to_string(mesh.positions.size()) +
                          " normals (one per position), got " +
                          std::to_string(mesh.normals.size()));
        }
    }
    if (auto colors = c.find("colors")) {
        for (const JsonCursor& col : colors->elements()) {
            mesh.colors.push_back(read_color(col, kMaxReflectance));
        }
        if (mesh.colors.size() != mesh.positions.size()) {
            colors->fail("expected " + std::to_string(mesh.positions.size()) +
                         " colors (one per position), got " + std::to_string(mesh.colors.size()));
        }
    }
    return mesh;
}

std::string resolve_path(const std::string& base_dir, const std::string& file) {
    const std::filesystem::path path(file);
    if (base_dir.empty() || path.is_absolute()) return file;
    return (std::filesystem::path(base_dir) / path).string();
}

Mesh read_mesh_file(const JsonCursor& c, const LoadContext& ctx) {
    const std::string file = c.string();
    const std::string path = resolve_path(ctx.base_dir, file);
    // A directory opens and reads as empty; a FIFO or a device can block or never end.
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(path, error);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
        c.fail(quote_text(file, kMaxQuotedPathChars) + " is not a regular file");
    }
    if (const auto excess = file_size_excess(path, kMaxObjMeshBytes, "an OBJ mesh")) {
        c.fail(quote_text(file, kMaxQuotedPathChars) + " " + *excess);
    }
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) c.fail(cannot_open_message(file, path, std::strerror(errno != 0 ? errno : ENOENT)));
    if (ctx.files_read) ctx.files_read->push_back(path);
    Mesh mesh;
    try {
        mesh = read_obj_mesh(in);
    } catch (const ObjError& e) {
        c.fail(quote_text(file, kMaxQuotedPathChars) + ": " + e.what());
    } catch (const std::bad_alloc&) {
        c.fail(quote_text(file, kMaxQuotedPathChars) + ": out of memory reading the mesh");
    }
    check_mesh_range(c, mesh, quote_text(file, kMaxQuotedPathChars) + ": ");
    return mesh;
}

void read_mesh(const JsonCursor& c, const LoadContext& ctx, Scene& scene) {
    c.check_keys(
        {"type", "file", "positions", "indices", "normals", "colors", "material", "transform"});
    const std::optional<JsonCursor> file = c.find("file");
    Mesh mesh;
    if (file) {
        for (const char* key : {"positions", "indices", "normals", "colors"}) {
            if (auto inline_data = c.find(key)) {
                inline_data->fail("not allowed together with \"file\"");
            }
        }
        mesh = read_mesh_file(*file, ctx);
    } else {
        if (!c.find("positions")) c.fail("missing required field \"file\" or \"positions\"");
        mesh = read_inline_mesh(c);
    }
    mesh.material = read_material_ref(c, *ctx.materials);
    if (auto t = c.find("transform")) {
        apply_transform(read_transform(*t), mesh);
        check_mesh_range(*t, mesh, "");
    }
    scene.meshes.push_back(std::move(mesh));
}

void read_object(const JsonCursor& c, const LoadContext& ctx, Scene& scene) {
    c.expect_object();
    using Reader = void (*)(const JsonCursor&, const LoadContext&, Scene&);
    static const std::vector<std::string> kTypes = {
        "sphere", "plane", "triangle", "mesh", "cylinder", "infinite_cylinder", "ring"};
    static const Reader kReaders[] = {read_sphere, read_plane,    read_triangle,
                                      read_mesh,   read_cylinder, read_infinite_cylinder,
                                      read_ring};
    kReaders[read_enum(c.require("type"), "object type", kTypes)](c, ctx, scene);
}

}  // namespace fastrt::json_scene
