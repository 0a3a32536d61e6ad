// Turns a point on the image plane into a primary ray: perspective (pinhole) or orthographic,
// over the fov's window or an explicit frustum window (scene.h, Camera). An orthographic
// camera without a frustum shows the window a perspective one would at the look_at distance.
// A fisheye camera maps the window's angles onto directions (scene.h, Projection).
#pragma once

#include "common/render/ray.h"
#include "common/scene/scene.h"

namespace fastrt {

class CameraModel {
  public:
    CameraModel(const Camera& camera, int image_width, int image_height);

    // `x`, `y` are in pixel units on the image plane: (0, 0) is the top-left corner of the
    // top-left pixel, (width, height) the bottom-right corner of the image.
    Ray generate(float x, float y) const;

    // The same image-plane point seen through the lens at `lens`, a point of the unit square
    // that the lens shape's area-preserving map spreads over the aperture (stratified samples
    // stay stratified). Without a lens, generate(x, y).
    Ray generate(float x, float y, Vec2 lens) const;

    bool has_lens() const { return lens_; }

  private:
    void set_lens(const Camera& camera, int image_width, int image_height);

    Vec3 origin_;
    // Orthonormal. Without a window, right_ and up_ are pre-scaled to the half extents (the
    // original arithmetic, which images are compared against bit for bit); with one, unit.
    Vec3 forward_, right_, up_;
    float offset_x_ = 0.0f;  // Camera::sample_offset_x, _y
    float offset_y_ = 0.0f;
    float inv_width_ = 0.0f;
    float inv_height_ = 0.0f;
    // The image plane as [left, right] x [bottom, top] in right_/up_ units: at distance 1 for
    // perspective, in world units around the eye for orthographic.
    bool windowed_ = false;
    bool orthographic_ = false;
    bool fisheye_ = false;                 // the window holds angles (radians), not positions
    float left_ = 0.0f, top_ = 0.0f;       // the window's top-left corner
    float span_x_ = 0.0f, span_y_ = 0.0f;  // right - left, top - bottom
    // The thin lens (Camera::lens_radius > 0): its half extents along the unit right and up
    // axes, and where it focuses.
    bool lens_ = false;
    bool disc_lens_ = true;
    bool focus_plane_ = false;
    float focal_distance_ = 1.0f;
    Vec3 lens_right_{0.0f}, lens_up_{0.0f};
};

}  // namespace fastrt
