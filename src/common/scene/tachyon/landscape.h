// Tachyon's SCAPE: a fractal landscape made by midpoint subdivision of a grid whose corners and
// midpoints are displaced by Tachyon's own random number generator, seeded by the grid size, so
// the same RES and SCALE give the same terrain in fastrt as in tachyon-nox. The terrain is then
// a smooth-triangle height field, as Tachyon's rt_landscape builds it.
#pragma once

#include <cstdint>
#include <vector>

#include "common/base/math.h"

namespace fastrt::tachyon {

// The most grid vertices one SCAPE may ask for (RES m n: m x n). 2^24 vertices are about
// 33 million triangles; Tachyon itself allocates whatever RES says.
inline constexpr long long kMaxLandscapeVertices = 1LL << 24;

// tachyon-nox 0.99b6's rt_rand: a multiplicative congruential generator modulo 2^32 (its
// library's rt_landscape calls it, not the C library's rand()).
class TachyonRandom {
  public:
    explicit TachyonRandom(std::uint32_t seed) : state_(seed) {}
    std::uint32_t next() {
        state_ *= 1099087573u;
        return state_;
    }
    // next() / 2^32, in [0, 1).
    double next_unit() { return static_cast<double>(next()) * 0x1p-32; }

  private:
    std::uint32_t state_;
};

// The heights of an m x n grid (x fastest) over a wx x wy area, each in [0, m + n]; m, n >= 1.
std::vector<double> landscape_heights(int m, int n, double wx, double wy);

// The triangles of the landscape centred on `center` (x and z; its y lifts the heights): grid
// point (i, j) at (center.x - wx/2 + i wx/(m-1), center.y + h, center.z - wy/2 + j wy/(n-1)).
// Empty when m or n is below 2 (Tachyon draws nothing then).
struct LandscapeMesh {
    std::vector<DVec3> positions;
    std::vector<Vec3> normals;             // unit; +y along the border
    std::vector<std::uint32_t> triangles;  // three indices each, wound towards +y
};
LandscapeMesh landscape_mesh(int m, int n, DVec3 center, double wx, double wy);

}  // namespace fastrt::tachyon
