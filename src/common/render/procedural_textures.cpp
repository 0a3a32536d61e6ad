#include "common/render/procedural_textures.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

#include "common/base/random.h"

namespace fastrt {

namespace {

// Tachyon computes in double and converts with C casts; on x86 a value a cast cannot hold
// (NaN, infinity, out of range) becomes the type's lowest value. These reproduce that without
// undefined behaviour, so that a SCALE of 0 or a point at the axis colours as in tachyon-nox.
std::int32_t to_int32(double v) {
    if (v >= -2147483648.0 && v < 2147483648.0) return static_cast<std::int32_t>(v);
    return std::numeric_limits<std::int32_t>::min();
}

std::int64_t to_int64(double v) {
    if (v >= -9223372036854775808.0 && v < 9223372036854775808.0) {
        return static_cast<std::int64_t>(v);
    }
    return std::numeric_limits<std::int64_t>::min();
}

constexpr std::size_t kLatticeCells =
    std::size_t{kNoiseLatticeSide} * kNoiseLatticeSide * kNoiseLatticeSide;

std::size_t lattice_index(std::size_t x, std::size_t y, std::size_t z) {
    return (x * kNoiseLatticeSide + y) * kNoiseLatticeSide + z;
}

using Lattice = std::array<std::int16_t, kLatticeCells>;

Lattice make_lattice() {
    Lattice table{};
    // Tachyon's seed and multiplicative generator (x <- 1099087573 x mod 2^32), one draw per
    // cell in x, y, z order; a cell on a last plane then takes its first-plane twin's value
    // (the draw is made all the same, so the sequence matches).
    std::uint32_t state = 1234567u;
    const std::size_t last = kNoiseLatticeSide - 1;
    for (std::size_t x = 0; x <= last; ++x) {
        for (std::size_t y = 0; y <= last; ++y) {
            for (std::size_t z = 0; z <= last; ++z) {
                state *= 1099087573u;
                const double unit = static_cast<double>(state) / 4294967296.0;
                table[lattice_index(x, y, z)] =
                    static_cast<std::int16_t>(unit * static_cast<double>(kNoiseLatticeMax));
                table[lattice_index(x, y, z)] =
                    table[lattice_index(x == last ? 0 : x, y == last ? 0 : y, z == last ? 0 : z)];
            }
        }
    }
    return table;
}

const Lattice& lattice() {
    static const Lattice table = make_lattice();
    return table;
}

// Tachyon indexes one past a lattice side at its last cells: along y or z that reads the next
// row or plane of the flat table (as C's layout does), past the table's end it reads other
// memory, here taken as 0.
int lattice_at(std::size_t flat) {
    return flat < kLatticeCells ? lattice()[flat] : 0;
}

// Linear interpolation as Tachyon writes it: the step scaled in double, truncated to int.
int lerp_truncated(int a, int b, double t) {
    return to_int32(static_cast<double>(b - a) * t) + a;
}

Vec3 to_colour(double r, double g, double b) {
    return Vec3(static_cast<float>(r), static_cast<float>(g), static_cast<float>(b));
}

// Tachyon's two checker colours: orange on odd cells, blue on even ones.
Vec3 checker_pair(bool odd) {
    return odd ? to_colour(1.0, 0.2, 0.0) : to_colour(0.0, 0.2, 1.0);
}

Vec3 checker(const TextureMap& t, Vec3 p) {
    auto cell = [](float h, float c) {
        const double d = static_cast<double>(h) - static_cast<double>(c);
        return to_int64(std::fabs(d) * 3.0 + 0.5) % 2;
    };
    const std::int64_t sum = cell(p.x, t.center.x) + cell(p.y, t.center.y) + cell(p.z, t.center.z);
    return checker_pair(sum % 2 == 1);
}

// Tachyon draws a fresh C-library rand() at every shading, so its grain differs from run to
// run; here the draw is a hash of the hit point: the same distribution, reproducible.
Vec3 grit(const TextureMap& t, Vec3 p) {
    const Vec3 d = p - Vec3(t.center);
    std::uint32_t bits[3];
    std::memcpy(bits, &d.x, sizeof(float));
    std::memcpy(bits + 1, &d.y, sizeof(float));
    std::memcpy(bits + 2, &d.z, sizeof(float));
    const std::uint64_t h =
        mix64(mix64(mix64(bits[0]) ^ bits[1]) ^ (static_cast<std::uint64_t>(bits[2]) << 17));
    const double rnum = static_cast<double>(h % 4096u);
    const double f = rnum * (0.2 / 4096.0) + 0.8;
    return to_colour(t.color.x * f, t.color.y * f, t.color.z * f);
}

// Tachyon's marble takes the world point itself; fastrt's takes it relative to CENTER, which
// the Tachyon reader sets to 0 (the renderer's points are camera-relative, its centres too).
Vec3 marble(const TextureMap& t, Vec3 p) {
    const double x = static_cast<double>(p.x) - t.center.x;
    const double y = static_cast<double>(p.y) - t.center.y;
    const double z = static_cast<double>(p.z) - t.center.z;
    double d = x + 0.0006 * tachyon_noise(x, y, z);
    d *= to_int32(d) % 25;
    // tachyon-nox's build folds Tachyon's 20 * (trunc(d) * 0.05) into trunc(d).
    const double band = std::fabs(d - 10.0 - static_cast<double>(to_int32(d)));
    const double i = band > 10.0 ? 1.0 : 0.1 * band;
    return to_colour((1.0 + std::sin(i * 6.28)) * 0.5, (1.0 + std::sin(i * 16.28)) * 0.5,
                     (1.0 + std::cos(i * 30.28)) * 0.5);
}

// Rings about the axis through CENTER along y, in units of SCALE, wobbled by the angle.
Vec3 wood(const TextureMap& t, Vec3 p) {
    const double x = (static_cast<double>(p.x) - t.center.x) / t.scale.x;
    const double y = (static_cast<double>(p.y) - t.center.y) / t.scale.y;
    const double z = (static_cast<double>(p.z) - t.center.z) / t.scale.z;
    const double radius = std::sqrt(x * x + z * z);
    // Tachyon takes pi/2 (as 3.1415926 / 2) where z is 0; NaN goes the same way in its build.
    const double angle = z != 0.0 ? 20.0 * std::atan(x / z) : 31.415926;
    const double wobbled = radius + 0.5 + 3.0 * std::sin(angle + y * (1.0 / 150.0));
    const int grain = to_int32(wobbled) % 60;
    return grain < 40 ? to_colour(0.8, 1.0, 0.2) : Vec3(0.0f);
}

Vec3 gradient(const TextureMap& t, Vec3 p) {
    const int n =
        tachyon_noise(static_cast<double>(p.x) - t.center.x, static_cast<double>(p.y) - t.center.y,
                      static_cast<double>(p.z) - t.center.z);
    // The noise is an integer: any positive value saturates.
    const double f = n < 1 ? 0.01 : 1.0;
    return to_colour(t.color.x * f, t.color.y * f, t.color.z * f);
}

// Checks in angle about the z axis through CENTER (18 a turn) and along it (10 a unit).
Vec3 cylindrical_checker(const TextureMap& t, Vec3 p) {
    const double x = static_cast<double>(p.x) - t.center.x;
    const double y = static_cast<double>(p.y) - t.center.y;
    const double z = static_cast<double>(p.z) - t.center.z;
    constexpr double kInverseTwoPi = 0.1591549430204534;  // 1 / 6.2831853, Tachyon's TWOPI
    const double turn = std::acos(x / std::sqrt(x * x + y * y)) * kInverseTwoPi;
    const double u = y < 0.0 ? 1.0 - turn : turn;
    const std::int64_t sum = to_int64(std::fabs(u) * 18.0) + to_int64(std::fabs(z) * 10.0);
    return checker_pair((sum & 1) == 1);
}

}  // namespace

std::int16_t noise_lattice(int x, int y, int z) {
    return lattice()[lattice_index(static_cast<std::size_t>(x), static_cast<std::size_t>(y),
                                   static_cast<std::size_t>(z))];
}

int tachyon_noise(double x, double y, double z) {
    x = std::fabs(x);
    y = std::fabs(y);
    z = std::fabs(z);
    const std::int32_t tx = to_int32(x);
    const std::int32_t ty = to_int32(y);
    const std::int32_t tz = to_int32(z);
    // Tachyon keeps the indices in unsigned bytes: the modulus is taken unsigned.
    const std::size_t ix = static_cast<std::uint32_t>(tx) % kNoiseLatticeSide;
    const std::size_t iy = static_cast<std::uint32_t>(ty) % kNoiseLatticeSide;
    const std::size_t iz = static_cast<std::uint32_t>(tz) % kNoiseLatticeSide;
    const double ox = x - static_cast<double>(tx);
    const double oy = y - static_cast<double>(ty);
    const double oz = z - static_cast<double>(tz);
    auto at = [](std::size_t a, std::size_t b, std::size_t c) {
        return lattice_at(lattice_index(a, b, c));
    };
    const int p00 = lerp_truncated(at(ix, iy, iz), at(ix + 1, iy, iz), ox);
    const int p01 = lerp_truncated(at(ix, iy, iz + 1), at(ix + 1, iy, iz + 1), ox);
    const int p10 = lerp_truncated(at(ix, iy + 1, iz), at(ix + 1, iy + 1, iz), ox);
    const int p11 = lerp_truncated(at(ix, iy + 1, iz + 1), at(ix + 1, iy + 1, iz + 1), ox);
    const int p0 = lerp_truncated(p00, p10, oy);
    const int p1 = lerp_truncated(p01, p11, oy);
    return lerp_truncated(p0, p1, oz);
}

Vec3 procedural_colour(const TextureMap& texture, Vec3 p) {
    switch (texture.kind) {
        case TextureKind::Checker:
            return checker(texture, p);
        case TextureKind::Grit:
            return grit(texture, p);
        case TextureKind::Marble:
            return marble(texture, p);
        case TextureKind::Wood:
            return wood(texture, p);
        case TextureKind::Gradient:
            return gradient(texture, p);
        case TextureKind::CylindricalChecker:
            return cylindrical_checker(texture, p);
        default:
            break;
    }
    return Vec3(1.0f);
}

}  // namespace fastrt
