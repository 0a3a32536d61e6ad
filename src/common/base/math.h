// Vector types used across fastrt. Geometry is single precision because Embree is.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace fastrt {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using Vec4 = glm::vec4;
using UVec3 = glm::uvec3;
using Mat4 = glm::mat4;

constexpr float kPi = 3.14159265358979323846f;

inline float max_component(Vec3 v) {
    return glm::max(v.x, glm::max(v.y, v.z));
}

inline bool all_finite(Vec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace fastrt
