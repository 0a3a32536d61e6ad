#include "common/render/render_context.h"

namespace fastrt {
namespace {

// Moves the scene so that the camera sits at the origin, in double precision (the model's
// positions are double: scene.h). Floats are densest near zero and every primary ray starts
// there, so what the renderer later takes as float (hit points, Embree's vertices and bounds)
// is exact near the camera wherever the scene lies in the world. The picture does not change.
void make_camera_relative(Scene& scene) {
    const DVec3 eye = scene.camera.position;
    if (eye == DVec3(0.0)) return;
    scene.camera.position = DVec3(0.0);
    scene.camera.look_at -= eye;
    for (Sphere& s : scene.spheres) s.center -= eye;
    for (Plane& p : scene.planes) {
        // Keep the stored point near the camera: the plane's point closest to it.
        const DVec3 n(p.normal);
        p.point = glm::dot(p.point - eye, n) * n;
    }
    for (Cylinder& c : scene.cylinders) c.base -= eye;
    for (InfiniteCylinder& c : scene.infinite_cylinders) {
        // As for planes: the axis point closest to the camera.
        const DVec3 axis = glm::normalize(DVec3(c.axis));
        const DVec3 f = c.point - eye;
        c.point = f - glm::dot(f, axis) * axis;
    }
    for (Ring& r : scene.rings) r.center -= eye;
    for (ScalarVolume& v : scene.scalar_volumes) {
        v.min -= eye;
        v.max -= eye;
    }
    for (Mesh& m : scene.meshes) {
        for (DVec3& v : m.positions) v -= eye;
    }
    // Texture maps are functions of the point: hit points arrive camera-relative.
    for (TextureMap& t : scene.textures) t.center -= eye;
    // n.p > d in the world is n.(p - eye) > d - n.eye around the camera.
    for (ClipGroup& g : scene.clip_groups) {
        for (ClipPlane& c : g.planes) c.distance -= glm::dot(DVec3(c.normal), eye);
    }
    for (Light& l : scene.lights) {
        l.position -= eye;
        l.corner -= eye;
    }
    // The sky-plane gradient is a function of world-space ray origins: shift its values by
    // the eye's offset along `up`, so that dot(origin, up) in camera space compares the same.
    BackgroundGradient& g = scene.background_gradient;
    if (g.mode == BackgroundMode::SkyOrthoPlane) {
        const double shift = glm::dot(eye, DVec3(g.up));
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
