#include "common/obj_mesh.h"

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <tiny_obj_loader.h>

namespace fastrt {

namespace {

using Corner = tinyobj::index_t;

std::string first_line(const std::string& text) {
    const std::string line = text.substr(0, text.find('\n'));
    return line.empty() ? "cannot parse the file" : line;
}

Vec3 read_triple(const std::vector<tinyobj::real_t>& values, int index) {
    const auto i = static_cast<std::size_t>(index) * 3;
    return Vec3(static_cast<float>(values[i]), static_cast<float>(values[i + 1]),
                static_cast<float>(values[i + 2]));
}

// Every face corner of every shape, three per triangle, after checking that faces are
// triangles and that vertex and normal indices are in range.
std::vector<Corner> collect_corners(const tinyobj::attrib_t& attrib,
                                    const std::vector<tinyobj::shape_t>& shapes) {
    const int num_positions = static_cast<int>(attrib.vertices.size() / 3);
    const int num_normals = static_cast<int>(attrib.normals.size() / 3);
    std::vector<Corner> corners;
    for (const tinyobj::shape_t& shape : shapes) {
        std::size_t offset = 0;
        for (const unsigned char face_size : shape.mesh.num_face_vertices) {
            const std::size_t triangle = corners.size() / 3 + 1;
            if (face_size != 3) {
                throw ObjError("a face has " + std::to_string(face_size) +
                               " vertices (at least 3 are needed)");
            }
            for (std::size_t k = 0; k < 3; ++k) {
                const Corner& c = shape.mesh.indices[offset + k];
                if (c.vertex_index < 0 || c.vertex_index >= num_positions) {
                    throw ObjError("triangle " + std::to_string(triangle) + " refers to vertex " +
                                   std::to_string(c.vertex_index + 1) + ", but the file has " +
                                   std::to_string(num_positions) + " vertices");
                }
                if (c.normal_index >= num_normals) {
                    throw ObjError("triangle " + std::to_string(triangle) + " refers to normal " +
                                   std::to_string(c.normal_index + 1) + ", but the file has " +
                                   std::to_string(num_normals) + " normals");
                }
                corners.push_back(c);
            }
            offset += face_size;
        }
    }
    return corners;
}

// Whether every corner names a normal that can be normalised.
bool all_corners_have_normals(const tinyobj::attrib_t& attrib, const std::vector<Corner>& corners) {
    for (const Corner& c : corners) {
        if (c.normal_index < 0) return false;
        const Vec3 n = read_triple(attrib.normals, c.normal_index);
        if (!all_finite(n) || glm::dot(n, n) == 0.0f) return false;
    }
    return true;
}

// Positions as in the file; triangles index them directly.
Mesh mesh_without_normals(const tinyobj::attrib_t& attrib, const std::vector<Corner>& corners) {
    Mesh mesh;
    const std::size_t num_positions = attrib.vertices.size() / 3;
    for (std::size_t i = 0; i < num_positions; ++i) {
        mesh.positions.push_back(read_triple(attrib.vertices, static_cast<int>(i)));
    }
    for (std::size_t t = 0; t < corners.size(); t += 3) {
        mesh.triangles.emplace_back(corners[t].vertex_index, corners[t + 1].vertex_index,
                                    corners[t + 2].vertex_index);
    }
    return mesh;
}

// One vertex per distinct (position, normal) pair, in order of first use.
Mesh mesh_with_normals(const tinyobj::attrib_t& attrib, const std::vector<Corner>& corners) {
    Mesh mesh;
    std::map<std::pair<int, int>, unsigned> vertex_of;
    std::vector<unsigned> indices;
    for (const Corner& c : corners) {
        const auto key = std::make_pair(c.vertex_index, c.normal_index);
        auto [it, inserted] = vertex_of.emplace(key, static_cast<unsigned>(mesh.positions.size()));
        if (inserted) {
            mesh.positions.push_back(read_triple(attrib.vertices, c.vertex_index));
            mesh.normals.push_back(glm::normalize(read_triple(attrib.normals, c.normal_index)));
        }
        indices.push_back(it->second);
    }
    for (std::size_t t = 0; t < indices.size(); t += 3) {
        mesh.triangles.emplace_back(indices[t], indices[t + 1], indices[t + 2]);
    }
    return mesh;
}

}  // namespace

Mesh read_obj_mesh(std::istream& in) {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warning;
    std::string error;
    // No material reader: "mtllib" lines are ignored. No vertex colour fallback.
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &in, nullptr, true,
                          false)) {
        throw ObjError(first_line(error));
    }
    for (std::size_t i = 0; i < attrib.vertices.size(); ++i) {
        if (!std::isfinite(attrib.vertices[i])) {
            throw ObjError("vertex " + std::to_string(i / 3 + 1) + " is not finite");
        }
    }
    const std::vector<Corner> corners = collect_corners(attrib, shapes);
    if (corners.empty()) throw ObjError("no triangles in the file");
    return all_corners_have_normals(attrib, corners) ? mesh_with_normals(attrib, corners)
                                                     : mesh_without_normals(attrib, corners);
}

}  // namespace fastrt
