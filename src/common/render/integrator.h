// Whitted-style radiance: direct light from every light with shadow rays (adaptive or sampled
// soft shadows for area lights, or one ray to the centre with hard_shadows), with attenuation
// and spotlight cones, mirror reflection and Fresnel-weighted refraction up to the plan's
// depth, plus an ambient term (optionally with ambient occlusion), a background gradient for
// rays that miss, and depth fog on the primary ray; Tachyon's quality levels, transparency
// models and outline (scene.shader_mode) select and modify these stages. Pure: no threads, no
// global state.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/base/random.h"
#include "common/render/accel.h"
#include "common/render/image_textures.h"
#include "common/render/scalar_volume.h"
#include "common/render/scene_plan.h"
#include "common/render/shadow_transmittance.h"
#include "common/render/visible_lights.h"
#include "common/scene/render_settings.h"
#include "common/scene/scene.h"
#include "common/tile/ray_stats.h"

namespace fastrt {

// The most reflection and refraction rays one camera ray may spawn, over its whole tree.
// Where path weights do not fall (a surface that both reflects and transmits fully), the tree
// would double at every bounce up to max_depth 64; beyond the budget further branches are not
// traced (they add nothing). Ordinary scenes stay far below it (max_depth 5: at most 62).
inline constexpr int kMaxSecondaryRaysPerCameraRay = 4096;

class Integrator {
  public:
    Integrator(const Scene& scene, const Accel& accel, const ScenePlan& plan,
               const RenderSettings& settings);

    // Radiance arriving along a primary ray. `key` seeds every random decision on the path.
    // With `variance`, also adds the estimated variance (per channel) of the result's sampled
    // parts: area-light samples and AO directions, through reflections and refractions.
    Vec3 radiance(const Ray& ray, const PathKey& key, RayStats& stats,
                  Vec3* variance = nullptr) const;

  private:
    // Shading frame at a hit, oriented towards the viewer.
    struct SurfacePoint {
        Vec3 position;
        Vec3 normal;            // shading normal, facing the incoming ray's origin
        Vec3 geometric_normal;  // geometric normal, same side as `normal`
        Vec3 to_viewer;
    };

    // The reflectances at one hit: the material's, times the hit's vertex colour.
    struct Surface {
        Vec3 diffuse;
        Vec3 specular;
        float shininess;
        float cos_h_cutoff;                 // no highlight where cos(n, h) is at or below this
        bool light_tints_highlight = true;  // Material::light_tints_highlight
    };

    // `rays_left`: what is left of the camera ray's kMaxSecondaryRaysPerCameraRay.
    // `transparent_left`: transparent surfaces this ray may still shade (Tachyon's
    // TRANS_MAX_SURFACES); past them a transparent surface is passed through unshaded.
    // `travelled`: the path length from the camera to the ray's origin (image maps' MIP level).
    Vec3 trace(const Ray& ray, int depth, float path_weight, std::uint64_t vertex,
               const PathKey& key, RayStats& stats, Vec3* variance, int& rays_left,
               int transparent_left, float travelled) const;
    // A ray whose first meeting is a scalar volume's box: the march's colour plus, through the
    // rest of its opacity, what a ray continued from the box face sees (Tachyon's transmission
    // ray; at the depth limit the background, unweighted, as Tachyon returns it).
    Vec3 volume_radiance(const Ray& ray, const VolumeBoxHit& box, int depth, float path_weight,
                         std::uint64_t vertex, const PathKey& key, RayStats& stats, Vec3* variance,
                         int& rays_left, int transparent_left, float travelled) const;
    // The Low and Lowest quality levels' colour of a hit.
    Vec3 flat_shade(const Material& mat, const Hit& hit) const;
    Vec3 direct_light(const SurfacePoint& sp, const Surface& surf, std::uint64_t vertex,
                      const PathKey& key, RayStats& stats, Vec3* variance) const;
    Vec3 area_light(const Light& light, std::uint32_t light_index, const SurfacePoint& sp,
                    const Surface& surf, std::uint64_t vertex, const PathKey& key, RayStats& stats,
                    Vec3* variance) const;
    // Pixel corners take corner_sample_factor times the samples of other paths.
    int sample_count(int samples, const PathKey& key) const;
    // The fraction of light in [0, 1] reaching `sp` from `target`: 0 or 1 unless the plan has
    // transparent_shadows.
    float light_passing(const SurfacePoint& sp, Vec3 target, RayStats& stats) const;
    // The same along `ray` with t in (0, t_max), counting the rays it traces in `rays`.
    float unblocked(const Ray& ray, float t_max, std::uint64_t& rays) const;
    // Fraction of the cosine-weighted hemisphere around the shading normal that is open
    // (transparent surfaces letting part of it through).
    float ambient_visibility(const SurfacePoint& sp, std::uint64_t vertex, const PathKey& key,
                             RayStats& stats, float* variance) const;
    Vec3 background(const Ray& ray) const;
    float fog_weight(const Ray& ray, float t) const;  // 1 = no fog
    Vec3 apply_fog(Vec3 color, float weight) const;   // mixes towards the fog colour

    const Scene& scene_;
    const Accel& accel_;
    const ScenePlan& plan_;
    RenderSettings settings_;
    Vec3 view_dir_;                        // unit camera view direction (planar fog depth)
    std::vector<float> highlight_cutoff_;  // per material: highlight_cutoff(shininess)
    std::unique_ptr<ShadowTransmittance> transmittance_;  // only with plan.transparent_shadows
    std::unique_ptr<VisibleLights> visible_lights_;       // only with plan.visible_lights
    std::unique_ptr<ImagePyramids> image_pyramids_;       // only with plan.image_maps
};

}  // namespace fastrt
