// An AC3D file as read, before it becomes a Scene: its MATERIAL lines and its objects, the
// OBJECT tree flattened with each object's vertices already in world space (its own and its
// parents' loc and rot applied, as Tachyon's reader composes them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/base/math.h"

namespace fastrt::ac3d {

// MATERIAL name rgb r g b amb r g b emis r g b spec r g b shi n trans t
struct Material {
    std::string name;
    Vec3 rgb{1.0f};
    Vec3 amb{0.2f};
    Vec3 emis{0.0f};
    Vec3 spec{0.0f};
    float shininess = 0.0f;
    float trans = 0.0f;  // in [0, 1]
};

// SURF flags: the low four bits are the kind (0 a polygon, 1 a closed line, 2 a line); bit 4
// asks for smooth shading, bit 5 for two-sided (every fastrt triangle is).
inline constexpr std::uint32_t kSurfKindMask = 0xF;
inline constexpr std::uint32_t kSurfPolygon = 0;
inline constexpr std::uint32_t kSurfSmooth = 0x10;

struct Surface {
    std::uint32_t flags = 0;
    std::uint32_t material = 0;   // < the number of MATERIALs before the object
    std::uint32_t first_ref = 0;  // into Object::refs
    std::uint32_t ref_count = 0;

    bool polygon() const { return (flags & kSurfKindMask) == kSurfPolygon; }
    bool smooth() const { return (flags & kSurfSmooth) != 0; }
};

struct Object {
    std::string name;
    std::vector<DVec3> vertices;      // world space
    std::vector<std::uint32_t> refs;  // vertex indices, each < vertices.size()
    std::vector<Surface> surfaces;
};

struct Model {
    std::vector<Material> materials;
    std::vector<Object> objects;  // in file order, parents before their kids
};

}  // namespace fastrt::ac3d
