// What a scene needs, decided once at load (invariant 4, docs/architecture.md): stages a scene does
// not use are never run, and --verbose prints the decisions.
#pragma once

#include <string>

#include "common/scene/render_settings.h"
#include "common/scene/scene.h"

namespace fastrt {

struct ScenePlan {
    int point_lights = 0;         // point and directional lights, and sphere lights of radius 0
    int area_lights = 0;          // rect lights and sphere lights with radius > 0
    bool soft_shadows = false;    // any area light: soft-shadow sampling exists
    bool secondary_rays = false;  // any reflective or transparent material
    int max_depth = 0;            // bounces that can matter: 0 without secondary rays
    bool embree = false;          // spheres, meshes, cylinders or rings present: Embree scene built
    int analytic_planes = 0;      // infinite planes, intersected outside Embree
    int analytic_cylinders = 0;   // infinite cylinders, intersected outside Embree
    bool adaptive_aa = false;
    bool adaptive_shadows = false;   // only meaningful when soft_shadows
    int shadow_probes = 5;           // probe rays of the adaptive shadow test
    bool hard_shadows = false;       // area lights act as points at their centres
    int spot_lights = 0;             // point/sphere lights with a cone
    int attenuated_lights = 0;       // positional lights with attenuation other than (1, 0, 0)
    bool ambient_occlusion = false;  // AO rays are traced at every shading point
    int ao_samples = 0;
    // Some used material lets shadow and AO rays through (transmit > 1e-5): those rays walk
    // the surfaces (ShadowTransmittance) instead of one occlusion query. shadow_filter is
    // the scene's mode: scale by transmit (on) or ignore such surfaces (off).
    bool transparent_shadows = false;
    bool shadow_filter = true;
    bool fog = false;            // fog on the primary ray
    int textured_materials = 0;  // used materials with a texture: looked up at their hits
    // Those whose texture filters an image through MIP levels (TEXFUNC 7-9, a 2-D TEXFUNC 10):
    // the integrator builds the images' pyramids once.
    int image_maps = 0;
    bool depth_of_field = false;  // camera rays start on a thin lens (Camera::has_lens)
    int corner_lens_samples = 1;  // lens points per pixel corner (adaptive AA with a lens)
    // Tachyon's quality level: Full and Medium light (Medium without shadow or AO rays); Low
    // and Lowest show flat colours.
    ShadingQuality quality = ShadingQuality::Full;
    bool shadow_rays = true;  // Full only; otherwise every light is seen unblocked
    TransparencyModel transparency = TransparencyModel::Vmd;
    bool raster3d = false;  // the scene's mode or some used transparent material's
    bool outline = false;   // some used material has an outline
    // Transparent surfaces shaded along a ray, when a scene limits them (else unlimited).
    int max_transparent_surfaces = ShaderMode::kUnlimitedTransparentSurfaces;
    BackgroundMode background = BackgroundMode::Solid;
    int clip_groups = 0;     // groups some material uses: their hits are tested in every query
    int clip_planes = 0;     // the planes of those groups
    int visible_lights = 0;  // lights that camera and secondary rays see (Light::visible)
    // Tachyon's SCALARVOL boxes: tested by every ray beside the accel, marched where met.
    int scalar_volumes = 0;
    // Their boxes block shadow and AO rays: Tachyon's boxes do not cast shadows, but with its
    // shadow filter on an unshadowing surface passes 1 - opacity of the light, and a volume's
    // box has opacity 1.
    bool volume_shadows = false;

    // One line per decision, for --verbose.
    std::string describe() const;
};

ScenePlan make_scene_plan(const Scene& scene, const RenderSettings& settings);

// True where a light is sampled as an area (rect, or sphere with radius > 0).
bool is_area_light(const Light& light);

}  // namespace fastrt
