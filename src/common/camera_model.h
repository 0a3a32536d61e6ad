// Turns a point on the image plane into a primary ray.
#pragma once

#include "common/ray.h"
#include "common/scene.h"

namespace fastrt {

class CameraModel {
  public:
    CameraModel(const Camera& camera, int image_width, int image_height);

    // `x`, `y` are in pixel units on the image plane: (0, 0) is the top-left corner of the
    // top-left pixel, (width, height) the bottom-right corner of the image.
    Ray generate(float x, float y) const;

  private:
    Vec3 origin_;
    Vec3 forward_, right_, up_;  // orthonormal; right_ and up_ pre-scaled to the half extents
    float inv_width_ = 0.0f;
    float inv_height_ = 0.0f;
};

}  // namespace fastrt
