// The scene model: plain, validated data with integer handles. Loaders produce it, the renderer
// reads it, and the master serialises it to workers. No pointers between parts.
//
// Positions (points, centres, corners, vertices, and the plane offsets and values that depend on
// where the origin is) are DVec3 or double: a scene far from the world origin keeps the
// precision it was written with until RenderContext makes it camera-relative, in double.
// Directions, edge and axis vectors, radii and colours are relative quantities and stay float.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/base/math.h"
#include "common/scene/render_settings.h"

namespace fastrt {

// Fisheye (Tachyon's FISHEYE): the image plane holds angles, not positions. The point (ax, ay)
// of the window, in radians, looks along cos(ay) (cos(ax) forward + sin(ax) right) + sin(ay) up:
// ax turns about the up axis, ay lifts towards it, both linear across the image
// (equirectangular), so a window of ±pi by ±pi/2 shows the whole sphere of directions.
enum class Projection : std::uint8_t { Perspective, Orthographic, Fisheye };

// The thin lens's aperture: a disc of radius `lens_radius`, or (Tachyon 0.99) a rectangle with
// the image window's proportions, `lens_radius` high from its centre to its top edge.
enum class LensShape : std::uint8_t { Disc, Window };
// Where the lens focuses: the points `focal_distance` along each pinhole ray from the eye
// (Sphere, Tachyon's current camera), or the plane `focal_distance` in front of the eye along
// the view direction (Plane, Tachyon 0.99 and a physical thin lens).
enum class FocusSurface : std::uint8_t { Sphere, Plane };

// Pinhole or orthographic camera. Without a frustum, `fov_deg` is the full vertical field of
// view (perspective) and the image's aspect sets the width. With `use_frustum`, the image
// plane is the window [left, right] x [bottom, top]: at distance 1 in front of the eye for
// perspective, in world units around the eye for orthographic (Tachyon's ZOOM, ASPECTRATIO
// and FRUSTUM all become such a window). Fisheye reads the window as angles in radians, and
// without a frustum spans fov_deg vertically and the image's aspect times that horizontally.
struct Camera {
    DVec3 position{0.0, 1.0, -5.0};
    DVec3 look_at{0.0, 0.0, 0.0};
    Vec3 up{0.0f, 1.0f, 0.0f};
    float fov_deg = 45.0f;
    Projection projection = Projection::Perspective;
    bool use_frustum = false;
    float frustum_left = -1.0f;
    float frustum_right = 1.0f;
    float frustum_bottom = -1.0f;
    float frustum_top = 1.0f;
    // Added to every image-plane sample position, in pixels (x right, y down). fastrt's pixel
    // (i, j) covers [i, i+1] x [j, j+1]; Tachyon's sit half a pixel right and up, which its
    // reader expresses as (+0.5, -0.5).
    float sample_offset_x = 0.0f;
    float sample_offset_y = 0.0f;
    // Depth of field: with lens_radius > 0 each camera ray starts at a point of the lens (in
    // the plane through the eye spanned by the image's right and up axes, world units) and
    // passes through the point in focus that the pinhole ray through its image-plane position
    // meets (docs/scene-format.md). 0: a pinhole, today's rays to the bit.
    float lens_radius = 0.0f;
    float focal_distance = 1.0f;  // > 0, world units
    LensShape lens_shape = LensShape::Disc;
    FocusSurface focus_surface = FocusSurface::Sphere;

