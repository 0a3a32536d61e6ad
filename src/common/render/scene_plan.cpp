#include "common/render/scene_plan.h"

#include <sstream>

#include "common/render/adaptive_sampler.h"
#include "common/render/image_textures.h"
#include "common/render/light_sampling.h"
#include "common/render/shadow_transmittance.h"

namespace fastrt {

bool is_area_light(const Light& light) {
    return light.type == LightType::Rect ||
           (light.type == LightType::Sphere && light.radius > 0.0f);
}

ScenePlan make_scene_plan(const Scene& scene, const RenderSettings& settings) {
    ScenePlan plan;
    for (const Light& light : scene.lights) {
        if (is_area_light(light)) {
            ++plan.area_lights;
        } else {
            ++plan.point_lights;
        }
    }
    plan.hard_shadows = settings.hard_shadows;
    for (const Light& light : scene.lights) {
        if (light.has_visible_surface()) ++plan.visible_lights;
    }
    plan.soft_shadows = plan.area_lights > 0 && !settings.hard_shadows;
    for (const Light& light : scene.lights) {
        if (light.is_spot() && light.type != LightType::Directional &&
            light.type != LightType::Rect)
            ++plan.spot_lights;
        if (has_attenuation(light)) ++plan.attenuated_lights;
    }
    const ShaderMode& mode = scene.shader_mode;
    plan.quality = mode.quality;
    const bool lit = mode.quality == ShadingQuality::Full || mode.quality == ShadingQuality::Medium;
    plan.shadow_rays = mode.quality == ShadingQuality::Full;
    plan.transparency = mode.transparency;
    plan.max_transparent_surfaces = mode.max_transparent_surfaces;
    plan.ambient_occlusion = scene.ambient_occlusion.enabled() && plan.shadow_rays;
    plan.ao_samples = plan.ambient_occlusion ? scene.ambient_occlusion.samples : 0;
    plan.fog = scene.fog.mode != FogMode::None && lit;
    plan.depth_of_field = scene.camera.has_lens();
    plan.corner_lens_samples =
        plan.depth_of_field ? AdaptiveSampler::corner_lens_samples(settings) : 1;
    plan.background = scene.background_gradient.mode;

    // Only materials that some object uses can spawn secondary rays.
    std::vector<bool> used(scene.materials.size(), false);
    for (const Sphere& s : scene.spheres) used[s.material] = true;
    for (const Plane& p : scene.planes) used[p.material] = true;
    for (const Mesh& m : scene.meshes) used[m.material] = true;
    for (const Cylinder& c : scene.cylinders) used[c.material] = true;
    for (const InfiniteCylinder& c : scene.infinite_cylinders) used[c.material] = true;
    for (const Ring& r : scene.rings) used[r.material] = true;
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const Material& m = scene.materials[i];
        // Textures colour the flat shades of Low too.
        if (used[i] && m.texture != kNoTexture) {
            ++plan.textured_materials;
            if (texture_uses_pyramid(scene.textures[m.texture], scene.images)) ++plan.image_maps;
        }
        if (!used[i] || !lit) continue;
        if (m.reflect > 0.0f || m.transmit > 0.0f) plan.secondary_rays = true;
        if (m.transmit > 0.0f && (mode.raster3d || m.raster3d)) plan.raster3d = true;
        if (m.outline > 0.0f) plan.outline = true;
        if (plan.shadow_rays && passes_shadow_rays(m)) plan.transparent_shadows = true;
    }
    plan.shadow_filter = scene.shader_mode.shadow_filter;
    plan.scalar_volumes = static_cast<int>(scene.scalar_volumes.size());
    plan.volume_shadows =
        plan.scalar_volumes > 0 && plan.shadow_rays && scene.shader_mode.shadow_filter;
    // A volume lets what lies behind it through by a ray continued from its box.
    plan.max_depth = plan.secondary_rays || plan.scalar_volumes > 0 ? settings.max_depth : 0;
    plan.embree = !scene.spheres.empty() || !scene.meshes.empty() || !scene.cylinders.empty() ||
                  !scene.rings.empty();
    plan.analytic_planes = static_cast<int>(scene.planes.size());
    plan.analytic_cylinders = static_cast<int>(scene.infinite_cylinders.size());
    plan.adaptive_aa = settings.adaptive_aa;
    plan.adaptive_shadows = settings.adaptive_shadows && plan.soft_shadows;
    plan.shadow_probes = settings.shadow_probes;
    std::vector<bool> clipping(scene.clip_groups.size(), false);
    for (const Material& m : scene.materials) {
        if (m.clip_group != kNoClipGroup) clipping[m.clip_group] = true;
    }
    for (std::size_t g = 0; g < clipping.size(); ++g) {
        if (!clipping[g]) continue;
        ++plan.clip_groups;
        plan.clip_planes += static_cast<int>(scene.clip_groups[g].planes.size());
    }
    return plan;
}

