#include "common/accel.h"

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/sphere_intersection.h"

namespace fastrt {
namespace {

void throw_on_embree_error(RTCDevice device, const char* what) {
    const RTCError err = rtcGetDeviceError(device);
    if (err != RTC_ERROR_NONE) {
        throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                                 std::to_string(static_cast<int>(err)) + ")");
    }
}

void init_rayhit(const Ray& ray, float t_max, RTCRayHit& rh) {
    rh.ray.org_x = ray.origin.x;
    rh.ray.org_y = ray.origin.y;
    rh.ray.org_z = ray.origin.z;
    rh.ray.dir_x = ray.dir.x;
    rh.ray.dir_y = ray.dir.y;
    rh.ray.dir_z = ray.dir.z;
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = t_max;
    rh.ray.time = 0.0f;
    rh.ray.mask = 0xffffffffu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

// Parameter of the ray's crossing of a two-sided plane, or +inf when parallel.
float plane_t(const Plane& plane, const Ray& ray) {
    const float denom = glm::dot(ray.dir, plane.normal);
    if (denom == 0.0f) return std::numeric_limits<float>::infinity();
    return glm::dot(plane.point - ray.origin, plane.normal) / denom;
}

// ---- spheres as Embree user geometry, intersected in double precision ----

const std::vector<Sphere>& spheres_of(void* user) {
    return *static_cast<const std::vector<Sphere>*>(user);
}

// Embree builds the BVH on its own (TBB) threads, which call sphere_bounds. The scene data they
// read was written before the build started, and the build is over when rtcCommitScene
// returns; these release/acquire pairs make both orderings visible to ThreadSanitizer, which
// cannot see Embree's internal hand-offs. (A few atomic operations per sphere, once per build.)
std::atomic<unsigned> g_build_handoff{0};

void sphere_bounds(const RTCBoundsFunctionArguments* args) {
    g_build_handoff.load(std::memory_order_acquire);
    const Sphere& s = spheres_of(args->geometryUserPtr)[args->primID];
    // Widen a little so float rounding never cuts off the sphere's extreme points.
    const float r = s.radius * (1.0f + 1e-6f);
    RTCBounds* b = args->bounds_o;
    b->lower_x = std::nextafter(s.center.x - r, -INFINITY);
    b->lower_y = std::nextafter(s.center.y - r, -INFINITY);
    b->lower_z = std::nextafter(s.center.z - r, -INFINITY);
    b->upper_x = std::nextafter(s.center.x + r, INFINITY);
    b->upper_y = std::nextafter(s.center.y + r, INFINITY);
    b->upper_z = std::nextafter(s.center.z + r, INFINITY);
    g_build_handoff.fetch_add(1, std::memory_order_release);
}

double sphere_hit_t(const Sphere& s, RTCRayN* ray, unsigned n) {
    const glm::dvec3 o(RTCRayN_org_x(ray, n, 0), RTCRayN_org_y(ray, n, 0),
                       RTCRayN_org_z(ray, n, 0));
    const glm::dvec3 d(RTCRayN_dir_x(ray, n, 0), RTCRayN_dir_y(ray, n, 0),
                       RTCRayN_dir_z(ray, n, 0));
    return intersect_sphere(o, d, glm::dvec3(s.center), s.radius, RTCRayN_tnear(ray, n, 0),
                            RTCRayN_tfar(ray, n, 0));
}

// Embree calls these from rtcIntersect1 / rtcOccluded1 only, so N = 1.
void sphere_intersect(const RTCIntersectFunctionNArguments* args) {
    if (!args->valid[0]) return;
    const Sphere& s = spheres_of(args->geometryUserPtr)[args->primID];
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
    const double t = sphere_hit_t(s, ray, args->N);
    if (t < 0.0) return;
    RTCRayN_tfar(ray, args->N, 0) = static_cast<float>(t);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
    RTCHitN_u(hit, args->N, 0) = 0.0f;
    RTCHitN_v(hit, args->N, 0) = 0.0f;
    RTCHitN_primID(hit, args->N, 0) = args->primID;
    RTCHitN_geomID(hit, args->N, 0) = args->geomID;
    RTCHitN_instID(hit, args->N, 0, 0) = args->context->instID[0];
}

void sphere_occluded(const RTCOccludedFunctionNArguments* args) {
    if (!args->valid[0]) return;
    const Sphere& s = spheres_of(args->geometryUserPtr)[args->primID];
    if (sphere_hit_t(s, args->ray, args->N) >= 0.0) RTCRayN_tfar(args->ray, args->N, 0) = -INFINITY;
}

}  // namespace

Accel::Accel(const Scene& scene) : scene_(scene) {
    if (scene.spheres.empty() && scene.meshes.empty()) return;

    device_ = rtcNewDevice("verbose=0");
    if (device_ == nullptr) throw std::runtime_error("Embree: cannot create a device");
    rtc_scene_ = rtcNewScene(device_);
    // Robust traversal: no cracks between triangles that share an edge.
    rtcSetSceneFlags(rtc_scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(rtc_scene_, RTC_BUILD_QUALITY_HIGH);

    if (!scene.spheres.empty()) {
        // User geometry: Embree's own spheres intersect in single precision, which turns a
        // ground sphere of radius 1e6 into shadow acne (sphere_intersection.h).
        RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(scene.spheres.size()));
        rtcSetGeometryUserData(geom, const_cast<std::vector<Sphere>*>(&scene.spheres));
        rtcSetGeometryBoundsFunction(geom, sphere_bounds, nullptr);
        rtcSetGeometryIntersectFunction(geom, sphere_intersect);
        rtcSetGeometryOccludedFunction(geom, sphere_occluded);
        rtcCommitGeometry(geom);
        const unsigned id = rtcAttachGeometry(rtc_scene_, geom);
        rtcReleaseGeometry(geom);
        geometries_.resize(id + 1);
        geometries_[id] = GeometryRef{GeometryKind::Spheres, 0};
    }
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
        // Embree may read 16 bytes at the last vertex: allocate through Embree, which pads.
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                              RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                              mesh.positions.size()));
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            v[3 * i + 0] = mesh.positions[i].x;
            v[3 * i + 1] = mesh.positions[i].y;
            v[3 * i + 2] = mesh.positions[i].z;
        }
        auto* idx = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(unsigned), mesh.triangles.size()));
        for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
            idx[3 * i + 0] = mesh.triangles[i].x;
            idx[3 * i + 1] = mesh.triangles[i].y;
            idx[3 * i + 2] = mesh.triangles[i].z;
        }
        rtcCommitGeometry(geom);
        const unsigned id = rtcAttachGeometry(rtc_scene_, geom);
        rtcReleaseGeometry(geom);
        if (geometries_.size() <= id) geometries_.resize(id + 1);
        geometries_[id] = GeometryRef{GeometryKind::Mesh, static_cast<std::uint32_t>(m)};
    }
    g_build_handoff.fetch_add(1, std::memory_order_release);
    rtcCommitScene(rtc_scene_);
    g_build_handoff.load(std::memory_order_acquire);
    throw_on_embree_error(device_, "building the scene");
}

