// Points on area lights as seen from a shading point: the probes the adaptive shadow test
// aims at, and uniformly distributed sample points; plus the factors every positional light
// applies (distance attenuation, spotlight cone) and the sampling helpers they share.
#pragma once

#include <array>

#include "common/base/math.h"
#include "common/scene/scene.h"

namespace fastrt {

// Rect: the parallelogram's 4 corners. Sphere: the sphere's silhouette as seen from `p` is
// approximated by the disk through its centre facing `p`; its corners are 4 points on the
// rim along an orthonormal basis of that disk.
std::array<Vec3, 4> light_corners(const Light& light, Vec3 p);

// The adaptive shadow test's probe points: `count` = 4 (the corners), 5 (corners and centre)
// or 9 (rect: a 3x3 grid over the parallelogram; sphere: 8 rim points and the centre).
// Writes them to `out` and returns how many it wrote.
int light_probes(const Light& light, Vec3 p, int count, std::array<Vec3, 9>& out);

// The grid of points a fully lit area light is averaged over from `p` (no ray is traced):
// `cols` x `rows` cells of the unit square that sample_light_point maps onto the light, one
// point per cell. Far from the light it is the grid of `samples` strata (stratified_rows);
// closer than a cell's size it is finer, cells no larger than p's distance to the light
// along either edge (rect) or across the facing disk (sphere: p's distance to its centre, so
// rarely finer), at most kMaxLitGridSide a side. Fixed
// points spaced much wider than that distance print the grid onto the surface as one bright
// spot over each point; at a spacing below the distance the ripple of the average over such a
// grid is under 0.2% of it. `shifted`: the cap was reached, so the grid must be moved by a
// random offset per shading point (noise) rather than left at the cell centres.
struct LitGrid {
    int cols = 1;
    int rows = 1;
    bool shifted = false;
};
inline constexpr int kMaxLitGridSide = 32;
LitGrid lit_grid(const Light& light, Vec3 p, int samples);

// A point on the light for `u` in [0,1)^2: uniform over the parallelogram, or uniform over
// the sphere's facing disk (concentric mapping, so strata stay compact).
Vec3 sample_light_point(const Light& light, Vec3 p, Vec2 u);

// Where a light acts from when it is treated as a point (hard_shadows, spot cones): the
// position (point, sphere) or the centre of the parallelogram (rect).
Vec3 light_center(const Light& light);

// False where `light` is a one-sided rect light (Light::two_sided) and `p` lies on or behind
// its plane, the side away from cross(edge_u, edge_v): that light gives p nothing.
bool shines_on(const Light& light, Vec3 p);

// True where `attenuation` is the default (1, 0, 0): no falloff, and no division is done.
bool has_attenuation(const Light& light);

// 1 / (c + l*d + q*d^2) for a point at distance d from the light (Tachyon's and OpenGL's
// formula); exactly 1 without attenuation. Directional lights never attenuate.
float light_attenuation(const Light& light, float d);

// A spotlight's cone factor for shading point `p`, from the angle between `direction` and the
// ray from the light's centre to p: 1 within spot_falloff_start_deg, 0 beyond
// spot_falloff_end_deg, linear in the angle between (as Tachyon's light_spotlight_falloff).
// Exactly 1 for lights that are not spotlights.
float spot_factor(const Light& light, Vec3 p);

// Unit vectors u, v with (u, v, w) orthonormal; robust for any unit w (Duff et al. 2017).
void orthonormal_basis(Vec3 w, Vec3& u, Vec3& v);

// Maps [0,1)^2 onto the unit disk keeping neighbouring strata neighbours (Shirley-Chiu).
Vec2 concentric_disk(Vec2 u);

// A cosine-distributed direction about unit `n` for `u` in [0,1)^2 (Malley's method over the
// concentric disk).
Vec3 cosine_hemisphere(Vec3 n, Vec2 u);

}  // namespace fastrt
