#include "common/render/image_textures.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace fastrt {

namespace {

constexpr double kTwoPi = 6.28318530717958647692;
// Tachyon's own rounded pi in its spherical map's v (so v reaches just past 1 at the pole).
constexpr double kTachyonPi = 3.1415926;
// Tachyon's EPSILON, which keeps the MIP radius of a point at the centre finite.
constexpr double kTachyonEpsilon = 5e-8;

// Scale, offset, then the fractional part towards zero moved into [0, 1), as Tachyon wraps
// every image-map coordinate (NaN stays NaN).
double wrap(double t, float scale, float offset) {
    t = t * scale + offset;
    t -= std::trunc(t);
    return t < 0.0 ? t + 1.0 : t;
}

// The coarser of the two scale factors by magnitude, as Tachyon picks it (the sign is dropped
// by the caller).
double larger_scale(float a, float b) {
    return std::fabs(a) > std::fabs(b) ? a : b;
}

TextureImage halve(const TextureImage& image) {
    TextureImage out;
    out.name = image.name;
    out.width = std::max(1, image.width / 2);
    out.height = std::max(1, image.height / 2);
    out.depth = 1;
    out.rgb.resize(3 * static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
    const auto w = static_cast<std::size_t>(image.width);
    auto code = [&](std::size_t x, std::size_t y, int c) -> unsigned {
        return image.rgb[3 * (y * w + x) + static_cast<std::size_t>(c)];
    };
    for (std::size_t y = 0; y < static_cast<std::size_t>(out.height); ++y) {
        for (std::size_t x = 0; x < static_cast<std::size_t>(out.width); ++x) {
            for (int c = 0; c < 3; ++c) {
                unsigned v;
                if (image.width > 1 && image.height > 1) {
                    v = (code(2 * x, 2 * y, c) + code(2 * x + 1, 2 * y, c) +
                         code(2 * x, 2 * y + 1, c) + code(2 * x + 1, 2 * y + 1, c)) >>
                        2;
                } else if (image.width == 1) {
                    v = (code(0, 2 * y, c) + code(0, 2 * y + 1, c)) >> 1;
                } else {
                    v = (code(2 * x, 0, c) + code(2 * x + 1, 0, c)) >> 1;
                }
                out.rgb[3 * (y * static_cast<std::size_t>(out.width) + x) +
                        static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(v);
            }
        }
    }
    return out;
}

// Bits needed for a side: Tachyon's level count per axis.
int bit_length(int side) {
    int bits = 0;
    for (unsigned s = static_cast<unsigned>(side); s != 0; s >>= 1) ++bits;
    return bits;
}

// Bilinear interpolation at (u, v) in [0, 1], texel centres at i / (side - 1), as Tachyon's
// ImageMap; the result in [0, 1] (code / 255).
Vec3 bilinear(const TextureImage& image, double u, double v) {
    const double x = (image.width - 1.0) * std::clamp(u, 0.0, 1.0);
    const double y = (image.height - 1.0) * std::clamp(v, 0.0, 1.0);
    const auto ix = static_cast<std::size_t>(x);
    const auto iy = static_cast<std::size_t>(y);
    const double px = x - static_cast<double>(ix);
    const double py = y - static_cast<double>(iy);
    const auto w = static_cast<std::size_t>(image.width);
    const std::size_t nx = ix + 1 < w ? 3 : 0;
    const std::size_t ny = iy + 1 < static_cast<std::size_t>(image.height) ? 3 * w : 0;
    const std::uint8_t* low = image.rgb.data() + 3 * (iy * w + ix);
    const std::uint8_t* high = low + ny;
    Vec3 out;
    for (std::size_t c = 0; c < 3; ++c) {
        const double a = low[c] + px * (static_cast<double>(low[nx + c]) - low[c]);
        const double b = high[c] + px * (static_cast<double>(high[nx + c]) - high[c]);
        out[static_cast<int>(c)] = static_cast<float>((a + py * (b - a)) / 255.0);
    }
    return out;
}

}  // namespace

ImagePyramid ImagePyramid::base_only(const TextureImage& image) {
    ImagePyramid p;
    p.base_ = &image;
    return p;
}

ImagePyramid ImagePyramid::build(const TextureImage& image) {
    ImagePyramid p = base_only(image);
    if (image.depth > 1) return p;
    const int levels = std::max(bit_length(image.width), bit_length(image.height));
    p.coarser_.reserve(static_cast<std::size_t>(levels - 1));
    for (int i = 1; i < levels; ++i) p.coarser_.push_back(halve(p.level(i - 1)));
    return p;
}

bool texture_uses_pyramid(const TextureMap& texture, const std::vector<TextureImage>& images) {
    switch (texture.kind) {
        case TextureKind::CylindricalImage:
        case TextureKind::SphericalImage:
        case TextureKind::PlanarImage:
            return true;
        case TextureKind::Volume:
            return images[texture.image].depth == 1;
        default:
            return false;
    }
}

ImagePyramids::ImagePyramids(const Scene& scene) : pyramids_(scene.images.size()) {
    std::vector<bool> needed(scene.images.size(), false);
    for (const Material& m : scene.materials) {
        if (m.texture == kNoTexture) continue;
        const TextureMap& t = scene.textures[m.texture];
        if (texture_uses_pyramid(t, scene.images)) needed[t.image] = true;
    }
    for (std::size_t i = 0; i < needed.size(); ++i) {
        if (needed[i]) pyramids_[i] = ImagePyramid::build(scene.images[i]);
    }
}

Vec3 mip_lookup(const ImagePyramid& pyramid, double u, double v, double d) {
    if (!(u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0)) return Vec3(0.0f);
    d = d > 1.0 ? 1.0 : (d > 0.0 ? d : 0.0);  // NaN (0 x infinity) too: the finest level
    const int levels = pyramid.levels();
    const double at = d * (levels - 0.9999);
    const int index = static_cast<int>(at);
    // Tachyon blends only below its second-coarsest level; from there on it shows the
    // coarsest alone.
    if (index < levels - 2) {
        const Vec3 a = bilinear(pyramid.level(index), u, v);
        const Vec3 b = bilinear(pyramid.level(index + 1), u, v);
        return a + static_cast<float>(at - index) * (b - a);
    }
    return bilinear(pyramid.level(levels - 1), u, v);
}

Vec3 image_map_colour(const TextureMap& texture, const ImagePyramid& pyramid, Vec3 p,
                      float optic_distance) {
    const double dx = double{p.x} - texture.center.x;
    const double dy = double{p.y} - texture.center.y;
    const double dz = double{p.z} - texture.center.z;
    const double path = optic_distance;
    double u = 0.0;
    double v = 0.0;
    double radius = 0.05 * path;  // Tachyon's MIP radius before the scale
    switch (texture.kind) {
        case TextureKind::CylindricalImage: {
            // About the y axis: u the angle from +x towards +z, v the height.
            const double angle = std::acos(dx / std::sqrt(dx * dx + dz * dz)) / kTwoPi;
            u = dz < 0.0 ? 1.0 - angle : angle;
            v = dy;
            radius /= kTachyonEpsilon + 8.0 * std::sqrt(dx * dx + dy * dy + dz * dz);
            break;
        }
        case TextureKind::SphericalImage: {
            const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
            const double phi = std::acos(-dy / r);
            v = phi / kTachyonPi;
            const double theta = std::acos((dx / r) / std::sin(phi)) / kTwoPi;
            u = dz > 0.0 ? theta : 1.0 - theta;
            radius /= kTachyonEpsilon + 8.0 * r;
            break;
        }
        case TextureKind::PlanarImage:
            u = texture.u_axis.x * dx + texture.u_axis.y * dy + texture.u_axis.z * dz;
            v = texture.v_axis.x * dx + texture.v_axis.y * dy + texture.v_axis.z * dz;
            break;
        default: {  // Volume over a 2-D image: Tachyon's VolMIPMap at w's wrapped value
            u = texture.u_axis.x * dx + texture.u_axis.y * dy + texture.u_axis.z * dz;
            v = texture.v_axis.x * dx + texture.v_axis.y * dy + texture.v_axis.z * dz;
            const double w =
                wrap(texture.w_axis.x * dx + texture.w_axis.y * dy + texture.w_axis.z * dz,
                     texture.scale.z, texture.offset.z);
            double s = larger_scale(texture.scale.x, texture.scale.y);
            if (std::fabs(texture.scale.z) > std::fabs(s)) s = texture.scale.z;
            if (!(w >= 0.0 && w <= 1.0)) return Vec3(0.0f);
            return mip_lookup(pyramid, wrap(u, texture.scale.x, texture.offset.x),
                              wrap(v, texture.scale.y, texture.offset.y), radius * std::fabs(s));
        }
    }
    radius *= std::fabs(larger_scale(texture.scale.x, texture.scale.y));
    return mip_lookup(pyramid, wrap(u, texture.scale.x, texture.offset.x),
                      wrap(v, texture.scale.y, texture.offset.y), radius);
}

}  // namespace fastrt
