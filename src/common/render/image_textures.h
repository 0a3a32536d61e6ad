// Tachyon's image-map textures: TEXFUNC 7 (cylindrical), 8 (spherical) and 9 (planar), and
// TEXFUNC 10 over a 2-D image, each filtered through a MIP pyramid as Tachyon's MIPMap does.
// Pure functions of the scene's data and the ray's path length: no state, no randomness.
#pragma once

#include <cstdint>
#include <vector>

#include "common/base/math.h"
#include "common/scene/scene.h"

namespace fastrt {

// A 2-D image and its successively halved copies, down to 1 x 1 (Tachyon's CreateMIPMap):
// level i + 1 averages 2 x 2 texels of level i (rounding down), a side of 1 staying 1. An
// image of depth > 1 has one level, itself.
class ImagePyramid {
  public:
    ImagePyramid() = default;
    // Only `image` itself (no coarser levels), e.g. for a lookup without a built pyramid.
    static ImagePyramid base_only(const TextureImage& image);
    static ImagePyramid build(const TextureImage& image);

    int levels() const { return base_ ? 1 + static_cast<int>(coarser_.size()) : 0; }
    const TextureImage& level(int i) const { return i == 0 ? *base_ : coarser_[i - 1]; }

  private:
    const TextureImage* base_ = nullptr;
    std::vector<TextureImage> coarser_;
};

// The pyramids of the images that image-map textures of `scene` use, by scene.images index
// (an empty pyramid for the others). Refers to scene.images: lives no longer than the scene.
class ImagePyramids {
  public:
    explicit ImagePyramids(const Scene& scene);
    const ImagePyramid& of(std::uint32_t image) const { return pyramids_[image]; }

  private:
    std::vector<ImagePyramid> pyramids_;
};

// Whether a texture is looked up through a pyramid: TEXFUNC 7 to 9, and TEXFUNC 10 over an
// image of depth 1 (Tachyon builds MIP levels for every image that is not a volume).
bool texture_uses_pyramid(const TextureMap& texture, const std::vector<TextureImage>& images);

// Linear RGB of such a texture at world point `p`, seen along a path `optic_distance` long
// from the camera (Tachyon's opticdist: the sum of the hit distances of the ray and its
// parents), which picks the MIP level. Outside [0, 1] after wrapping (a NaN coordinate, as
// at a cylinder map's axis) the colour is black, as in Tachyon.
Vec3 image_map_colour(const TextureMap& texture, const ImagePyramid& pyramid, Vec3 p,
                      float optic_distance);

// Tachyon's MIPMap: bilinear lookups at (u, v) in [0, 1] in the two levels nearest to
// d * (levels - 0.9999), d clamped to [0, 1], blended; black outside [0, 1].
Vec3 mip_lookup(const ImagePyramid& pyramid, double u, double v, double d);

}  // namespace fastrt
