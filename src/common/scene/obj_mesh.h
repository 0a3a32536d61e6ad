// Wavefront OBJ to a Mesh (positions, triangles and, when the file gives them for every face,
// vertex normals), via tinyobjloader. Materials, texture coordinates and groups are ignored.
#pragma once

#include <istream>
#include <stdexcept>

#include "common/scene/scene.h"

namespace fastrt {

// A malformed OBJ file. The message names the problem but not the file; the caller adds it.
class ObjError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Reads OBJ text. Polygons are triangulated; indices are validated (an out-of-range vertex or
// normal index is an ObjError naming it, 1-based as in the file). If every face corner has a
// normal, vertices are split per (position, normal) pair so that `normals` has one unit normal
// per position; otherwise `normals` is empty. A file without triangles is an ObjError.
// The returned mesh has material 0.
Mesh read_obj_mesh(std::istream& in);

}  // namespace fastrt