    bool has_lens() const { return lens_radius > 0.0f; }
};

inline constexpr std::uint32_t kNoTexture = 0xffffffffu;

// An RGB image of width x height x depth texels (a 2-D image has depth 1), 8 bits a channel,
// each code c meaning the linear value c / 255 (as Tachyon's IMAGEDEF); texel (x, y, z) starts
// at byte ((z * height + y) * width + x) * 3. Sides are >= 1 and rgb holds exactly 3 bytes a
// texel (the loaders and the decoder check it).
struct TextureImage {
    std::string name;
    int width = 1;
    int height = 1;
    int depth = 1;
    std::vector<std::uint8_t> rgb;
};

// How a texture colours a surface. Volume: the hit point p gives
//   u = fract(dot(u_axis, p - center) * scale.x + offset.x), and v, w likewise with v_axis,
//   w_axis and the y, z components (fract wraps into [0, 1): the image repeats),
// and the colour is the image's trilinear interpolation at ((width-1) u, (height-1) v,
// (depth-1) w), as Tachyon's TEXFUNC 10 (its ROTATE is `offset`). The other kinds are
// Tachyon's TEXFUNC 1 to 9, in its order; src/common/render/texture_lookup.cpp says how each
// maps a point to a colour.
enum class TextureKind : std::uint8_t {
    Volume,              // TEXFUNC 10
    Checker,             // TEXFUNC 1
    Grit,                // TEXFUNC 2
    Marble,              // TEXFUNC 3
    Wood,                // TEXFUNC 4
    Gradient,            // TEXFUNC 5
    CylindricalChecker,  // TEXFUNC 6
    CylindricalImage,    // TEXFUNC 7
    SphericalImage,      // TEXFUNC 8
    PlanarImage,         // TEXFUNC 9
};
inline constexpr TextureKind kLastTextureKind = TextureKind::PlanarImage;

// Whether a kind reads scene.images (the procedural kinds have no image).
constexpr bool texture_has_image(TextureKind k) {
    return k == TextureKind::Volume || k == TextureKind::CylindricalImage ||
           k == TextureKind::SphericalImage || k == TextureKind::PlanarImage;
}

struct TextureMap {
    TextureKind kind = TextureKind::Volume;
    std::uint32_t image = 0;  // index into scene.images where texture_has_image(kind)
    DVec3 center{0.0, 0.0, 0.0};
    Vec3 offset{0.0f, 0.0f, 0.0f};
    Vec3 scale{1.0f, 1.0f, 1.0f};
    Vec3 u_axis{1.0f, 0.0f, 0.0f};
    Vec3 v_axis{0.0f, 1.0f, 0.0f};
    Vec3 w_axis{0.0f, 0.0f, 1.0f};
    // The texture's own colour, which grit and gradient scale (Tachyon's COLOR); the other
    // kinds ignore it.
    Vec3 color{1.0f, 1.0f, 1.0f};
};

// A half-space that removes what lies beyond it: a point p is clipped when
// dot(normal, p) > distance (Tachyon's clip plane a b c d; the normal need not be unit).
struct ClipPlane {
    Vec3 normal{0.0f, 0.0f, 1.0f};  // non-zero
    double distance = 0.0;
};

// A surface point is removed when any plane of its material's group clips it (Tachyon's
// START_CLIPGROUP ... END_CLIPGROUP). Rays pass through removed parts and meet what lies
// behind, the object's own far side included; removed parts cast no shadow and occlude no AO.
struct ClipGroup {
    std::vector<ClipPlane> planes;  // at least one, at most kMaxClipPlanes
};

// Every hit on a clipped material tests each plane of its group: bounded (VMD writes at most 6).
inline constexpr int kMaxClipPlanes = 64;

// Material::clip_group of a material that clips nothing.
inline constexpr std::uint32_t kNoClipGroup = 0xffffffffu;

// Blinn-Phong plus Whitted-style mirror and dielectric terms. Colours are linear RGB.
// Final colour = (1 - transmit) * local + kr * reflected + kt * refracted, where
// kr = reflect + transmit * F and kt = transmit * (1 - F), F the Fresnel reflectance
// (TransparencyModel::Orig drops the (1 - transmit) on local).
// The ambient term is `scene.ambient * ambient`; with ambient occlusion on it gains
// `ao.color * diffuse * (open fraction)`, as Tachyon adds AO light to its diffuse lighting
// (docs/tachyon-shading.md).
struct Material {
    std::string name;
    Vec3 diffuse{0.8f, 0.8f, 0.8f};
    Vec3 ambient{0.8f, 0.8f, 0.8f};   // reflectance to ambient light; JSON defaults it to diffuse
    Vec3 specular{0.0f, 0.0f, 0.0f};  // Blinn-Phong highlight colour (0 = none)
    // Whether a light's colour multiplies the highlight it makes (Blinn-Phong, Tachyon's
    // PLASTIC). false: the highlight is `specular` times the highlight term whatever the light's
    // colour, as Tachyon's METAL (its highlight is the surface colour, the light only places it).
    bool light_tints_highlight = true;
    float shininess = 50.0f;  // Blinn-Phong exponent
    float reflect = 0.0f;     // mirror weight in [0, 1]
    float transmit = 0.0f;    // transparency in [0, 1]
    float ior = 1.5f;         // index of refraction (used when transmit > 0)
    // An index into scene.textures, or kNoTexture. Where set, the texture's colour at the hit
    // point multiplies diffuse and ambient (as a vertex colour does), so a textured material
    // keeps only its coefficients there (Tachyon's texture replaces its COLOR).
    std::uint32_t texture = kNoTexture;
    // An index into scene.clip_groups, or kNoClipGroup. Part of the material so that clipping
    // costs no memory per primitive.
    std::uint32_t clip_group = kNoClipGroup;
    // What the Low shading quality shows (Tachyon's texture colour); JSON defaults it to diffuse.
    Vec3 flat_color{0.8f, 0.8f, 0.8f};
    // Tachyon's OUTLINE: the diffuse light (direct and AO, not the highlight or the ambient
    // term) is scaled by (1 - outline) + outline * (1 - s^((1 - outline_width) * 32)), s the
    // squared sine of the angle between the shading normal and the ray. 0 = none.
    float outline = 0.0f;
    float outline_width = 0.0f;  // in [0, 1]
    // Tachyon's TRANSMODE R3D: the opacity varies with the viewing angle (ShaderMode::raster3d).
    bool raster3d = false;
    // Radiance the surface gives off by itself (linear RGB), added to its local colour: seen by
    // camera, mirror and transmitted rays, weighted by its opacity like the rest of the local
    // colour. It lights nothing else (Whitted: only lights light); 0 = none.
    Vec3 emission{0.0f, 0.0f, 0.0f};
};

enum class LightType : std::uint8_t { Point, Directional, Rect, Sphere };

// One light. Which fields are meaningful depends on `type`:
//   Point:       position
//   Directional: direction (the direction light travels, normalised)
//   Rect:        corner, edge_u, edge_v (a parallelogram corner + s*edge_u + t*edge_v)
//   Sphere:      position (centre), radius
// `color` is the light's intensity in linear RGB, divided by the OpenGL/Tachyon attenuation
// c + l*d + q*d^2 at distance d (default 1, 0, 0: no falloff; ignored for directional lights);
// d is measured to the light's position, or to each sample point of a sampled area light.
// A point or sphere light with spot_falloff_end_deg < 180 is a spotlight aimed along
// `direction`: full intensity within spot_falloff_start_deg of it, then linearly down to 0 at
// spot_falloff_end_deg (Tachyon's SPOTLIGHT).
struct Light {
    LightType type = LightType::Point;
    Vec3 color{1.0f, 1.0f, 1.0f};
    DVec3 position{0.0, 0.0, 0.0};
    Vec3 direction{0.0f, -1.0f, 0.0f};
    DVec3 corner{0.0, 0.0, 0.0};
    Vec3 edge_u{1.0f, 0.0f, 0.0f};
    Vec3 edge_v{0.0f, 0.0f, 1.0f};
    float radius = 0.0f;
    Vec3 attenuation{1.0f, 0.0f, 0.0f};  // constant, linear, quadratic
    float spot_falloff_start_deg = 180.0f;
    float spot_falloff_end_deg = 180.0f;
    // A sphere light of radius > 0 or a rect light that camera, mirror and transmitted rays
    // see as a ball or parallelogram of `color`, unlit, unfogged, casting no shadow (as
    // tachyon-nox draws its lights); shadow and AO rays pass it. false: the light has no
    // surface (JSON's default).
    bool visible = false;
    // Rect only. false: the light shines, and is seen, only on its front side, the side
    // cross(edge_u, edge_v) points to; points behind its plane get nothing from it.
    bool two_sided = true;
    // A visible ball's clip group (Tachyon clips its light objects like any other), or
    // kNoClipGroup. It clips the ball only, never the light it gives.
    std::uint32_t clip_group = kNoClipGroup;

