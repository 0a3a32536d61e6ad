#include "common/scene/tachyon/landscape.h"

#include <cmath>
#include <cstdlib>

namespace fastrt::tachyon {

namespace {

// One midpoint subdivision of Tachyon's terrain, in the order its recursion visits the cells;
// the order decides which random number each point gets, so it must not change.
class Subdivision {
  public:
    Subdivision(std::vector<double>& heights, int m, int n, double wx, double wy)
        : h_(heights),
          m_(m),
          n_(n),
          wx_(wx),
          wy_(wy),
          random_(static_cast<std::uint32_t>(m * n)),
          diagonal_(std::sqrt(wx * wx + wy * wy)) {}

    void corners() {
        h_[0] = random_.next_unit();
        h_[at(m_ - 1, 0)] = random_.next_unit();
        h_[at(0, n_ - 1)] = random_.next_unit();
        h_[at(m_ - 1, n_ - 1)] = random_.next_unit();
    }

    void subdivide(int x1, int y1, int x2, int y2) {
        if (x2 - x1 < 2 && y2 - y1 < 2) return;
        const int x = (x1 + x2) / 2;
        const int y = (y1 + y2) / 2;
        displace(x1, y1, x, y1, x2, y1);
        displace(x2, y1, x2, y, x2, y2);
        displace(x1, y2, x, y2, x2, y2);
        displace(x1, y1, x1, y, x1, y2);
        // A point is set once: zero means "not yet" (a height clamped to 0 can be set again,
        // as in Tachyon).
        if (h_[at(x, y)] == 0.0) {
            h_[at(x, y)] =
                (h_[at(x1, y1)] + h_[at(x2, y1)] + h_[at(x2, y2)] + h_[at(x1, y2)]) / 4.0;
        }
        subdivide(x1, y1, x, y);
        subdivide(x, y1, x2, y);
        subdivide(x, y, x2, y2);
        subdivide(x1, y, x, y2);
    }

  private:
    std::size_t at(int x, int y) const {
        return static_cast<std::size_t>(x) + static_cast<std::size_t>(m_) * y;
    }

    // The point (x, y) between (xa, ya) and (xb, yb): their mean plus a random offset that
    // scales with the distance between them.
    void displace(int xa, int ya, int x, int y, int xb, int yb) {
        if (h_[at(x, y)] != 0.0) return;
        const double d =
            (std::abs(xa - xb) / (m_ * 1.0)) * wx_ + (std::abs(ya - yb) / (n_ * 1.0)) * wy_;
        double v = (h_[at(xa, ya)] + h_[at(xb, yb)]) / 2.0 +
                   (((random_.next_unit() - 0.5) * d) / 4.0) * (diagonal_ / 16.0);
        if (v < 0.0) v = 0.0;
        if (v > m_ + n_) v = m_ + n_;
        h_[at(x, y)] = v;
    }

    std::vector<double>& h_;
    int m_;
    int n_;
    double wx_;
    double wy_;
    TachyonRandom random_;
    double diagonal_;
};

}  // namespace

std::vector<double> landscape_heights(int m, int n, double wx, double wy) {
    std::vector<double> heights(static_cast<std::size_t>(m) * static_cast<std::size_t>(n), 0.0);
    Subdivision s(heights, m, n, wx, wy);
    s.corners();
    s.subdivide(0, 0, m - 1, n - 1);
    return heights;
}

LandscapeMesh landscape_mesh(int m, int n, DVec3 center, double wx, double wy) {
    LandscapeMesh mesh;
    if (m < 2 || n < 2) return mesh;
    const std::vector<double> h = landscape_heights(m, n, wx, wy);
    const double x0 = center.x - wx / 2.0;
    const double z0 = center.z - wy / 2.0;
    const double dx = wx / (m - 1.0);
    const double dz = wy / (n - 1.0);
    const std::size_t count = h.size();
    mesh.positions.reserve(count);
    // The border's normals are +y. Tachyon's loops skip the first corner's normal and leave
    // whatever its allocation held (when zero, it drops out of the interpolation); here it is
    // +y like the rest of the border, a difference confined to the grid's first cell.
    mesh.normals.assign(count, Vec3(0.0f, 1.0f, 0.0f));
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < m; ++x) {
            mesh.positions.emplace_back(
                x * dx + x0, h[static_cast<std::size_t>(y) * m + x] + center.y, y * dz + z0);
        }
    }
    // Inner points take the normal of the central differences; the border keeps +y.
    for (int y = 1; y + 1 < n; ++y) {
        for (int x = 1; x + 1 < m; ++x) {
            const std::size_t a = static_cast<std::size_t>(y) * m + x;
            const glm::dvec3 g(-(h[a + 1] - h[a - 1]) / (2.0 * dx), 1.0,
                               -(h[a + m] - h[a - m]) / (2.0 * dz));
            mesh.normals[a] = Vec3(g / glm::length(g));
        }
    }
    mesh.triangles.reserve(static_cast<std::size_t>(m - 1) * (n - 1) * 6);
    for (int y = 0; y + 1 < n; ++y) {
        for (int x = 0; x + 1 < m; ++x) {
            const auto a = static_cast<std::uint32_t>(y * m + x);
            const auto um = static_cast<std::uint32_t>(m);
            mesh.triangles.insert(mesh.triangles.end(), {a, a + 1 + um, a + 1});
            mesh.triangles.insert(mesh.triangles.end(), {a, a + um, a + 1 + um});
        }
    }
    return mesh;
}

}  // namespace fastrt::tachyon
