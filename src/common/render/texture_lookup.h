// The colour a texture gives a surface point (scene.h's TextureMap says how each kind maps a
// point to the image). Pure functions of the scene's data: no state, no randomness.
#pragma once

#include "common/base/math.h"
#include "common/scene/scene.h"

#include <vector>

namespace fastrt {

class ImagePyramids;

// Linear RGB of `texture` at world point `p`; `images` is the scene's (texture.image indexes
// it for the kinds that have an image). The image maps (image_textures.h) pick their MIP level
// by `optic_distance`, the path length from the camera to p, from `pyramids` (without them:
// the image itself, as at distance 0).
Vec3 texture_colour(const TextureMap& texture, const std::vector<TextureImage>& images, Vec3 p,
                    float optic_distance = 0.0f, const ImagePyramids* pyramids = nullptr);

// The image's trilinear interpolation at texture coordinates (u, v, w), each clamped to
// [0, 1]: texel centres at (i / (width - 1), ...), as Tachyon's volume lookup places them.
Vec3 trilinear_texel(const TextureImage& image, float u, float v, float w);

}  // namespace fastrt