    bool is_spot() const { return spot_falloff_end_deg < 180.0f; }
    bool is_area() const { return type == LightType::Rect || type == LightType::Sphere; }
    // Whether camera and secondary rays see the light (a sphere of radius 0 has no surface).
    bool has_visible_surface() const {
        return visible && (type == LightType::Rect || (type == LightType::Sphere && radius > 0.0f));
    }
};

struct Sphere {
    DVec3 center{0.0, 0.0, 0.0};
    float radius = 1.0f;
    std::uint32_t material = 0;
};

// Infinite plane through `point` with unit `normal`; intersected outside Embree.
struct Plane {
    DVec3 point{0.0, 0.0, 0.0};
    Vec3 normal{0.0f, 1.0f, 0.0f};
    std::uint32_t material = 0;
};

// Open cylinder (a shell without caps, as Tachyon's FCYLINDER) from `base` to `base + axis`.
struct Cylinder {
    DVec3 base{0.0, 0.0, 0.0};
    Vec3 axis{0.0f, 1.0f, 0.0f};  // not normalised: its length is the cylinder's length
    float radius = 1.0f;
    std::uint32_t material = 0;
};

// Infinite cylinder about the line through `point` along unit `axis`; like planes it has no
// bounding box, so it is intersected outside Embree.
struct InfiniteCylinder {
    DVec3 point{0.0, 0.0, 0.0};
    Vec3 axis{0.0f, 1.0f, 0.0f};  // unit
    float radius = 1.0f;
    std::uint32_t material = 0;
};

// Flat annulus (Tachyon's RING): points of the plane through `center` with unit `normal` whose
// distance to the centre is in [inner, outer]. inner = 0 gives a disk.
struct Ring {
    DVec3 center{0.0, 0.0, 0.0};
    Vec3 normal{0.0f, 1.0f, 0.0f};
    float inner = 0.0f;
    float outer = 1.0f;
    std::uint32_t material = 0;
};

// Triangle mesh in world space (transforms are applied by the loader). `normals` is either
// empty (flat shading with geometric normals) or one unit normal per position. `colors` is
// either empty or one linear RGB colour per position; interpolated, it multiplies the
// material's diffuse and ambient reflectance (Tachyon's VCSTRI and VERTEXARRAY COLORS).
// How a hit's interpolated normal is oriented before shading turns it towards the viewer.
// false: onto the geometric normal's side, so a normal written against its triangle's winding is
// simply corrected (the JSON and OBJ rule). true: by the winding, as Tachyon's smooth triangles
// do, so such a normal shades as facing away from the viewer (dark but for ambient light).
struct Mesh {
    std::vector<DVec3> positions;
    std::vector<UVec3> triangles;  // indices into positions, all validated < positions.size()
    std::vector<Vec3> normals;
    std::vector<Vec3> colors;
    std::uint32_t material = 0;
    bool normals_follow_winding = false;
};

// A grid of 8-bit scalars filling the axis-aligned box [min, max], rendered as a glowing,
// absorbing medium the way Tachyon's SCALARVOL is (docs/tachyon-shading.md, "Scalar volumes"):
// a ray that meets the box samples the grid at nearest voxels in fixed steps, each sample s =
// code / 255 adding density * s / |dims| to the opacity and that much of a black-red-yellow-
// white ramp of s to the colour, until the opacity reaches 1; what lies behind shows through
// the rest. The box casts no shadow and takes no light. Voxel (x, y, z) is byte
// (z * dim_y + y) * dim_x + x; `values` holds all dim_x * dim_y * dim_z of them, or none: then
// the box is an opaque block of flat `color` (Tachyon's fallback when its file cannot be read).
struct ScalarVolume {
    DVec3 min{-1.0, -1.0, -1.0};
    DVec3 max{1.0, 1.0, 1.0};  // each component >= min's
    int dim_x = 1;             // each >= 1
    int dim_y = 1;
    int dim_z = 1;
    float density = 1.0f;  // Tachyon's OPACITY: any finite value (negative ones subtract)
    Vec3 color{1.0f, 1.0f, 1.0f};
    std::vector<std::uint8_t> values;
};

// What a ray that hits nothing sees. Solid: `scene.background`. The gradients blend
// bottom_color (at value bottom_value) to top_color (top_value) by a value v along `up`:
// SkySphere uses v = dot(ray direction, up), SkyOrthoPlane v = dot(ray origin, up) (the point
// on the image plane for primary rays, the spawn point for secondary ones) as Tachyon's
// BACKGROUND_GRADIENT does; s = clamp((v - bottom_value) / (top_value - bottom_value), 0, 1).
enum class BackgroundMode : std::uint8_t { Solid, SkySphere, SkyOrthoPlane };
struct BackgroundGradient {
    BackgroundMode mode = BackgroundMode::Solid;
    Vec3 up{0.0f, 1.0f, 0.0f};
    double top_value = 1.0;
    double bottom_value = -1.0;
    Vec3 top_color{1.0f, 1.0f, 1.0f};
    Vec3 bottom_color{0.0f, 0.0f, 0.0f};
};

// OpenGL-style depth fog (Tachyon's FOG). The fogged colour is mix(fog color, colour, f) with
// f = (end - z) / (end - start) (Linear), exp(-density * (z - start)) (Exp) or
// exp(-(density * (z - start))^2) (Exp2) as Tachyon's CPU code, clamped to [0, 1]. z is each
// ray's own hit distance (every ray is fogged, as in Tachyon's shaders), or for the camera ray
// the depth along the view direction when `planar` (VMD's FOG_VMD shader mode). A miss is
// fully fogged unless `planar`, as in Tachyon.
enum class FogMode : std::uint8_t { None, Linear, Exp, Exp2 };
struct Fog {
    FogMode mode = FogMode::None;
    bool planar = false;
    float start = 0.0f;
    float end = 1.0f;
    float density = 1.0f;
    Vec3 color{1.0f, 1.0f, 1.0f};
};

// Ambient occlusion (Tachyon's SHADER_MODE AMBIENT_OCCLUSION): with samples > 0 the shading
// adds `color` times the fraction of `samples` cosine-distributed rays (up to max_distance)
// that escape, reflected by the material's diffuse colour (as Tachyon), and direct lighting is
// scaled by rescale_direct.
struct AmbientOcclusion {
    int samples = 0;
    Vec3 color{1.0f, 1.0f, 1.0f};
    float rescale_direct = 1.0f;
    float max_distance = 1e30f;

