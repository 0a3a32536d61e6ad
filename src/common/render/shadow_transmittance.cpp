#include "common/render/shadow_transmittance.h"

namespace fastrt {
namespace {

// Light scaled below this is taken as blocked: it is under one 8-bit sRGB step even from a
// light of intensity 1, and stopping there bounds the walk through stacks of glass.
constexpr float kNegligibleTransmittance = 1.0f / 4096.0f;
// Tachyon multiplies in every transparent surface along a shadow ray, however many there are
// (TRANS_MAX_SURFACES only limits camera rays). A walk this long has passed nearly clear
// surfaces only (with transmit 0.97 the product is already negligible); what lies beyond is
// taken as clear rather than traced.
constexpr int kMaxShadowSegments = 256;

}  // namespace

ShadowTransmittance::ShadowTransmittance(const Scene& scene, const Accel& accel) : accel_(accel) {
    factor_.reserve(scene.materials.size());
    for (const Material& m : scene.materials) {
        const float pass = scene.shader_mode.shadow_filter ? m.transmit : 1.0f;
        factor_.push_back(passes_shadow_rays(m) ? pass : 0.0f);
    }
}

float ShadowTransmittance::along(const Ray& ray, float t_max, std::uint64_t& rays) const {
    Ray segment = ray;
    float left = t_max;
    float passed = 1.0f;
    for (int k = 0; k < kMaxShadowSegments; ++k) {
        ++rays;
        Hit hit;
        if (!accel_.intersect(segment, left, hit)) return passed;
        passed *= factor_[hit.material];
        if (passed < kNegligibleTransmittance) return 0.0f;
        // The next segment leaves from the far side of the surface just crossed; re-spawning
        // (rather than raising tnear) keeps the same robust offset every other ray uses.
        left -= hit.t;
        if (!(left > 0.0f)) return passed;
        segment.origin =
            offset_ray_origin(hit.position, side_towards(hit.geometric_normal, segment.dir));
    }
    return passed;
}

}  // namespace fastrt
