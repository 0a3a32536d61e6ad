#include "common/scene/tachyon/polygon_file.h"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "common/scene/coordinate_limits.h"

namespace fastrt::tachyon {

namespace {

// Tachyon's parser turns degrees into radians with this value of pi; kept so that a rotated
// model lands where tachyon-nox puts it.
constexpr double kTachyonPi = 3.1415926;

}  // namespace

PolygonFileTransform::PolygonFileTransform(Vec3 scale, Vec3 rotation_deg, DVec3 center)
    : scale_(scale), center_(center) {
    const glm::dvec3 r = glm::dvec3(rotation_deg) * kTachyonPi / 180.0;
    const double sx = std::sin(r.x), cx = std::cos(r.x);
    const double sy = std::sin(r.y), cy = std::cos(r.y);
    const double sz = std::sin(r.z), cz = std::cos(r.z);
    // Rz(z) Ry(y) Rx(x) as Tachyon writes it, except that its last row has +sin(y) where that
    // product has -sin(y): not a rotation unless sin(y) is 0, but what tachyon-nox draws.
    rows_[0] = glm::dvec3(cy * cz, sx * sy * cz - cx * sz, sx * sz + cx * cz * sy);
    rows_[1] = glm::dvec3(cy * sz, cx * cz + sx * sy * sz, cx * sy * sz - sx * cz);
    rows_[2] = glm::dvec3(sy, sx * cy, cx * cy);
}

DVec3 PolygonFileTransform::apply(DVec3 p) const {
    const glm::dvec3 s = p * scale_;
    return glm::dvec3(glm::dot(rows_[0], s), glm::dot(rows_[1], s), glm::dot(rows_[2], s)) +
           center_;
}

std::vector<std::array<DVec3, 3>> read_polygon_file(TokenCursor& in,
                                                    const PolygonFileTransform& transform) {
    std::vector<std::array<DVec3, 3>> triangles;
    while (true) {
        const TachyonToken next = in.peek();
        if (next.end()) break;
        long long count = 0;
        const char* last = next.text.data() + next.text.size();
        const auto [ptr, ec] = std::from_chars(next.text.data(), last, count);
        if (ec != std::errc() || ptr != last) {
            in.fail(next.offset,
                    "expected a polygon's vertex count, got '" + shown(next.text) + "'");
        }
        in.next();
        if (count != 3) {
            in.warn(next.offset, "a polygon of " + std::to_string(count) +
                                     " vertices: Tachyon reads triangles only and stops "
                                     "here, so the rest of the file is not drawn");
            break;
        }
        std::array<DVec3, 3> t;
        for (DVec3& v : t) {
            v = transform.apply(in.point("a polygon vertex"));
            if (!within_coordinate_range(v)) {
                in.fail(in.last_offset(),
                        "this vertex lies outside the coordinate range once TPOLYFILE's SCALE, "
                        "ROT and CENTER are applied");
            }
        }
        triangles.push_back(t);
    }
    return triangles;
}

}  // namespace fastrt::tachyon