    bool enabled() const { return samples > 0; }
};

// Tachyon's SHADER_MODE quality levels: Full traces shadow and AO rays; Medium lights without
// shadows or AO (and keeps outline, reflection and transmission); Low shows each hit's
// flat_color (no lighting, no secondary rays, no fog); Lowest shows white where a ray hits
// something and black where it does not.
enum class ShadingQuality : std::uint8_t { Full, Medium, Low, Lowest };

// How a transparent surface's own colour is weighted, for opacity a = 1 - transmit: Vmd
// scales it by a (VMD's TRANS_VMD, fastrt's JSON default), Orig does not (Tachyon's default
// TRANS_ORIG). Either way the transmitted ray carries 1 - a.
enum class TransparencyModel : std::uint8_t { Vmd, Orig };

// Scene-wide shading choices (Tachyon's SHADER_MODE block).
struct ShaderMode {
    // shadow_filter: a shadow or AO ray passes a surface whose material has transmit > 1e-5
    // (Tachyon: opacity < 0.99999) scaled by its transmit at each crossing, as Tachyon's
    // SHADOW_FILTER_ON; off, such surfaces cast no shadow at all (SHADOW_FILTER_OFF). Surfaces
    // with transmit <= 1e-5 always block.
    bool shadow_filter = true;
    ShadingQuality quality = ShadingQuality::Full;
    TransparencyModel transparency = TransparencyModel::Vmd;
    // Raster3D's angle-dependent opacity for every material (TRANS_RASTER3D): a becomes
    // (1 + cos(pi * (1 - a) * cos_v))^2 / 4, cos_v the cosine between normal and ray, so a
    // sphere is clear in its middle and opaque at its rim.
    bool raster3d = false;
    // Transparent surfaces shaded along one ray (through transmissions); further ones are
    // passed straight through unshaded (Tachyon's TRANS_MAX_SURFACES).
    int max_transparent_surfaces = kUnlimitedTransparentSurfaces;

