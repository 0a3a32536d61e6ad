// Small scenes built in code, so renderer tests do not depend on the loader.
#pragma once

#include "common/scene/scene.h"

namespace fastrt::testing {

inline Material make_material(const char* name, Vec3 diffuse, float reflect = 0.0f,
                              float transmit = 0.0f) {
    Material m;
    m.name = name;
    m.diffuse = diffuse;
    m.reflect = reflect;
    m.transmit = transmit;
    return m;
}

// A rect light: the parallelogram corner + s edge_u + t edge_v, s and t in [0, 1].
inline Light make_rect_light(Vec3 corner, Vec3 edge_u, Vec3 edge_v) {
    Light rect;
    rect.type = LightType::Rect;
    rect.corner = corner;
    rect.edge_u = edge_u;
    rect.edge_v = edge_v;
    return rect;
}

inline Light make_point_light(Vec3 position, Vec3 color = Vec3(1.0f)) {
    Light l;
    l.type = LightType::Point;
    l.position = position;
    l.color = color;
    return l;
}

// An empty width x height scene: a camera at `position` looking at `look_at`, nothing else.
inline Scene make_empty_scene(int width, int height, Vec3 position, Vec3 look_at, float fov_deg) {
    Scene s;
    s.width = width;
    s.height = height;
    s.camera.position = position;
    s.camera.look_at = look_at;
    s.camera.fov_deg = fov_deg;
    return s;
}

// Camera above the plane y = 0, looking down: every primary ray hits the plane, whose every
// point faces the lights above it. Materials: "default" (grey) and "mirror"; no lights.
inline Scene make_plane_only_scene(int width, int height) {
    Scene s = make_empty_scene(width, height, Vec3(0, 5, 0), Vec3(0, 0, 0), 40.0f);
    s.camera.up = Vec3(0, 0, 1);
    s.materials = {make_material("default", Vec3(0.7f)), make_material("mirror", Vec3(0.1f), 0.9f)};
    s.planes.push_back(Plane{DVec3(0), Vec3(0, 1, 0), 0});
    return s;
}

// A plane under a sphere and a triangle mesh, lit by one area light; small image.
inline Scene make_soft_shadow_scene(int width = 48, int height = 36) {
    Scene s =
        make_empty_scene(width, height, Vec3(0.0f, 2.0f, -6.0f), Vec3(0.0f, 0.6f, 0.0f), 45.0f);
    s.background = Vec3(0.1f, 0.1f, 0.2f);
    s.materials = {make_material("default", Vec3(0.8f)),
                   make_material("red", Vec3(0.8f, 0.2f, 0.1f))};
    s.materials[1].specular = Vec3(0.3f);
    Light rect =
        make_rect_light(Vec3(-1.0f, 4.0f, -1.0f), Vec3(2.0f, 0.0f, 0.0f), Vec3(0.0f, 0.0f, 2.0f));
    rect.color = Vec3(0.9f);
    s.lights.push_back(rect);
    s.planes.push_back(Plane{DVec3(0.0f), Vec3(0.0f, 1.0f, 0.0f), 0});
    s.spheres.push_back(Sphere{DVec3(-0.6f, 1.0f, 0.0f), 0.8f, 1});
    Mesh tri;
    tri.positions = {DVec3(0.6f, 0.3f, -0.5f), DVec3(1.8f, 0.3f, -0.5f), DVec3(1.2f, 1.6f, 0.0f)};
    tri.triangles = {UVec3(0, 1, 2)};
    s.meshes.push_back(tri);
    return s;
}

}  // namespace fastrt::testing
