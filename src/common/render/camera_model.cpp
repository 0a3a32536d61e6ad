#include "common/render/camera_model.h"

#include <cmath>

namespace fastrt {

CameraModel::CameraModel(const Camera& camera, int image_width, int image_height)
    : origin_(camera.position),
      offset_x_(camera.sample_offset_x),
      offset_y_(camera.sample_offset_y),
      inv_width_(1.0f / static_cast<float>(image_width)),
      inv_height_(1.0f / static_cast<float>(image_height)) {
    forward_ = glm::normalize(camera.look_at - camera.position);
    // Left-handed image axes: x to the right, y down the image; the world's up is up.
    const Vec3 right = glm::normalize(glm::cross(camera.up, forward_));
    const Vec3 up = glm::cross(forward_, right);
    const float half_height = std::tan(0.5f * camera.fov_deg * kPi / 180.0f);
    const float aspect = static_cast<float>(image_width) / static_cast<float>(image_height);
    orthographic_ = camera.projection == Projection::Orthographic;
    windowed_ = camera.use_frustum || orthographic_;
    if (!windowed_) {
        right_ = right * (half_height * aspect);
        up_ = up * half_height;
        return;
    }
    right_ = right;
    up_ = up;
    float l = camera.frustum_left, r = camera.frustum_right;
    float b = camera.frustum_bottom, t = camera.frustum_top;
    if (!camera.use_frustum) {
        // Orthographic without a frustum: the window the perspective view would have at the
        // look_at distance, so switching projection keeps the framing at the target.
        const float h = half_height * glm::length(camera.look_at - camera.position);
        t = h;
        b = -h;
        r = h * aspect;
        l = -r;
    }
    left_ = l;
    top_ = t;
    span_x_ = r - l;
    span_y_ = t - b;
}

Ray CameraModel::generate(float x, float y) const {
    // Adding a zero offset is exact, so scenes without one keep their bits.
    x += offset_x_;
    y += offset_y_;
    if (!windowed_) {
        const float sx = 2.0f * x * inv_width_ - 1.0f;
        const float sy = 1.0f - 2.0f * y * inv_height_;
        return Ray{origin_, glm::normalize(forward_ + sx * right_ + sy * up_)};
    }
    // x runs left to right and y top to bottom over the window.
    const float wx = left_ + span_x_ * (x * inv_width_);
    const float wy = top_ - span_y_ * (y * inv_height_);
    if (orthographic_) return Ray{origin_ + wx * right_ + wy * up_, forward_};
    return Ray{origin_, glm::normalize(forward_ + wx * right_ + wy * up_)};
}

}  // namespace fastrt