    static constexpr int kUnlimitedTransparentSurfaces = 0x7fffffff;
};

struct Scene {
    int width = 800;  // image size in pixels
    int height = 600;
    Camera camera;
    Vec3 background{0.0f, 0.0f, 0.0f};  // radiance of rays that hit nothing (Solid mode)
    BackgroundGradient background_gradient;
    Vec3 ambient{0.1f, 0.1f, 0.1f};  // ambient light, multiplied by each material's ambient
    Fog fog;
    AmbientOcclusion ambient_occlusion;
    ShaderMode shader_mode;
    RenderSettings settings;             // the scene's "sampling" block; the CLI may override
    std::vector<TextureImage> images;    // indexed by TextureMap::image
    std::vector<TextureMap> textures;    // indexed by Material::texture
    std::vector<ClipGroup> clip_groups;  // indexed by Material::clip_group
    std::vector<Material> materials;     // index 0 always exists (the default grey)
    std::vector<Light> lights;
    std::vector<Sphere> spheres;
    std::vector<Plane> planes;
    std::vector<Mesh> meshes;
    std::vector<Cylinder> cylinders;
    std::vector<InfiniteCylinder> infinite_cylinders;
    std::vector<Ring> rings;
    std::vector<ScalarVolume> scalar_volumes;
};

}  // namespace fastrt
