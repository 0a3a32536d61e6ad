#include "common/camera_model.h"

#include <cmath>

namespace fastrt {

CameraModel::CameraModel(const Camera& camera, int image_width, int image_height)
    : origin_(camera.position),
      inv_width_(1.0f / static_cast<float>(image_width)),
      inv_height_(1.0f / static_cast<float>(image_height)) {
    forward_ = glm::normalize(camera.look_at - camera.position);
    // Left-handed image axes: x to the right, y down the image; the world's up is up.
    const Vec3 right = glm::normalize(glm::cross(camera.up, forward_));
    const Vec3 up = glm::cross(forward_, right);
    const float half_height = std::tan(0.5f * camera.fov_deg * kPi / 180.0f);
    const float aspect = static_cast<float>(image_width) / static_cast<float>(image_height);
    right_ = right * (half_height * aspect);
    up_ = up * half_height;
}

Ray CameraModel::generate(float x, float y) const {
    const float sx = 2.0f * x * inv_width_ - 1.0f;
    const float sy = 1.0f - 2.0f * y * inv_height_;
    return Ray{origin_, glm::normalize(forward_ + sx * right_ + sy * up_)};
}

}  // namespace fastrt
