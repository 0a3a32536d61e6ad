#include "common/render/camera_model.h"

#include <cmath>

namespace fastrt {
namespace {

// Shirley and Chiu's concentric map of the unit square onto the unit disc: area-preserving and
// continuous, so a stratified square stays stratified on the lens.
Vec2 square_to_disc(Vec2 u) {
    const float a = 2.0f * u.x - 1.0f;
    const float b = 2.0f * u.y - 1.0f;
    if (a == 0.0f && b == 0.0f) return Vec2(0.0f);
    if (std::fabs(a) > std::fabs(b)) {
        const float phi = 0.25f * kPi * (b / a);
        return Vec2(a * std::cos(phi), a * std::sin(phi));
    }
    const float phi = 0.5f * kPi - 0.25f * kPi * (a / b);
    return Vec2(b * std::cos(phi), b * std::sin(phi));
}

}  // namespace

CameraModel::CameraModel(const Camera& camera, int image_width, int image_height)
    : origin_(Vec3(camera.position)),
      offset_x_(camera.sample_offset_x),
      offset_y_(camera.sample_offset_y),
      inv_width_(1.0f / static_cast<float>(image_width)),
      inv_height_(1.0f / static_cast<float>(image_height)) {
    // First and apart: arithmetic shared with the pinhole code could be contracted differently
    // and change the bits of cameras without a lens.
    if (camera.has_lens() && camera.projection != Projection::Fisheye) {
        set_lens(camera, image_width, image_height);  // a fisheye has no lens (the loaders say so)
    }
    forward_ = Vec3(glm::normalize(camera.look_at - camera.position));
    // Left-handed image axes: x to the right, y down the image; the world's up is up.
    const Vec3 right = glm::normalize(glm::cross(camera.up, forward_));
    const Vec3 up = glm::cross(forward_, right);
    const float half_height = std::tan(0.5f * camera.fov_deg * kPi / 180.0f);
    const float aspect = static_cast<float>(image_width) / static_cast<float>(image_height);
    orthographic_ = camera.projection == Projection::Orthographic;
    fisheye_ = camera.projection == Projection::Fisheye;
    windowed_ = camera.use_frustum || orthographic_ || fisheye_;
    if (!windowed_) {
        right_ = right * (half_height * aspect);
        up_ = up * half_height;
        return;
    }
    right_ = right;
    up_ = up;
    float l = camera.frustum_left, r = camera.frustum_right;
    float b = camera.frustum_bottom, t = camera.frustum_top;
    if (!camera.use_frustum && fisheye_) {
        // fov_deg is the vertical angle itself, not the tangent of its half.
        t = 0.5f * camera.fov_deg * kPi / 180.0f;
        b = -t;
        r = t * aspect;
        l = -r;
    } else if (!camera.use_frustum) {
        // Orthographic without a frustum: the window the perspective view would have at the
        // look_at distance, so switching projection keeps the framing at the target.
        const auto h =
            static_cast<float>(half_height * glm::length(camera.look_at - camera.position));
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

void CameraModel::set_lens(const Camera& camera, int image_width, int image_height) {
    const Vec3 forward(glm::normalize(camera.look_at - camera.position));
    const Vec3 right = glm::normalize(glm::cross(camera.up, forward));
    const Vec3 up = glm::cross(forward, right);
    const float window_aspect =
        camera.use_frustum ? (camera.frustum_right - camera.frustum_left) /
                                 (camera.frustum_top - camera.frustum_bottom)
                           : static_cast<float>(image_width) / static_cast<float>(image_height);
    lens_ = true;
    disc_lens_ = camera.lens_shape == LensShape::Disc;
    focus_plane_ = camera.focus_surface == FocusSurface::Plane ||
                   camera.projection == Projection::Orthographic;
    focal_distance_ = camera.focal_distance;
    lens_up_ = up * camera.lens_radius;
    lens_right_ = right * (disc_lens_ ? camera.lens_radius : camera.lens_radius * window_aspect);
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
    if (fisheye_) {
        const float c = std::cos(wy);
        const Vec3 d = c * (std::cos(wx) * forward_ + std::sin(wx) * right_) + std::sin(wy) * up_;
        return Ray{origin_, glm::normalize(d)};
    }
    return Ray{origin_, glm::normalize(forward_ + wx * right_ + wy * up_)};
}

Ray CameraModel::generate(float x, float y, Vec2 lens) const {
    Ray ray = generate(x, y);
    if (!lens_) return ray;
    // The pinhole ray meets the surface in focus here; every lens point sees it there too.
    const float t = focus_plane_ ? focal_distance_ / glm::dot(ray.dir, forward_) : focal_distance_;
    const Vec3 focus = ray.origin + t * ray.dir;
    const Vec2 p = disc_lens_ ? square_to_disc(lens) : 2.0f * lens - Vec2(1.0f);
    ray.origin += p.x * lens_right_ + p.y * lens_up_;
    ray.dir = glm::normalize(focus - ray.origin);
    return ray;
}

}  // namespace fastrt
