#include "common/render/render_context.h"

namespace fastrt {
namespace {

// Moves the scene so that the camera sits at the origin. Floats are densest near zero, and
// every primary ray starts there, so hit points near the camera keep full precision even when
// the whole scene lies 1e5 units from the world origin. The picture does not change.
void make_camera_relative(Scene& scene) {
    const Vec3 eye = scene.camera.position;
    if (eye == Vec3(0.0f)) return;
    scene.camera.position = Vec3(0.0f);
    scene.camera.look_at -= eye;
    for (Sphere& s : scene.spheres) s.center -= eye;
    for (Plane& p : scene.planes) {
        // Keep the stored point near the camera: the plane's point closest to it.
        const double dist = glm::dot(glm::dvec3(p.point) - glm::dvec3(eye), glm::dvec3(p.normal));
        p.point = Vec3(dist * glm::dvec3(p.normal));
    }
    for (Cylinder& c : scene.cylinders) c.base -= eye;
    for (InfiniteCylinder& c : scene.infinite_cylinders) {
        // As for planes: the axis point closest to the camera.
        const glm::dvec3 axis = glm::normalize(glm::dvec3(c.axis));
        const glm::dvec3 f = glm::dvec3(c.point) - glm::dvec3(eye);
        c.point = Vec3(f - glm::dot(f, axis) * axis);
    }
    for (Ring& r : scene.rings) r.center -= eye;
    for (ScalarVolume& v : scene.scalar_volumes) {
        v.min -= eye;
        v.max -= eye;
    }
    for (Mesh& m : scene.meshes) {
        for (Vec3& v : m.positions) v -= eye;
    }
    // Texture maps are functions of the point: hit points arrive camera-relative.
    for (TextureMap& t : scene.textures) t.center -= eye;
    // n.p > d in the world is n.(p - eye) > d - n.eye around the camera.
    for (ClipGroup& g : scene.clip_groups) {
        for (ClipPlane& c : g.planes) {
            c.distance = static_cast<float>(double(c.distance) -
                                            glm::dot(glm::dvec3(c.normal), glm::dvec3(eye)));
        }
    }
    for (Light& l : scene.lights) {
        l.position -= eye;
        l.corner -= eye;
    }
    // The sky-plane gradient is a function of world-space ray origins: shift its values by
    // the eye's offset along `up`, so that dot(origin, up) in camera space compares the same.
    BackgroundGradient& g = scene.background_gradient;
    if (g.mode == BackgroundMode::SkyOrthoPlane) {
        const float shift = glm::dot(eye, g.up);
        g.top_value -= shift;
        g.bottom_value -= shift;
    }
}

}  // namespace

RenderContext::RenderContext(Scene scene, const RenderSettings& settings)
    : scene_(std::move(scene)), settings_(settings), plan_(make_scene_plan(scene_, settings_)) {
    make_camera_relative(scene_);
    accel_ = std::make_unique<Accel>(scene_);
    camera_ = std::make_unique<CameraModel>(scene_.camera, scene_.width, scene_.height);
    integrator_ = std::make_unique<Integrator>(scene_, *accel_, plan_, settings_);
    sampler_ = std::make_unique<AdaptiveSampler>(*integrator_, *camera_, settings_, scene_.width);
}

}  // namespace fastrt
