// Tachyon's polygon files (TPOLYFILE, the `tpoly/` models of its examples): plain text, each
// polygon a vertex count then that many x y z triples. Tachyon reads triangles only and stops
// at the first count that is not 3; TPOLYFILE scales, rotates and moves every vertex.
#pragma once

#include <array>
#include <vector>

#include "common/base/math.h"
#include "common/scene/tachyon/token_cursor.h"

namespace fastrt::tachyon {

// TPOLYFILE's SCALE s, ROT r (degrees about x, y and z, in Tachyon's own matrix) and CENTER c:
// a vertex p becomes R (s * p) + c.
class PolygonFileTransform {
  public:
    PolygonFileTransform(Vec3 scale, Vec3 rotation_deg, DVec3 center);
    DVec3 apply(DVec3 p) const;

  private:
    glm::dvec3 scale_;
    glm::dvec3 center_;
    glm::dvec3 rows_[3];
};

// The triangles of a polygon file's text, each vertex transformed. A polygon of another vertex
// count ends the reading with a warning, as Tachyon stops there; a value that is not a number,
// a file that ends inside a polygon, or a vertex the transform takes outside the coordinate
// range is an error at its place.
std::vector<std::array<DVec3, 3>> read_polygon_file(TokenCursor& in,
                                                    const PolygonFileTransform& transform);

}  // namespace fastrt::tachyon
