#include "common/scene/ac3d/ac3d_scene.h"

#include <cmath>
#include <string>
#include <vector>

#include "common/scene/tachyon/scene_builder.h"

namespace fastrt::ac3d {

namespace {

float mean(Vec3 c) {
    return (c.x + c.y + c.z) / 3.0f;
}

tachyon::Texture texture_of(const Material& m) {
    tachyon::Texture t;
    t.color = m.rgb;
    t.diffuse = mean(m.rgb);
    t.ambient = mean(m.amb);
    t.specular = mean(m.spec);
    t.opacity = m.trans > 0.99f ? 0.0f : 1.0f - m.trans;
    return t;
}

// The polygon's normal from its first three refs, as Tachyon takes it (zero when they are in
// a line: such a polygon adds nothing to its vertices' normals).
glm::dvec3 polygon_normal(const Object& o, const Surface& s) {
    const glm::dvec3 a(o.vertices[o.refs[s.first_ref]]);
    const glm::dvec3 b(o.vertices[o.refs[s.first_ref + 1]]);
    const glm::dvec3 c(o.vertices[o.refs[s.first_ref + 2]]);
    const glm::dvec3 n = glm::cross(a - b, c - b);
    const double len = glm::length(n);
    if (!(len > 0.0) || !std::isfinite(len)) return glm::dvec3(0.0);
    return n / len;
}

bool drawn(const Surface& s) {
    return s.polygon() && s.ref_count >= 3;
}

void add_object(tachyon::SceneBuilder& builder, const Object& o,
                const std::vector<std::uint32_t>& materials) {
    std::vector<glm::dvec3> sums(o.vertices.size(), glm::dvec3(0.0));
    for (const Surface& s : o.surfaces) {
        if (!drawn(s)) continue;
        const glm::dvec3 n = polygon_normal(o, s);
        for (std::uint32_t i = 0; i < s.ref_count; ++i) sums[o.refs[s.first_ref + i]] += n;
    }
    // The builder puts a triangle's geometric normal where a sum came to zero.
    std::vector<Vec3> normals(o.vertices.size());
    for (std::size_t v = 0; v < sums.size(); ++v) {
        const double len = glm::length(sums[v]);
        normals[v] = len > 0.0 && std::isfinite(len) ? Vec3(sums[v] / len) : Vec3(0.0f);
    }
    for (const Surface& s : o.surfaces) {
        if (!drawn(s)) continue;
        const std::uint32_t* r = o.refs.data() + s.first_ref;
        for (std::uint32_t i = 2; i < s.ref_count; ++i) {
            const std::uint32_t k[3] = {r[i - 1], r[0], r[i]};
            const DVec3 p[3] = {o.vertices[k[0]], o.vertices[k[1]], o.vertices[k[2]]};
            const Vec3 n[3] = {normals[k[0]], normals[k[1]], normals[k[2]]};
            builder.triangle(materials[s.material], p, s.smooth() ? n : nullptr, nullptr);
        }
    }
}

}  // namespace

Scene scene_from_model(const Model& model) {
    Scene scene;
    tachyon::SceneBuilder builder(scene);
    scene.width = 512;
    scene.height = 512;
    scene.settings.max_depth = 5;  // Tachyon's ray depth 6: the camera ray and 5 bounces
    // Tachyon's light of radius 1 casts hard shadows; AC3D files have no older fastrt look to
    // keep, so they get tachyon-nox's from the start.
    scene.settings.hard_shadows = true;

    tachyon::CameraKeywords camera;
    camera.center = DVec3(0.0, 0.0, -5.0);
    camera.view = Vec3(0.0f, 0.0f, 1.0f);
    camera.up = Vec3(0.0f, 1.0f, 0.0f);
    builder.camera(camera);  // a valid camera: no fault

    tachyon::LightKeywords light;
    light.center = DVec3(0.0, 0.0, -100.0);
    light.radius = 1.0f;
    builder.light(light);

    std::vector<std::uint32_t> materials;
    materials.reserve(model.materials.size());
    for (const Material& m : model.materials) {
        materials.push_back(builder.material(texture_of(m), false, m.name));
    }
    for (const Object& o : model.objects) add_object(builder, o, materials);
    return scene;
}

}  // namespace fastrt::ac3d