std::string ScenePlan::describe() const {
    std::ostringstream out;
    out << "plan: primary rays: "
        << (adaptive_aa ? "adaptive (pixel-corner grid, refinement over threshold)"
                        : "jittered samples in every pixel")
        << "\n";
    out << "plan: lights: " << point_lights << " point/directional ("
        << (shadow_rays ? "1 shadow ray each" : "unshadowed") << "), " << area_lights << " area\n";
    if (!shadow_rays) {
        out << "plan: shadows: off (shading quality below full: no shadow rays)\n";
    } else if (soft_shadows) {
        out << "plan: soft shadows: "
            << (adaptive_shadows ? "adaptive (" + std::to_string(shadow_probes) +
                                       " probe rays, sampled when mixed)"
                                 : std::string("sampled at every shading point"))
            << "\n";
    } else if (hard_shadows && area_lights > 0) {
        out << "plan: soft shadows: off (hard_shadows: " << area_lights
            << " area light(s) act as points at their centres, 1 shadow ray each; "
               "--soft-shadows samples them)\n";
    } else {
        out << "plan: soft shadows: off (no area lights)\n";
    }
    if (spot_lights > 0) out << "plan: spotlights: " << spot_lights << "\n";
    if (visible_lights > 0) {
        out << "plan: visible lights: " << visible_lights
            << " ball(s) or rect(s) of the light's colour, seen by camera and secondary rays"
               " only\n";
    }
    if (attenuated_lights > 0) {
        out << "plan: distance attenuation: " << attenuated_lights << " light(s)\n";
    }
    if (ambient_occlusion) {
        out << "plan: ambient occlusion: " << ao_samples << " rays per shading point\n";
    } else {
        out << "plan: ambient occlusion: off\n";
    }
    if (transparent_shadows) {
        out << "plan: transparent shadows: "
            << (shadow_filter ? "shadow and AO rays are scaled by each transparent surface"
                              : "off (transparent surfaces cast no shadow)")
            << "\n";
    }
    if (fog) out << "plan: fog: on every ray, by its own hit distance\n";
    if (textured_materials > 0) {
        out << "plan: textures: " << textured_materials
            << " textured material(s), looked up at each of their hits\n";
    }
    if (image_maps > 0) {
        out << "plan: image maps: " << image_maps
            << " material(s) filter an image through MIP levels by path length\n";
    }
    if (depth_of_field) {
        out << "plan: depth of field: thin lens"
            << (adaptive_aa ? ", " + std::to_string(corner_lens_samples) + " lens points per corner"
                            : std::string())
            << "\n";
    }
    if (clip_groups > 0) {
        out << "plan: clip groups: " << clip_groups << " (" << clip_planes
            << " plane(s)), clipped hits skipped in every query\n";
    }
    if (scalar_volumes > 0) {
        out << "plan: scalar volumes: " << scalar_volumes
            << " box(es) tested by every ray, marched where met"
            << (volume_shadows ? ", blocking shadow and AO rays" : "") << "\n";
    }
    static constexpr const char* kQuality[] = {
        "full", "medium (lighting without shadow or ambient-occlusion rays)",
        "low (flat colours: no lighting, no secondary rays)",
        "lowest (white where a ray hits, black elsewhere)"};
    if (quality != ShadingQuality::Full) {
        out << "plan: shading quality: " << kQuality[static_cast<int>(quality)] << "\n";
    }
    const bool limited = max_transparent_surfaces != ShaderMode::kUnlimitedTransparentSurfaces;
    if (secondary_rays && (transparency != TransparencyModel::Vmd || raster3d || limited)) {
        out << "plan: transparency: "
            << (transparency == TransparencyModel::Vmd ? "VMD (surface colour scaled by opacity)"
                                                       : "Tachyon (surface colour not scaled)")
            << (raster3d ? ", Raster3D angle-dependent opacity" : "");
        if (limited) {
            out << ", at most " << max_transparent_surfaces << " transparent surface(s) a ray";
        }
        out << "\n";
    }
    if (outline) out << "plan: outline shading: on\n";
    if (background == BackgroundMode::SkySphere) {
        out << "plan: background: sky-sphere gradient (by ray direction)\n";
    } else if (background == BackgroundMode::SkyOrthoPlane) {
        out << "plan: background: sky-plane gradient (by ray origin)\n";
    }
    if (secondary_rays) {
        out << "plan: secondary rays: on, max depth " << max_depth << "\n";
    } else {
        out << "plan: secondary rays: off (no reflective or transparent material)\n";
    }
    out << "plan: acceleration: "
        << (embree ? "Embree BVH" : "none (no spheres, meshes, cylinders or rings)") << ", "
        << analytic_planes << " analytic plane(s), " << analytic_cylinders
        << " analytic infinite cylinder(s)";
    return out.str();
}

}  // namespace fastrt
