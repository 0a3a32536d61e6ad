#include "common/render/texture_lookup.h"

#include "common/render/procedural_textures.h"

#include <cmath>
#include <cstddef>

#include "common/render/image_textures.h"

namespace fastrt {

namespace {

// Tachyon repeats its image textures: the fractional part, taken towards zero, then shifted
// into [0, 1).
float wrap_unit(float t) {
    float f = t - std::trunc(t);
    if (f < 0.0f) f += 1.0f;
    return f;
}

// A coordinate in [0, 1] as a texel index and the weight of the next texel along that side.
struct AxisSample {
    std::size_t index;
    std::size_t step;  // 0 on the last texel, where the weight is 0 anyway
    float weight;
};

AxisSample axis_sample(float t, int side) {
    if (!(t >= 0.0f)) t = 0.0f;  // NaN too
    if (t > 1.0f) t = 1.0f;
    const float x = static_cast<float>(side - 1) * t;
    const auto i = static_cast<std::size_t>(x);
    const bool last = i + 1 >= static_cast<std::size_t>(side);
    return {last ? static_cast<std::size_t>(side - 1) : i, last ? 0u : 1u,
            last ? 0.0f : x - static_cast<float>(i)};
}

Vec3 texel(const TextureImage& image, std::size_t index) {
    const std::uint8_t* p = image.rgb.data() + 3 * index;
    return Vec3(p[0], p[1], p[2]);
}

}  // namespace

Vec3 trilinear_texel(const TextureImage& image, float u, float v, float w) {
    const AxisSample x = axis_sample(u, image.width);
    const AxisSample y = axis_sample(v, image.height);
    const AxisSample z = axis_sample(w, image.depth);
    const std::size_t row = static_cast<std::size_t>(image.width);
    const std::size_t slice = row * static_cast<std::size_t>(image.height);
    const std::size_t base = (z.index * slice) + (y.index * row) + x.index;
    const std::size_t dy = y.step * row;
    const std::size_t dz = z.step * slice;
    auto along_x = [&](std::size_t at) {
        const Vec3 a = texel(image, at);
        return a + x.weight * (texel(image, at + x.step) - a);
    };
    const Vec3 low_y = along_x(base);
    const Vec3 low = low_y + y.weight * (along_x(base + dy) - low_y);
    const Vec3 high_y = along_x(base + dz);
    const Vec3 high = high_y + y.weight * (along_x(base + dz + dy) - high_y);
    return (low + z.weight * (high - low)) / 255.0f;  // as Tachyon: code 255 is exactly 1
}

namespace {

Vec3 volume_colour(const TextureMap& texture, const TextureImage& image, Vec3 p) {
    const Vec3 d = p - Vec3(texture.center);
    const float u = wrap_unit(glm::dot(texture.u_axis, d) * texture.scale.x + texture.offset.x);
    const float v = wrap_unit(glm::dot(texture.v_axis, d) * texture.scale.y + texture.offset.y);
    const float w = wrap_unit(glm::dot(texture.w_axis, d) * texture.scale.z + texture.offset.z);
    return trilinear_texel(image, u, v, w);
}

}  // namespace

Vec3 texture_colour(const TextureMap& texture, const std::vector<TextureImage>& images, Vec3 p,
                    float optic_distance, const ImagePyramids* pyramids) {
    const auto image_map = [&] {
        const TextureImage& image = images[texture.image];
        return pyramids
                   ? image_map_colour(texture, pyramids->of(texture.image), p, optic_distance)
                   : image_map_colour(texture, ImagePyramid::base_only(image), p, optic_distance);
    };
    switch (texture.kind) {
        case TextureKind::Volume:
            // Tachyon filters a 2-D image through MIP levels even as a volume texture.
            if (images[texture.image].depth == 1) return image_map();
            return volume_colour(texture, images[texture.image], p);
        case TextureKind::Checker:
        case TextureKind::Grit:
        case TextureKind::Marble:
        case TextureKind::Wood:
        case TextureKind::Gradient:
        case TextureKind::CylindricalChecker:
            return procedural_colour(texture, p);
        case TextureKind::CylindricalImage:
        case TextureKind::SphericalImage:
        case TextureKind::PlanarImage:
            return image_map();
        default:
            break;
    }
    return Vec3(1.0f);  // no loader makes the image kinds yet
}

}  // namespace fastrt
