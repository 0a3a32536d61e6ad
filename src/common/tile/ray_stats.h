// Ray counters, kept per thread and summed: integer sums merge exactly in any order.
#pragma once

#include <cstdint>

namespace fastrt {

struct RayStats {
    std::uint64_t camera = 0;             // primary rays of non-adaptive (jittered) pixels
    std::uint64_t corner = 0;             // primary rays on the shared pixel-corner grid
    std::uint64_t refinement = 0;         // primary rays of pixels refined after the corner test
    std::uint64_t shadow = 0;             // occlusion rays towards lights
    std::uint64_t secondary = 0;          // reflection and refraction rays
    std::uint64_t ambient_occlusion = 0;  // hemisphere rays of ambient occlusion
    std::uint64_t shading_points = 0;     // surface hits that were shaded
    std::uint64_t refined_pixels = 0;     // pixels whose corners exceeded the threshold

    std::uint64_t primary() const { return camera + corner + refinement; }
    std::uint64_t total() const { return primary() + shadow + secondary + ambient_occlusion; }

    RayStats& operator+=(const RayStats& o) {
        camera += o.camera;
        corner += o.corner;
        refinement += o.refinement;
        shadow += o.shadow;
        secondary += o.secondary;
        ambient_occlusion += o.ambient_occlusion;
        shading_points += o.shading_points;
        refined_pixels += o.refined_pixels;
        return *this;
    }
};

}  // namespace fastrt
