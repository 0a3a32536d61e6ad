// Vector types used across fastrt. Directions, colours and everything near the camera are single
// precision because Embree is; positions in the scene model are double (DVec3, scene.h).
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace fastrt {

using Vec2 = glm::vec2;
using Vec3 = glm::vec3;
using DVec3 = glm::dvec3;
using Vec4 = glm::vec4;
using UVec3 = glm::uvec3;
using Mat4 = glm::mat4;

constexpr float kPi = 3.14159265358979323846f;

inline float max_component(Vec3 v) {
    return glm::max(v.x, glm::max(v.y, v.z));
}

template <class V>
inline bool all_finite(V v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace fastrt
