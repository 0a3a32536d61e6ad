#include "common/render/light_sampling.h"

#include <cmath>
#include <initializer_list>

#include "common/render/stratified.h"
#include "common/scene/radiometric_limits.h"

namespace fastrt {

void orthonormal_basis(Vec3 w, Vec3& u, Vec3& v) {
    const float sign = std::copysign(1.0f, w.z);
    const float a = -1.0f / (sign + w.z);
    const float b = w.x * w.y * a;
    u = Vec3(1.0f + sign * w.x * w.x * a, sign * b, -sign * w.x);
    v = Vec3(b, sign + w.y * w.y * a, -w.y);
}

namespace {

// Direction from p to the sphere light's centre, or an arbitrary axis when p is the centre.
Vec3 facing_axis(const Light& light, Vec3 p) {
    const Vec3 d = Vec3(light.position) - p;
    const float len = glm::length(d);
    return len > 0.0f ? d / len : Vec3(0.0f, 0.0f, 1.0f);
}

}  // namespace

Vec2 concentric_disk(Vec2 u) {
    const Vec2 o = 2.0f * u - Vec2(1.0f);
    if (o.x == 0.0f && o.y == 0.0f) return Vec2(0.0f);
    float r, theta;
    if (std::fabs(o.x) > std::fabs(o.y)) {
        r = o.x;
        theta = (kPi / 4.0f) * (o.y / o.x);
    } else {
        r = o.y;
        theta = (kPi / 2.0f) - (kPi / 4.0f) * (o.x / o.y);
    }
    return r * Vec2(std::cos(theta), std::sin(theta));
}

Vec3 cosine_hemisphere(Vec3 n, Vec2 u) {
    const Vec2 d = concentric_disk(u);
    const float z = std::sqrt(glm::max(0.0f, 1.0f - d.x * d.x - d.y * d.y));
    Vec3 a, b;
    orthonormal_basis(n, a, b);
    return glm::normalize(d.x * a + d.y * b + z * n);
}

Vec3 light_center(const Light& light) {
    return light.type == LightType::Rect ? Vec3(light.corner) + 0.5f * (light.edge_u + light.edge_v)
                                         : Vec3(light.position);
}

bool shines_on(const Light& light, Vec3 p) {
    if (light.two_sided || light.type != LightType::Rect) return true;
    return glm::dot(p - Vec3(light.corner), glm::cross(light.edge_u, light.edge_v)) > 0.0f;
}

bool has_attenuation(const Light& light) {
    return light.type != LightType::Directional && light.attenuation != Vec3(1.0f, 0.0f, 0.0f);
}

float light_attenuation(const Light& light, float d) {
    if (!has_attenuation(light)) return 1.0f;
    const Vec3& k = light.attenuation;
    const float denom = k.x + (k.y + k.z * d) * d;
    // A light touching a surface (d -> 0 with no constant term), or a tiny constant term, would
    // give any gain up to infinity: the gain is at most kMaxAttenuationGain, which the other
    // radiometric limits assume (radiometric_limits.h).
    constexpr float kMinDenominator = 1.0f / kMaxAttenuationGain;
    return denom > kMinDenominator ? 1.0f / denom : kMaxAttenuationGain;
}

float spot_factor(const Light& light, Vec3 p) {
    if (!light.is_spot() || (light.type != LightType::Point && light.type != LightType::Sphere))
        return 1.0f;
    const Vec3 from_light = p - Vec3(light.position);
    const float len = glm::length(from_light);
    if (!(len > 0.0f)) return 1.0f;
    const float cos_angle =
        glm::clamp(glm::dot(glm::normalize(light.direction), from_light / len), -1.0f, 1.0f);
    const float angle = glm::degrees(std::acos(cos_angle));
    if (angle <= light.spot_falloff_start_deg) return 1.0f;
    if (angle >= light.spot_falloff_end_deg) return 0.0f;
    return 1.0f - (angle - light.spot_falloff_start_deg) /
                      (light.spot_falloff_end_deg - light.spot_falloff_start_deg);
}

std::array<Vec3, 4> light_corners(const Light& light, Vec3 p) {
    if (light.type == LightType::Rect) {
        return {Vec3(light.corner), Vec3(light.corner) + light.edge_u,
                Vec3(light.corner) + light.edge_v,
                Vec3(light.corner) + light.edge_u + light.edge_v};
    }
    Vec3 u, v;
    orthonormal_basis(facing_axis(light, p), u, v);
    const float r = light.radius;
    return {Vec3(light.position) + r * u, Vec3(light.position) - r * u,
            Vec3(light.position) + r * v, Vec3(light.position) - r * v};
}

int light_probes(const Light& light, Vec3 p, int count, std::array<Vec3, 9>& out) {
    if (count == 9) {
        if (light.type == LightType::Rect) {
            int k = 0;
            for (float t : {0.0f, 0.5f, 1.0f}) {
                for (float s : {0.0f, 0.5f, 1.0f}) {
                    out[k++] = Vec3(light.corner) + s * light.edge_u + t * light.edge_v;
                }
            }
            return 9;
        }
        Vec3 u, v;
        orthonormal_basis(facing_axis(light, p), u, v);
        for (int k = 0; k < 8; ++k) {
            const float a = static_cast<float>(k) * (kPi / 4.0f);
            out[k] = Vec3(light.position) + light.radius * (std::cos(a) * u + std::sin(a) * v);
        }
        out[8] = Vec3(light.position);
        return 9;
    }
    const std::array<Vec3, 4> c = light_corners(light, p);
    for (int k = 0; k < 4; ++k) out[k] = c[k];
    if (count < 5) return 4;
    out[4] = light.type == LightType::Rect
                 ? Vec3(light.corner) + 0.5f * (light.edge_u + light.edge_v)
                 : Vec3(light.position);
    return 5;
}

namespace {

// The distance from p to the nearest point of the rect light's parallelogram (for a skewed
// one, to the point of its clamped edge coordinates: never nearer than the true distance by
// more than the skew allows, which is all the grid's size needs).
float distance_to_rect(const Light& light, Vec3 p) {
    const Vec3 n = glm::cross(light.edge_u, light.edge_v);
    const float n2 = glm::dot(n, n);
    const Vec3 w = p - Vec3(light.corner);
    const float s = glm::clamp(glm::dot(glm::cross(w, light.edge_v), n) / n2, 0.0f, 1.0f);
    const float t = glm::clamp(glm::dot(glm::cross(light.edge_u, w), n) / n2, 0.0f, 1.0f);
    return glm::length(w - s * light.edge_u - t * light.edge_v);
}

// Cells along an extent of `length` no wider than `distance`, at least `base`, at most the cap.
int cells_along(float length, float distance, int base, bool& capped) {
    const float wanted =
        distance > 0.0f ? std::ceil(length / distance) : static_cast<float>(kMaxLitGridSide) + 1.0f;
    if (!(wanted <= static_cast<float>(kMaxLitGridSide))) {
        capped = true;
        return glm::max(base, kMaxLitGridSide);
    }
    return glm::max(base, static_cast<int>(wanted));
}

}  // namespace

LitGrid lit_grid(const Light& light, Vec3 p, int samples) {
    LitGrid g;
    g.rows = stratified_rows(samples);
    g.cols = samples / g.rows;
    float u_length, v_length, distance;
    if (light.type == LightType::Rect) {
        u_length = glm::length(light.edge_u);
        v_length = glm::length(light.edge_v);
        distance = distance_to_rect(light, p);
    } else {
        // The points lie on the disk through the centre facing p, at p's distance from it.
        u_length = v_length = 2.0f * light.radius;
        distance = glm::length(Vec3(light.position) - p);
    }
    g.cols = cells_along(u_length, distance, g.cols, g.shifted);
    g.rows = cells_along(v_length, distance, g.rows, g.shifted);
    return g;
}

Vec3 sample_light_point(const Light& light, Vec3 p, Vec2 u) {
    if (light.type == LightType::Rect)
        return Vec3(light.corner) + u.x * light.edge_u + u.y * light.edge_v;
    Vec3 a, b;
    orthonormal_basis(facing_axis(light, p), a, b);
    const Vec2 d = concentric_disk(u) * light.radius;
    return Vec3(light.position) + d.x * a + d.y * b;
}

}  // namespace fastrt
