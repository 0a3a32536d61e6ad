// The scene model: plain, validated data with integer handles. Loaders produce it, the renderer
// reads it, and (later) the master serialises it to workers. No pointers between parts.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/math.h"
#include "common/render_settings.h"

namespace fastrt {

// Pinhole camera. `fov_deg` is the full vertical field of view in degrees.
struct Camera {
    Vec3 position{0.0f, 1.0f, -5.0f};
    Vec3 look_at{0.0f, 0.0f, 0.0f};
    Vec3 up{0.0f, 1.0f, 0.0f};
    float fov_deg = 45.0f;
};

// Blinn-Phong plus Whitted-style mirror and dielectric terms. Colours are linear RGB.
// Final colour = (1 - transmit) * local + kr * reflected + kt * refracted, where
// kr = reflect + transmit * F and kt = transmit * (1 - F), F the Fresnel reflectance.
struct Material {
    std::string name;
    Vec3 diffuse{0.8f, 0.8f, 0.8f};
    Vec3 specular{0.0f, 0.0f, 0.0f};  // Blinn-Phong highlight colour (0 = none)
    float shininess = 50.0f;          // Blinn-Phong exponent
    float reflect = 0.0f;             // mirror weight in [0, 1]
    float transmit = 0.0f;            // transparency in [0, 1]
    float ior = 1.5f;                 // index of refraction (used when transmit > 0)
};

enum class LightType : std::uint8_t { Point, Directional, Rect, Sphere };

// One light. Which fields are meaningful depends on `type`:
//   Point:       position
//   Directional: direction (the direction light travels, normalised)
//   Rect:        corner, edge_u, edge_v (a parallelogram corner + s*edge_u + t*edge_v)
//   Sphere:      position (centre), radius
// `color` is the light's intensity in linear RGB; there is no distance falloff, so a light's
// contribution does not depend on how far away it is (as in Tachyon without attenuation).
struct Light {
    LightType type = LightType::Point;
    Vec3 color{1.0f, 1.0f, 1.0f};
    Vec3 position{0.0f, 0.0f, 0.0f};
    Vec3 direction{0.0f, -1.0f, 0.0f};
    Vec3 corner{0.0f, 0.0f, 0.0f};
    Vec3 edge_u{1.0f, 0.0f, 0.0f};
    Vec3 edge_v{0.0f, 0.0f, 1.0f};
    float radius = 0.0f;

    bool is_area() const { return type == LightType::Rect || type == LightType::Sphere; }
};

struct Sphere {
    Vec3 center{0.0f, 0.0f, 0.0f};
    float radius = 1.0f;
    std::uint32_t material = 0;
};

// Infinite plane through `point` with unit `normal`; intersected outside Embree.
struct Plane {
    Vec3 point{0.0f, 0.0f, 0.0f};
    Vec3 normal{0.0f, 1.0f, 0.0f};
    std::uint32_t material = 0;
};

// Triangle mesh in world space (transforms are applied by the loader). `normals` is either
// empty (flat shading with geometric normals) or one unit normal per position.
struct Mesh {
    std::vector<Vec3> positions;
    std::vector<UVec3> triangles;  // indices into positions, all validated < positions.size()
    std::vector<Vec3> normals;
    std::uint32_t material = 0;
};

struct Scene {
    int width = 800;  // image size in pixels
    int height = 600;
    Camera camera;
    Vec3 background{0.0f, 0.0f, 0.0f};  // radiance of rays that hit nothing
    Vec3 ambient{0.1f, 0.1f, 0.1f};     // ambient light, multiplied by each material's diffuse
    RenderSettings settings;            // the scene's "sampling" block; the CLI may override
    std::vector<Material> materials;    // index 0 always exists (the default grey)
    std::vector<Light> lights;
    std::vector<Sphere> spheres;
    std::vector<Plane> planes;
    std::vector<Mesh> meshes;
};

}  // namespace fastrt
