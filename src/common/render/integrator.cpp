#include "common/render/integrator.h"

#include <cmath>
#include <limits>

#include "common/render/image_textures.h"
#include "common/render/light_sampling.h"
#include "common/render/shading_modes.h"
#include "common/render/stratified.h"
#include "common/render/texture_lookup.h"

namespace fastrt {
namespace {

// Paths whose remaining weight is below this cannot change an 8-bit pixel; they stop early
// (this bounds facing mirrors even when max_depth is huge).
constexpr float kMinPathWeight = 1.0f / 1024.0f;
// Axes of the per-vertex shuffles of the stratified light samples and AO directions (the
// samples themselves use axes 0-1 and 2-3).
constexpr std::uint32_t kLightShuffleAxis = 0x10;
constexpr std::uint32_t kAoShuffleAxis = 0x11;
// Axes of the per-vertex shift of a fully lit area light's grid at its size cap (x, then y).
constexpr std::uint32_t kLitGridShiftAxis = 0x12;
// Probes of the adaptive shadow test that let through the same fraction of light within this
// tolerance count as agreeing (one transparent sheet over the whole light gives exactly equal
// values; the tolerance only absorbs rounding of products of the same factors).
constexpr float kProbeAgreement = 1e-4f;
// A shadow ray stops just short of the light point so the light's own surface never blocks.
constexpr float kShadowRayShortening = 1.0f - 1e-4f;

// Highlights below 2^-16 of the specular colour (a twentieth of an 8-bit level even at black)
// are left out: most light directions miss a highlight, and pow is the costliest part of the
// shading.
constexpr float kHighlightFloorLog2 = -16.0f;

// cos_h below which cos_h^shininess < 2^kHighlightFloorLog2.
float highlight_cutoff(float shininess) {
    return shininess > 0.0f ? std::exp2(kHighlightFloorLog2 / shininess) : 0.0f;
}

// Blinn-Phong response to unit light direction `l` (without the light's colour). Tachyon's
// default highlight is the same half-vector form (docs/tachyon-shading.md).
template <typename S>
Vec3 blinn_phong(const S& mat, Vec3 n, Vec3 to_viewer, Vec3 l) {
    const float cos_l = glm::dot(n, l);
    if (cos_l <= 0.0f) return Vec3(0.0f);
    Vec3 f = mat.diffuse * cos_l;
    if (mat.specular != Vec3(0.0f)) {
        const Vec3 h = l + to_viewer;
        const float h_len = glm::length(h);
        if (h_len > 0.0f) {
            const float cos_h = glm::dot(n, h) / h_len;
            if (cos_h > mat.cos_h_cutoff) f += mat.specular * std::pow(cos_h, mat.shininess);
        }
    }
    return f;
}

// light.color * w * f, written so that w == 1 (no attenuation, no cone) gives today's bits.
Vec3 scaled(Vec3 color, float w, Vec3 f) {
    return w == 1.0f ? color * f : (color * w) * f;
}

// The surface as one light of `color` sees it, for a highlight that light does not tint
// (Tachyon's METAL): the highlight colour divided by the light's, so that the light's colour
// multiplying the whole response leaves the highlight as the surface has it. A channel the
// light lacks has no highlight (Tachyon would still show it; no scene of Tachyon's has one).
template <typename S>
S untinted_highlight(S surf, Vec3 color) {
    for (int c = 0; c < 3; ++c) {
        surf.specular[c] = color[c] > 0.0f ? surf.specular[c] / color[c] : 0.0f;
    }
    return surf;
}

// blinn_phong for a light of `light_color`; only a surface whose highlight the light does not
// tint takes the detour (and changes its bits).
template <typename S, typename P>
Vec3 lit_response(const S& surf, Vec3 light_color, const P& sp, Vec3 l) {
    if (surf.light_tints_highlight) return blinn_phong(surf, sp.normal, sp.to_viewer, l);
    return blinn_phong(untinted_highlight(surf, light_color), sp.normal, sp.to_viewer, l);
}

// OpenGL/Tachyon fog factor for depth z (1 = no fog); z = infinity (a miss) gives 0.
float fog_factor(const Fog& fog, float z) {
    if (!std::isfinite(z)) return 0.0f;
    float f = 1.0f;
    switch (fog.mode) {
        case FogMode::None:
            return 1.0f;
        case FogMode::Linear:
            f = (fog.end - z) / (fog.end - fog.start);
            break;
        case FogMode::Exp:
            f = std::exp(-fog.density * (z - fog.start));
            break;
        case FogMode::Exp2: {
            const float v = fog.density * (z - fog.start);
            f = std::exp(-v * v);
            break;
        }
    }
    return glm::clamp(f, 0.0f, 1.0f);
}

// Unpolarised Fresnel reflectance of a dielectric boundary; 1 under total internal reflection.
// `eta` is n_incident / n_transmitted; `cos_i` > 0.
float fresnel_dielectric(float cos_i, float eta, float& cos_t) {
    const float sin2_t = eta * eta * glm::max(0.0f, 1.0f - cos_i * cos_i);
    if (sin2_t >= 1.0f) {
        cos_t = 0.0f;
        return 1.0f;
    }
    cos_t = std::sqrt(1.0f - sin2_t);
    const float rs = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    const float rp = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return 0.5f * (rs * rs + rp * rp);
}

std::uint64_t child_vertex(std::uint64_t vertex, std::uint64_t branch) {
    return mix64(vertex * 2 + 1 + branch);
}

}  // namespace

Integrator::Integrator(const Scene& scene, const Accel& accel, const ScenePlan& plan,
                       const RenderSettings& settings)
    : scene_(scene), accel_(accel), plan_(plan), settings_(settings) {
    const DVec3 view = scene.camera.look_at - scene.camera.position;
    const double len = glm::length(view);
    view_dir_ = len > 0.0 ? Vec3(view / len) : Vec3(0.0f, 0.0f, 1.0f);
    highlight_cutoff_.reserve(scene.materials.size());
    for (const Material& m : scene.materials) {
        highlight_cutoff_.push_back(highlight_cutoff(m.shininess));
    }
    if (plan.transparent_shadows)
        transmittance_ = std::make_unique<ShadowTransmittance>(scene, accel);
    if (plan.visible_lights > 0)
        visible_lights_ = std::make_unique<VisibleLights>(scene.lights, scene.clip_groups);
    if (plan.image_maps > 0) image_pyramids_ = std::make_unique<ImagePyramids>(scene);
}

Vec3 Integrator::radiance(const Ray& ray, const PathKey& key, RayStats& stats,
                          Vec3* variance) const {
    int rays_left = kMaxSecondaryRaysPerCameraRay;
    return trace(ray, 0, 1.0f, 0, key, stats, variance, rays_left, plan_.max_transparent_surfaces,
                 0.0f);
}

int Integrator::sample_count(int samples, const PathKey& key) const {
    return key.domain == SampleDomain::PixelCorner ? samples * settings_.corner_sample_factor
                                                   : samples;
}

Vec3 Integrator::background(const Ray& ray) const {
    const BackgroundGradient& g = scene_.background_gradient;
    if (g.mode == BackgroundMode::Solid) return scene_.background;
    // SkySphere: by direction. SkyOrthoPlane: by the ray's origin (the point on the image
    // plane for primary rays; the spawn point for secondary ones), as Tachyon's
    // sky_plane_background_texture does.
    const float v = glm::dot(g.mode == BackgroundMode::SkySphere ? ray.dir : ray.origin, g.up);
    const float range = g.top_value - g.bottom_value;
    float s = range != 0.0f ? (v - g.bottom_value) / range : (v >= g.top_value ? 1.0f : 0.0f);
    s = glm::clamp(s, 0.0f, 1.0f);
    return s * g.top_color + (1.0f - s) * g.bottom_color;
}

float Integrator::fog_weight(const Ray& ray, float t) const {
    const Fog& fog = scene_.fog;
    const float z = fog.planar && std::isfinite(t) ? t * glm::dot(ray.dir, view_dir_) : t;
    return fog_factor(fog, z);
}

Vec3 Integrator::apply_fog(Vec3 color, float weight) const {
    return weight * color + (1.0f - weight) * scene_.fog.color;
}

Vec3 Integrator::trace(const Ray& ray, int depth, float path_weight, std::uint64_t vertex,
                       const PathKey& key, RayStats& stats, Vec3* variance, int& rays_left,
                       int transparent_left, float travelled) const {
    Hit hit;
    const bool hit_surface = accel_.intersect(ray, std::numeric_limits<float>::infinity(), hit);
    const float surface_t = hit_surface ? hit.t : std::numeric_limits<float>::infinity();
    VolumeBoxHit box;
    const bool meets_box =
        plan_.scalar_volumes > 0 && first_volume_box(scene_.scalar_volumes, ray, surface_t, box);
    if (visible_lights_) {
        // tachyon-nox returns a light's colour as it is: no lighting, no fog.
        Vec3 light_colour;
        if (visible_lights_->nearest(ray, meets_box ? box.t : surface_t, light_colour)) {
            return plan_.quality == ShadingQuality::Lowest ? Vec3(1.0f) : light_colour;
        }
    }
    if (meets_box) {
        return volume_radiance(ray, box, depth, path_weight, vertex, key, stats, variance,
                               rays_left, transparent_left, travelled);
    }
    if (!hit_surface) {
        if (plan_.quality == ShadingQuality::Lowest) return Vec3(0.0f);
        // Tachyon fogs the background in its radial mode only (the planar, OpenGL-style
        // mode leaves it clear), for every ray: a mirror shows the fog colour where its
        // reflection escapes.
        if (plan_.fog && !scene_.fog.planar) {
            return apply_fog(background(ray),
                             fog_weight(ray, std::numeric_limits<float>::infinity()));
        }
        return background(ray);
    }
    ++stats.shading_points;
    const Material& mat = scene_.materials[hit.material];
    if (plan_.textured_materials > 0 && mat.texture != kNoTexture) {
        // The texture stands where Tachyon's COLOR would: it tints as a vertex colour does.
        const TextureMap& texture = scene_.textures[mat.texture];
        // Tachyon's Low shader sets the path length infinite: image maps show their coarsest
        // MIP level there.
        const float optic = plan_.quality == ShadingQuality::Low
                                ? std::numeric_limits<float>::infinity()
                                : travelled + hit.t;
        hit.color *=
            texture_colour(texture, scene_.images, hit.position, optic, image_pyramids_.get());
    }
    if (plan_.quality == ShadingQuality::Low || plan_.quality == ShadingQuality::Lowest) {
        return flat_shade(mat, hit);
    }
    // Variance of this point's sampled estimates (area lights, AO) and of its children's.
    Vec3 var(0.0f);
    Vec3* const var_out = variance ? &var : nullptr;
    // Fog acts on the colour each ray returns, by that ray's own hit distance, as Tachyon's
    // shaders apply it: reflected and refracted colours are fogged along their own way, then
    // again along the parent's. Only the camera ray takes the planar (view depth) mode.
    auto finish = [&](Vec3 c) {
        const bool fogged = plan_.fog;
        const float f = !fogged      ? 1.0f
                        : depth == 0 ? fog_weight(ray, hit.t)
                                     : fog_factor(scene_.fog, hit.t);
        if (variance) *variance += (f * f) * var;
        return fogged ? apply_fog(c, f) : c;
    };

    // Both sides of every surface shade alike: orient the frame towards the viewer.
    const bool front = glm::dot(hit.geometric_normal, ray.dir) < 0.0f;
    SurfacePoint sp;
    sp.position = hit.position;
    sp.geometric_normal = front ? hit.geometric_normal : -hit.geometric_normal;
    sp.normal = front ? hit.shading_normal : -hit.shading_normal;
    sp.to_viewer = -ray.dir;

    if (mat.transmit > 0.0f && transparent_left < 1) {
        // Past TRANS_MAX_SURFACES a transparent surface is not there: the ray goes straight on
        // (and, as in Tachyon, sees the background once the depth is spent).
        // Tachyon returns what the ray finds beyond, unfogged at this surface.
        if (depth >= plan_.max_depth || rays_left <= 0) {
            if (variance) *variance += var;
            return background(ray);
        }
        --rays_left;
        const Ray r{offset_ray_origin(sp.position, -sp.geometric_normal), ray.dir};
        ++stats.secondary;
        Vec3 child_var(0.0f);
        const Vec3 c =
            trace(r, depth + 1, path_weight, child_vertex(vertex, 1), key, stats,
                  var_out ? &child_var : nullptr, rays_left, transparent_left, travelled + hit.t);
        var += child_var;
        if (variance) *variance += var;
        return c;
    }
    // Raster3D's opacity depends on the viewing angle; the other models use the material's.
    float transmit = mat.transmit;
    if (plan_.raster3d && transmit > 0.0f && (mat.raster3d || scene_.shader_mode.raster3d)) {
        transmit = 1.0f - raster3d_opacity(1.0f - transmit, glm::dot(sp.normal, ray.dir));
    }
    // TRANS_VMD weights the surface's own colour by its opacity, TRANS_ORIG does not.
    const float kd = plan_.transparency == TransparencyModel::Vmd ? 1.0f - transmit : 1.0f;

    Vec3 color(0.0f);
    if (kd > 0.0f) {
        // The vertex colour multiplies the diffuse and ambient reflectances (x 1 is exact).
        Vec3 diffuse = mat.diffuse * hit.color;
        // The outline scales all diffuse light, direct and AO, as Tachyon's shaders do.
        if (plan_.outline && mat.outline > 0.0f) {
            diffuse *= outline_factor(mat.outline, mat.outline_width, glm::dot(sp.normal, ray.dir));
        }
        const Surface surf{diffuse, mat.specular, mat.shininess, highlight_cutoff_[hit.material],
                           mat.light_tints_highlight};
        Vec3 ambient = scene_.ambient * (mat.ambient * hit.color);
        Vec3 direct_var(0.0f);
        Vec3 direct = direct_light(sp, surf, vertex, key, stats, var_out ? &direct_var : nullptr);
        if (plan_.ambient_occlusion) {
            // Tachyon's shade_ambient_occlusion: the occlusion light is added to the diffuse
            // lighting (so it is reflected by the diffuse colour) and direct light is rescaled.
            const AmbientOcclusion& ao = scene_.ambient_occlusion;
            direct *= ao.rescale_direct;
            direct_var *= ao.rescale_direct * ao.rescale_direct;
            float open_var = 0.0f;
            const Vec3 ao_light = ao.color * surf.diffuse;
            ambient += ao_light *
                       ambient_visibility(sp, vertex, key, stats, var_out ? &open_var : nullptr);
            direct_var += (ao_light * ao_light) * open_var;
        }
        // Emission is 0 for nearly every material, and x + 0 keeps x's bits.
        color += kd * (ambient + direct + mat.emission);
        var += (kd * kd) * direct_var;
    }
    if (depth >= plan_.max_depth || (mat.reflect <= 0.0f && transmit <= 0.0f)) {
        return finish(color);
    }

    // Fresnel split for dielectrics; front faces enter the medium.
    float fresnel = 0.0f;
    float cos_t = 0.0f;
    const float cos_i = glm::dot(sp.to_viewer, sp.geometric_normal);
    const float eta = front ? 1.0f / mat.ior : mat.ior;
    if (transmit > 0.0f) fresnel = fresnel_dielectric(cos_i, eta, cos_t);
    const float kr = mat.reflect + transmit * fresnel;
    const float kt = transmit * (1.0f - fresnel);

    // The budget is spent depth first in a fixed order (reflection before transmission), so
    // which branches it cuts depends only on the path: the same bits for any thread count.
    if (kr > 0.0f && path_weight * kr >= kMinPathWeight && rays_left > 0) {
        --rays_left;
        // Mirror about the shading normal, so smooth meshes reflect smoothly (as Tachyon's
        // STRI do), also where that sends the ray into the surface: Tachyon's ray then goes on
        // through it (a mirror landscape, model3.dat, shows what lies beyond), so the origin
        // is moved off the surface on the side the ray leaves by. Where the two normals agree
        // (spheres, planes, flat meshes) the ray always leaves on the front.
        const Vec3 dir = glm::normalize(glm::reflect(ray.dir, sp.normal));
        const bool leaves_front = glm::dot(dir, sp.geometric_normal) > 0.0f;
        const Ray r{offset_ray_origin(sp.position,
                                      leaves_front ? sp.geometric_normal : -sp.geometric_normal),
                    dir};
        ++stats.secondary;
        Vec3 child_var(0.0f);
        color += kr * trace(r, depth + 1, path_weight * kr, child_vertex(vertex, 0), key, stats,
                            var_out ? &child_var : nullptr, rays_left, transparent_left,
                            travelled + hit.t);
        var += (kr * kr) * child_var;
    }
    if (kt > 0.0f && path_weight * kt >= kMinPathWeight && rays_left > 0) {
        --rays_left;
        const Vec3 dir =
            glm::normalize(eta * ray.dir + (eta * cos_i - cos_t) * sp.geometric_normal);
        const Ray r{offset_ray_origin(sp.position, -sp.geometric_normal), dir};
        ++stats.secondary;
        Vec3 child_var(0.0f);
        color += kt * trace(r, depth + 1, path_weight * kt, child_vertex(vertex, 1), key, stats,
                            var_out ? &child_var : nullptr, rays_left, transparent_left - 1,
                            travelled + hit.t);
        var += (kt * kt) * child_var;
    }
    return finish(color);
}

Vec3 Integrator::volume_radiance(const Ray& ray, const VolumeBoxHit& box, int depth,
                                 float path_weight, std::uint64_t vertex, const PathKey& key,
                                 RayStats& stats, Vec3* variance, int& rays_left,
                                 int transparent_left, float travelled) const {
    ++stats.shading_points;
    if (plan_.quality == ShadingQuality::Lowest) return Vec3(1.0f);
    const ScalarVolume& volume = scene_.scalar_volumes[box.volume];
    const bool fogged = depth == 0 && plan_.fog;
    auto finish = [&](Vec3 c) { return fogged ? apply_fog(c, fog_weight(ray, box.t)) : c; };
    if (volume.values.empty()) return finish(volume.color);
    const VolumeMarch march = march_scalar_volume(volume, ray);
    Vec3 color = march.color;
    const float through = 1.0f - march.opacity;
    if (!(through > 0.0f)) return finish(color);
    if (depth >= plan_.max_depth) return finish(color + background(ray));
    if (path_weight * through < kMinPathWeight || rays_left <= 0) return finish(color);
    --rays_left;
    ++stats.secondary;
    const Ray r{ray.origin + box.t * ray.dir, ray.dir};
    Vec3 child_var(0.0f);
    color += through * trace(r, depth + 1, path_weight * through, child_vertex(vertex, 1), key,
                             stats, variance ? &child_var : nullptr, rays_left, transparent_left,
                             travelled + box.t);
    if (variance) {
        const float f = fogged ? fog_weight(ray, box.t) : 1.0f;
        *variance += (f * f * through * through) * child_var;
    }
    return finish(color);
}

Vec3 Integrator::flat_shade(const Material& mat, const Hit& hit) const {
    if (plan_.quality == ShadingQuality::Lowest) return Vec3(1.0f);
    return mat.flat_color * hit.color;
}

float Integrator::ambient_visibility(const SurfacePoint& sp, std::uint64_t vertex,
                                     const PathKey& key, RayStats& stats, float* variance) const {
    const AmbientOcclusion& ao = scene_.ambient_occlusion;
    const int n = sample_count(ao.samples, key);
    // Same vertex bits as the light samples, but axes 2 and 3 (light samples use 0 and 1),
    // so no AO number ever equals a light-sample number of the same path.
    const std::uint64_t vertex_bits = mix64(vertex) & ~0xffffffffffffull;
    const std::uint64_t shuffle =
        random_bits(settings_.seed, key, vertex_bits ^ make_dimension(0, 0, 0, kAoShuffleAxis));
    // A sum of 0/1 terms without transparent shadows: the same bits as counting them.
    float open = 0.0f;
    for (int k = 0; k < n; ++k) {
        const std::uint64_t d =
            vertex_bits ^ make_dimension(0, 0, static_cast<std::uint32_t>(k), 2);
        const float u1 = random_float(settings_.seed, key, d);
        const float u2 = random_float(settings_.seed, key, d + 1);
        const Vec3 dir = cosine_hemisphere(sp.normal, stratified_sample(k, n, u1, u2, shuffle));
        // A direction below the geometric surface (possible with interpolated normals) is
        // blocked by the surface itself.
        if (glm::dot(dir, sp.geometric_normal) <= 0.0f) continue;
        const Ray ray{offset_ray_origin(sp.position, sp.geometric_normal), dir};
        open += unblocked(ray, ao.max_distance, stats.ambient_occlusion);
    }
    const float fn = static_cast<float>(n);
    if (variance && n > 1) {
        // Variance of the mean of n 0/1 terms (an overestimate for stratified directions),
        // with the estimate pulled half a sample towards the middle so that all-open or
        // all-blocked samples do not claim certainty.
        const float p = (open + 0.5f) / (fn + 1.0f);
        *variance = p * (1.0f - p) / fn;
    }
    return open / fn;
}

float Integrator::unblocked(const Ray& ray, float t_max, std::uint64_t& rays) const {
    if (plan_.volume_shadows) {
        VolumeBoxHit box;
        if (first_volume_box(scene_.scalar_volumes, ray, t_max, box)) {
            ++rays;
            return 0.0f;
        }
    }
    if (transmittance_) return transmittance_->along(ray, t_max, rays);
    ++rays;
    return accel_.occluded(ray, t_max) ? 0.0f : 1.0f;
}

float Integrator::light_passing(const SurfacePoint& sp, Vec3 target, RayStats& stats) const {
    if (!plan_.shadow_rays) return 1.0f;  // Medium quality: lights are never blocked
    const Vec3 to_target = target - sp.position;
    const float dist = glm::length(to_target);
    if (!(dist > 0.0f)) return 1.0f;
    const Vec3 dir = to_target / dist;
    const Ray ray{offset_ray_origin(sp.position, side_towards(sp.geometric_normal, dir)), dir};
    return unblocked(ray, dist * kShadowRayShortening, stats.shadow);
}

Vec3 Integrator::direct_light(const SurfacePoint& sp, const Surface& surf, std::uint64_t vertex,
                              const PathKey& key, RayStats& stats, Vec3* variance) const {
    Vec3 sum(0.0f);
    for (std::uint32_t i = 0; i < scene_.lights.size(); ++i) {
        const Light& light = scene_.lights[i];
        if (!shines_on(light, sp.position)) continue;  // behind a one-sided light: no rays
        if (is_area_light(light) && !settings_.hard_shadows) {
            sum += area_light(light, i, sp, surf, vertex, key, stats, variance);
            continue;
        }
        if (light.type == LightType::Directional) {
            const Vec3 l = -light.direction;
            if (glm::dot(sp.normal, l) <= 0.0f) continue;
            float passed = 1.0f;  // Medium quality: no shadow ray
            if (plan_.shadow_rays) {
                const Ray ray{offset_ray_origin(sp.position, side_towards(sp.geometric_normal, l)),
                              l};
                passed = unblocked(ray, std::numeric_limits<float>::infinity(), stats.shadow);
                if (!(passed > 0.0f)) continue;
            }
            sum += scaled(light.color, passed, lit_response(surf, light.color, sp, l));
            continue;
        }
        // Point light, a sphere light of radius 0, or (hard_shadows) an area light acting as
        // a point at its centre.
        const Vec3 center = light_center(light);
        const Vec3 to_light = center - sp.position;
        const float dist = glm::length(to_light);
        if (!(dist > 0.0f)) continue;
        const Vec3 l = to_light / dist;
        if (glm::dot(sp.normal, l) <= 0.0f) continue;
        const float w = spot_factor(light, sp.position) * light_attenuation(light, dist);
        if (!(w > 0.0f)) continue;  // outside the cone: no shadow ray
        const float passed = light_passing(sp, center, stats);
        if (!(passed > 0.0f)) continue;
        sum += scaled(light.color, w * passed, lit_response(surf, light.color, sp, l));
    }
    return sum;
}

Vec3 Integrator::area_light(const Light& light, std::uint32_t light_index, const SurfacePoint& sp,
                            const Surface& surf, std::uint64_t vertex, const PathKey& key,
                            RayStats& stats, Vec3* variance) const {
    // A spotlight's cone is judged from the light's centre: one factor for the whole light.
    const float spot = spot_factor(light, sp.position);
    if (!(spot > 0.0f)) return Vec3(0.0f);
    const bool attenuated = has_attenuation(light);
    const int n = sample_count(settings_.shadow_samples, key);
    const std::uint64_t vertex_bits = mix64(vertex) & ~0xffffffffffffull;
    const std::uint64_t shuffle = random_bits(
        settings_.seed, key, vertex_bits ^ make_dimension(0, light_index, 0, kLightShuffleAxis));
    auto sample_point = [&](int k) {
        const std::uint64_t d = vertex_bits ^ make_dimension(0, light_index, k, 0);
        const float u1 = random_float(settings_.seed, key, d);
        const float u2 = random_float(settings_.seed, key, d + 1);
        return sample_light_point(light, sp.position, stratified_sample(k, n, u1, u2, shuffle));
    };
    // Attenuation is by the distance to each sample point.
    const Surface seen = surf.light_tints_highlight ? surf : untinted_highlight(surf, light.color);
    auto response = [&](Vec3 q) {
        const Vec3 d = q - sp.position;
        const float len = glm::length(d);
        if (!(len > 0.0f)) return Vec3(0.0f);
        const Vec3 f = blinn_phong(seen, sp.normal, sp.to_viewer, d / len);
        return attenuated ? light_attenuation(light, len) * f : f;
    };

    if (plan_.adaptive_shadows) {
        // Corners behind the surface carry no light whatever their visibility, so only the
        // corners in front vote; a light wholly behind the surface cannot light it. (Else the
        // surface itself would "block" those corners and every point where the light crosses
        // the horizon would look like a penumbra.)
        // A probe sees a fraction of the light (0 or 1 without transparent shadows); the probes
        // agree when those fractions are equal, as under one transparent sheet.
        int in_front = 0;
        float least = 1.0f;
        float most = 0.0f;
        float passed_sum = 0.0f;
        std::array<Vec3, 9> probes;
        const int probe_count = light_probes(light, sp.position, settings_.shadow_probes, probes);
        for (int k = 0; k < probe_count; ++k) {
            const Vec3& c = probes[k];
            if (glm::dot(sp.geometric_normal, c - sp.position) <= 0.0f) continue;
            ++in_front;
            const float passed = light_passing(sp, c, stats);
            least = glm::min(least, passed);
            most = glm::max(most, passed);
            passed_sum += passed;
        }
        if (!(most > 0.0f)) return Vec3(0.0f);
        if (most - least <= kProbeAgreement) {
            // Fully lit: average the response over a grid of fixed points on the light
            // without tracing any ray (no noise, which would make neighbouring corners differ
            // and trigger needless refinement); a grid rather than the 4 corners keeps
            // highlights from breaking into rings (the paper's Fig. 3). Close to the light the
            // grid is finer (lit_grid), or its points would show on the surface as spots.
            const LitGrid grid = lit_grid(light, sp.position, settings_.shadow_samples);
            Vec2 shift(0.5f);
            if (grid.shifted) {
                const std::uint64_t d =
                    vertex_bits ^ make_dimension(0, light_index, 0, kLitGridShiftAxis);
                shift = Vec2(random_float(settings_.seed, key, d),
                             random_float(settings_.seed, key, d + 1));
            }
            const auto cols = static_cast<float>(grid.cols);
            const auto rows = static_cast<float>(grid.rows);
            Vec3 sum(0.0f);
            for (int j = 0; j < grid.rows; ++j) {
                for (int i = 0; i < grid.cols; ++i) {
                    const Vec2 u((static_cast<float>(i) + shift.x) / cols,
                                 (static_cast<float>(j) + shift.y) / rows);
                    sum += response(sample_light_point(light, sp.position, u));
                }
            }
            const int m = grid.cols * grid.rows;
            // Under a uniform filter every point of the light passes the same fraction.
            const float passed = passed_sum / static_cast<float>(in_front);
            const float scale = passed == 1.0f ? spot : spot * passed;
            return scale * (light.color * sum / static_cast<float>(m));
        }
        // Mixed: the corner rays only decided that sampling is needed; they are not counted.
    }
    Vec3 sum(0.0f);
    Vec3 sum_sq(0.0f);
    Vec3 sum_unoccluded(0.0f);
    float lit = 0.0f;  // the visible fraction's numerator: a count without transparency
    for (int k = 0; k < n; ++k) {
        const Vec3 q = sample_point(k);
        const Vec3 f = response(q);
        if (f == Vec3(0.0f)) continue;  // behind the surface: no ray needed
        sum_unoccluded += f;
        const float passed = light_passing(sp, q, stats);
        if (passed > 0.0f) {
            const Vec3 g = passed * f;  // exactly f when nothing transparent lies between
            sum += g;
            sum_sq += g * g;
            lit += passed;
        }
    }
    if (variance && n > 1) {
        // Variance of the mean of the n terms (an overestimate for stratified samples). A
        // sampled light whose samples all agree (all blocked, say, where the probes saw some
        // light) still has uncertain visibility: the visible fraction's variance, with the
        // estimate pulled half a sample towards the middle, is the floor.
        const float fn = static_cast<float>(n);
        const Vec3 mean = sum / fn;
        const Vec3 s2 = glm::max(Vec3(0.0f), (sum_sq - fn * mean * mean) / (fn - 1.0f));
        const float p = (lit + 0.5f) / (fn + 1.0f);
        const Vec3 f_mean = sum_unoccluded / fn;
        const Vec3 floor = (p * (1.0f - p)) * (f_mean * f_mean);
        const Vec3 scale = spot * light.color;
        *variance += scale * scale * glm::max(s2, floor) / fn;
    }
    return spot * (light.color * sum / static_cast<float>(n));
}

}  // namespace fastrt
