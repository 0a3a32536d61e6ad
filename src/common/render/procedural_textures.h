// Tachyon's procedural texture functions (TEXFUNC 1 to 6): a colour from a surface point and
// the texture's parameters alone. Pure functions; the noise lattice is a constant table.
#pragma once

#include <cstdint>

#include "common/base/math.h"
#include "common/scene/scene.h"

namespace fastrt {

// Sides of Tachyon's noise lattice; its values are in [0, kNoiseLatticeMax).
inline constexpr int kNoiseLatticeSide = 28;
inline constexpr int kNoiseLatticeMax = 12000;

// The lattice value at (x, y, z), each in [0, kNoiseLatticeSide): Tachyon's table, filled from
// its fixed seed by its 32-bit generator, with the last plane of each axis a copy of the first.
std::int16_t noise_lattice(int x, int y, int z);

// Tachyon's Noise(): the lattice interpolated at (|x|, |y|, |z|) with its integer truncations,
// so that patterns built on it fall where Tachyon's do.
int tachyon_noise(double x, double y, double z);

// The colour of a procedural kind (texture_has_image(kind) false, kind != Volume) at world
// point p; docs/tachyon-shading.md gives each function.
Vec3 procedural_colour(const TextureMap& texture, Vec3 p);

}  // namespace fastrt