Accel::~Accel() {
    if (rtc_scene_ != nullptr) rtcReleaseScene(rtc_scene_);
    if (device_ != nullptr) rtcReleaseDevice(device_);
}

void Accel::fill_embree_hit(const RTCRayHit& rh, const Ray& ray, Hit& hit) const {
    const GeometryRef ref = geometries_[rh.hit.geomID];
    hit.t = rh.ray.tfar;
    if (ref.kind == GeometryKind::Spheres) {
        const Sphere& s = scene_.spheres[rh.hit.primID];
        // Re-project onto the sphere in double precision: origin + t * dir drifts off the
        // surface with distance, and for a huge sphere centre + r * n cancels in float.
        const glm::dvec3 c(s.center);
        const glm::dvec3 v = glm::dvec3(ray.origin) + double(hit.t) * glm::dvec3(ray.dir) - c;
        const double len = glm::length(v);
        const glm::dvec3 n = len > 0.0 ? v / len : -glm::dvec3(ray.dir);
        hit.position = Vec3(c + double(s.radius) * n);
        hit.geometric_normal = Vec3(n);
        hit.shading_normal = hit.geometric_normal;
        hit.material = s.material;
        return;
    }
    const Mesh& mesh = scene_.meshes[ref.index];
    const UVec3 tri = mesh.triangles[rh.hit.primID];
    const float u = rh.hit.u;
    const float v = rh.hit.v;
    const float w = 1.0f - u - v;
    // Barycentric interpolation is far more accurate than origin + t * dir.
    hit.position =
        w * mesh.positions[tri.x] + u * mesh.positions[tri.y] + v * mesh.positions[tri.z];
    Vec3 ng(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    const float ng_len = glm::length(ng);
    ng = ng_len > 0.0f ? ng / ng_len : -ray.dir;
    hit.geometric_normal = ng;
    hit.shading_normal = ng;
    if (!mesh.normals.empty()) {
        const Vec3 ns = w * mesh.normals[tri.x] + u * mesh.normals[tri.y] + v * mesh.normals[tri.z];
        const float ns_len = glm::length(ns);
        if (ns_len > 0.0f) {
            // Keep the interpolated normal on the geometric normal's side.
            hit.shading_normal = glm::dot(ns, ng) < 0.0f ? -ns / ns_len : ns / ns_len;
        }
    }
    hit.material = mesh.material;
}

bool Accel::intersect(const Ray& ray, float t_max, Hit& hit) const {
    float best = t_max;
    bool found = false;
    if (rtc_scene_ != nullptr) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRayHit rh;
        init_rayhit(ray, t_max, rh);
        rtcIntersect1(rtc_scene_, &context, &rh);
        if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
            fill_embree_hit(rh, ray, hit);
            best = hit.t;
            found = true;
        }
    }
    for (const Plane& plane : scene_.planes) {
        const float t = plane_t(plane, ray);
        if (t > 0.0f && t < best) {
            best = t;
            found = true;
            hit.t = t;
            Vec3 p = ray.origin + t * ray.dir;
            p -= glm::dot(p - plane.point, plane.normal) * plane.normal;  // back onto the plane
            hit.position = p;
            hit.geometric_normal = plane.normal;
            hit.shading_normal = plane.normal;
            hit.material = plane.material;
        }
    }
    return found;
}

bool Accel::occluded(const Ray& ray, float t_max) const {
    for (const Plane& plane : scene_.planes) {
        const float t = plane_t(plane, ray);
        if (t > 0.0f && t < t_max) return true;
    }
    if (rtc_scene_ == nullptr) return false;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay r;
    r.org_x = ray.origin.x;
    r.org_y = ray.origin.y;
    r.org_z = ray.origin.z;
    r.dir_x = ray.dir.x;
    r.dir_y = ray.dir.y;
    r.dir_z = ray.dir.z;
    r.tnear = 0.0f;
    r.tfar = t_max;
    r.time = 0.0f;
    r.mask = 0xffffffffu;
    r.id = 0;
    r.flags = 0;
    rtcOccluded1(rtc_scene_, &context, &r);
    return r.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

}  // namespace fastrt
