#include "common/render/accel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/base/stop_request.h"
#include "common/render/clipping.h"
#include "common/render/cylinder_intersection.h"
#include "common/render/ring_intersection.h"
#include "common/render/sphere_intersection.h"
#include "common/scene/coordinate_limits.h"

namespace fastrt {
namespace {

// Transparent huge pages for Embree's build arrays and BVH (madvise): on a virtual machine a
// page fault costs microseconds, and a 1M-sphere BVH and its build arrays are 20000 pages.
const char* const kEmbreeConfig = "verbose=0,hugepages=1";

// Embree's SAH build (HIGH) of a VMD-sized scene takes longer than its render and holds 32
// bytes a primitive of build records on top of the BVH; its Morton build (LOW) takes about half
// the time and 45 bytes a sphere less at 1M spheres, for a somewhat slower tree (docs/results.md,
// "VMD-sized scenes"). Only hits at exactly equal distances could tell the trees apart.
constexpr std::size_t kLowQualityPrimitives = 500000;

std::size_t embree_primitives(const Scene& scene) {
    std::size_t n = scene.spheres.size() + scene.cylinders.size() + scene.rings.size();
    for (const Mesh& m : scene.meshes) n += m.triangles.size();
    return n;
}

RTCBuildQuality build_quality_for(std::size_t primitives) {
    return primitives > kLowQualityPrimitives ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_HIGH;
}

void throw_on_embree_error(RTCDevice device, const char* what) {
    const RTCError err = rtcGetDeviceError(device);
    if (err != RTC_ERROR_NONE) {
        throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                                 std::to_string(static_cast<int>(err)) + ")");
    }
}

// Embree calls this from its build threads; false cancels the build, so a stop request ends
// the BVH build of a big mesh at once instead of after it.
bool continue_build(void*, double) {
    return !stop_requested();
}

// Embree asserts (and aborts) on a ray whose origin or direction has a component beyond its
// FLT_LARGE, 1.844e18, or that is NaN. Geometry in Embree lies within 3e17 of the camera
// (coordinate_limits.h), so such a ray is traced against the analytic surfaces alone.
constexpr float kEmbreeLargest = 1.844e18f;

bool embree_takes(const Ray& ray) {
    for (int i = 0; i < 3; ++i) {
        if (!(std::fabs(ray.origin[i]) <= kEmbreeLargest &&
              std::fabs(ray.dir[i]) <= kEmbreeLargest))
            return false;
    }
    return true;
}

// Planes and infinite cylinders have no bounds: a grazing ray meets them arbitrarily far
// away, and the shadow or reflection ray from there would start beyond Embree's range. They
// are surfaces only within kMaxHitCoordinate of the camera on each axis.
bool within_hit_range(glm::dvec3 p) {
    return std::fabs(p.x) <= kMaxHitCoordinate && std::fabs(p.y) <= kMaxHitCoordinate &&
           std::fabs(p.z) <= kMaxHitCoordinate;
}

glm::dvec3 point_at(const Ray& ray, double t) {
    return glm::dvec3(ray.origin) + t * glm::dvec3(ray.dir);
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
    return glm::dot(Vec3(plane.point) - ray.origin, plane.normal) / denom;
}

// ---- Embree user geometry: the callbacks common to spheres, cylinders and rings ----

// The user data of each user geometry is the scene's vector of its primitives.
template <class Primitive>
const Primitive& primitive_of(void* user, unsigned prim_id) {
    return (*static_cast<const std::vector<Primitive>*>(user))[prim_id];
}

// ---- spheres as Embree user geometry, intersected in double precision ----

// Embree builds the BVH on its own (TBB) threads, which call sphere_bounds. The scene data they
// read was written before the build started, and the build is over when rtcCommitScene
// returns; these release/acquire pairs make both orderings visible to ThreadSanitizer, which
// cannot see Embree's internal hand-offs. (A few atomic operations per sphere, once per build.)
std::atomic<unsigned> g_build_handoff{0};

// The float at or below (above) a double: bounds are rounded outwards.
float float_below(double x) {
    const auto f = static_cast<float>(x);
    return double(f) > x ? std::nextafter(f, -INFINITY) : f;
}
float float_above(double x) {
    const auto f = static_cast<float>(x);
    return double(f) < x ? std::nextafter(f, INFINITY) : f;
}

void sphere_bounds(const RTCBoundsFunctionArguments* args) {
    g_build_handoff.load(std::memory_order_acquire);
    const Sphere& s = primitive_of<Sphere>(args->geometryUserPtr, args->primID);
    // Widen a little so that float traversal never cuts off the sphere's extreme points.
    const double r = double(s.radius) * (1.0 + 1e-6);
    RTCBounds* b = args->bounds_o;
    b->lower_x = float_below(s.center.x - r);
    b->lower_y = float_below(s.center.y - r);
    b->lower_z = float_below(s.center.z - r);
    b->upper_x = float_above(s.center.x + r);
    b->upper_y = float_above(s.center.y + r);
    b->upper_z = float_above(s.center.z + r);
    g_build_handoff.fetch_add(1, std::memory_order_release);
}

glm::dvec3 ray_org(RTCRayN* ray, unsigned n) {
    return {RTCRayN_org_x(ray, n, 0), RTCRayN_org_y(ray, n, 0), RTCRayN_org_z(ray, n, 0)};
}
glm::dvec3 ray_dir(RTCRayN* ray, unsigned n) {
    return {RTCRayN_dir_x(ray, n, 0), RTCRayN_dir_y(ray, n, 0), RTCRayN_dir_z(ray, n, 0)};
}

// Records a user-geometry hit at `t` (Embree calls the callbacks from rtcIntersect1 /
// rtcOccluded1 only, so N = 1). fill_embree_hit recomputes position and normal.
void report_user_hit(const RTCIntersectFunctionNArguments* args, double t) {
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCRayN_tfar(ray, args->N, 0) = static_cast<float>(t);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
    RTCHitN_u(hit, args->N, 0) = 0.0f;
    RTCHitN_v(hit, args->N, 0) = 0.0f;
    RTCHitN_primID(hit, args->N, 0) = args->primID;
    RTCHitN_geomID(hit, args->N, 0) = args->geomID;
    RTCHitN_instID(hit, args->N, 0, 0) = args->context->instID[0];
}

// The intersect and occluded callbacks of a user geometry whose primitive's hit parameter is
// HitT(primitive, ray, n): the parameter in [tnear, tfar], or negative for none. HitT is a
// template argument, not a pointer read at run time, so each instantiation inlines it as the
// hand-written callbacks did.
template <class Primitive, double (*HitT)(const Primitive&, RTCRayN*, unsigned)>
void user_intersect(const RTCIntersectFunctionNArguments* args) {
    if (!args->valid[0]) return;
    const Primitive& p = primitive_of<Primitive>(args->geometryUserPtr, args->primID);
    const double t = HitT(p, RTCRayHitN_RayN(args->rayhit, args->N), args->N);
    if (t >= 0.0) report_user_hit(args, t);
}

template <class Primitive, double (*HitT)(const Primitive&, RTCRayN*, unsigned)>
void user_occluded(const RTCOccludedFunctionNArguments* args) {
    if (!args->valid[0]) return;
    const Primitive& p = primitive_of<Primitive>(args->geometryUserPtr, args->primID);
    if (HitT(p, args->ray, args->N) >= 0.0) RTCRayN_tfar(args->ray, args->N, 0) = -INFINITY;
}

// Rounds a double box outwards to float and widens it by a few ULPs, so that neither the
// conversion nor float traversal ever cuts off the primitive's extreme points.
void store_bounds(const glm::dvec3& lo, const glm::dvec3& hi, RTCBounds* b) {
    constexpr int kUlps = 4;
    float l[3], h[3];
    for (int a = 0; a < 3; ++a) {
        l[a] = static_cast<float>(lo[a]);
        h[a] = static_cast<float>(hi[a]);
        for (int i = 0; i < kUlps; ++i) {
            l[a] = std::nextafter(l[a], -INFINITY);
            h[a] = std::nextafter(h[a], INFINITY);
        }
    }
    b->lower_x = l[0];
    b->lower_y = l[1];
    b->lower_z = l[2];
    b->upper_x = h[0];
    b->upper_y = h[1];
    b->upper_z = h[2];
}

// Half extent, along each world axis, of a circle of `radius` perpendicular to unit `n`.
glm::dvec3 circle_extent(const glm::dvec3& n, double radius) {
    glm::dvec3 e;
    for (int a = 0; a < 3; ++a) e[a] = radius * std::sqrt(std::max(0.0, 1.0 - n[a] * n[a]));
    return e * (1.0 + 1e-9);  // the unit normal is unit only to rounding
}

double sphere_hit_in(const Sphere& s, const glm::dvec3& org, const glm::dvec3& dir, double t_min,
                     double t_max) {
    return intersect_sphere(org, dir, glm::dvec3(s.center), s.radius, t_min, t_max);
}

// ---- finite open cylinders as Embree user geometry (cylinder_intersection.h) ----

// The unit axis and length of a cylinder, in double.
struct CylinderFrame {
    glm::dvec3 base, axis;
    double length;
};
CylinderFrame cylinder_frame(const Cylinder& c) {
    const glm::dvec3 a(c.axis);
    const double len = glm::length(a);
    return {glm::dvec3(c.base), len > 0.0 ? a / len : glm::dvec3(0, 1, 0), len};
}

void cylinder_bounds(const RTCBoundsFunctionArguments* args) {
    g_build_handoff.load(std::memory_order_acquire);
    const Cylinder& c = primitive_of<Cylinder>(args->geometryUserPtr, args->primID);
    const CylinderFrame f = cylinder_frame(c);
    // The shell is swept by the circle at the base along the axis: its box is that of the
    // two end circles.
    const glm::dvec3 e = circle_extent(f.axis, c.radius);
    const glm::dvec3 top = f.base + glm::dvec3(c.axis);
    store_bounds(glm::min(f.base, top) - e, glm::max(f.base, top) + e, args->bounds_o);
    g_build_handoff.fetch_add(1, std::memory_order_release);
}

double cylinder_hit_in(const Cylinder& c, const glm::dvec3& org, const glm::dvec3& dir,
                       double t_min, double t_max) {
    const CylinderFrame f = cylinder_frame(c);
    if (!(f.length > 0.0)) return -1.0;
    return intersect_cylinder(org, dir, f.base, f.axis, f.length, c.radius, t_min, t_max);
}

// ---- rings as Embree user geometry (ring_intersection.h) ----

void ring_bounds(const RTCBoundsFunctionArguments* args) {
    g_build_handoff.load(std::memory_order_acquire);
    const Ring& r = primitive_of<Ring>(args->geometryUserPtr, args->primID);
    const glm::dvec3 c(r.center);
    const glm::dvec3 e = circle_extent(glm::dvec3(r.normal), r.outer);
    store_bounds(c - e, c + e, args->bounds_o);
    g_build_handoff.fetch_add(1, std::memory_order_release);
}

double ring_hit_in(const Ring& r, const glm::dvec3& org, const glm::dvec3& dir, double t_min,
                   double t_max) {
    return intersect_ring(org, dir, glm::dvec3(r.center), glm::dvec3(r.normal), r.inner, r.outer,
                          t_min, t_max);
}

// The hit parameter of a user-geometry primitive within the Embree ray's [tnear, tfar].
template <class Primitive,
          double (*HitIn)(const Primitive&, const glm::dvec3&, const glm::dvec3&, double, double)>
double ray_hit_t(const Primitive& p, RTCRayN* ray, unsigned n) {
    return HitIn(p, ray_org(ray, n), ray_dir(ray, n), RTCRayN_tnear(ray, n, 0),
                 RTCRayN_tfar(ray, n, 0));
}

// ---- infinite cylinders, analytic like planes ----

// The stored axis is unit only to float precision; renormalised in double, the projection onto
// the perpendicular plane stays exact for points far along the axis.
glm::dvec3 unit_axis(const InfiniteCylinder& c) {
    return glm::normalize(glm::dvec3(c.axis));
}

double infinite_cylinder_hit_in(const InfiniteCylinder& c, const glm::dvec3& org,
                                const glm::dvec3& dir, double t_min, double t_max) {
    return intersect_cylinder(org, dir, glm::dvec3(c.point), unit_axis(c),
                              std::numeric_limits<double>::infinity(), c.radius, t_min, t_max);
}

// The first hit in (0, t_max), with clip groups the first one they keep.
double infinite_cylinder_t(const InfiniteCylinder& c, const Ray& ray, float t_max,
                           const Scene* clipping) {
    const glm::dvec3 org(ray.origin), dir(ray.dir);
    if (clipping == nullptr) return infinite_cylinder_hit_in(c, org, dir, 0.0, t_max);
    return first_kept_t<InfiniteCylinder, infinite_cylinder_hit_in>(c, *clipping, org, dir, 0.0,
                                                                    t_max);
}

// ---- clip groups (clipping.h): only scenes with clipped materials install any of this ----

// In a scene with clip groups the user data of each user geometry is the Scene itself (whose
// materials and clip groups the callbacks need); these adapt the other callbacks to it, so
// that every query, present or future, sees clipped hits skipped without a special context.
template <class Primitive>
const std::vector<Primitive>& items_of(const Scene& s);
template <>
const std::vector<Sphere>& items_of<Sphere>(const Scene& s) {
    return s.spheres;
}
template <>
const std::vector<Cylinder>& items_of<Cylinder>(const Scene& s) {
    return s.cylinders;
}
template <>
const std::vector<Ring>& items_of<Ring>(const Scene& s) {
    return s.rings;
}

const Scene& scene_of(void* user) {
    return *static_cast<const Scene*>(user);
}

template <class Primitive, void (*Bounds)(const RTCBoundsFunctionArguments*)>
void clipped_bounds(const RTCBoundsFunctionArguments* args) {
    RTCBoundsFunctionArguments own = *args;
    own.geometryUserPtr =
        const_cast<std::vector<Primitive>*>(&items_of<Primitive>(scene_of(args->geometryUserPtr)));
    Bounds(&own);
}

template <class Primitive,
          double (*HitIn)(const Primitive&, const glm::dvec3&, const glm::dvec3&, double, double)>
double kept_hit_t(void* user, unsigned prim_id, RTCRayN* ray, unsigned n) {
    const Scene& scene = scene_of(user);
    return first_kept_t<Primitive, HitIn>(items_of<Primitive>(scene)[prim_id], scene,
                                          ray_org(ray, n), ray_dir(ray, n),
                                          RTCRayN_tnear(ray, n, 0), RTCRayN_tfar(ray, n, 0));
}

template <class Primitive,
          double (*HitIn)(const Primitive&, const glm::dvec3&, const glm::dvec3&, double, double)>
void clipped_user_intersect(const RTCIntersectFunctionNArguments* args) {
    if (!args->valid[0]) return;
    const double t = kept_hit_t<Primitive, HitIn>(args->geometryUserPtr, args->primID,
                                                  RTCRayHitN_RayN(args->rayhit, args->N), args->N);
    if (t >= 0.0) report_user_hit(args, t);
}

template <class Primitive,
          double (*HitIn)(const Primitive&, const glm::dvec3&, const glm::dvec3&, double, double)>
void clipped_user_occluded(const RTCOccludedFunctionNArguments* args) {
    if (!args->valid[0]) return;
    if (kept_hit_t<Primitive, HitIn>(args->geometryUserPtr, args->primID, args->ray, args->N) >=
        0.0) {
        RTCRayN_tfar(args->ray, args->N, 0) = -INFINITY;
    }
}

// The user data and callbacks of a kind of primitive: the plain ones, or with clip groups
// the ones that skip clipped roots.
struct UserCallbacks {
    void* data;
    RTCBoundsFunction bounds;
    RTCIntersectFunctionN intersect;
    RTCOccludedFunctionN occluded;
};

template <class Primitive, void (*Bounds)(const RTCBoundsFunctionArguments*),
          double (*HitIn)(const Primitive&, const glm::dvec3&, const glm::dvec3&, double, double)>
UserCallbacks callbacks_for(const Scene& scene, bool clips) {
    if (clips) {
        return {const_cast<Scene*>(&scene), clipped_bounds<Primitive, Bounds>,
                clipped_user_intersect<Primitive, HitIn>, clipped_user_occluded<Primitive, HitIn>};
    }
    return {const_cast<std::vector<Primitive>*>(&items_of<Primitive>(scene)), Bounds,
            user_intersect<Primitive, ray_hit_t<Primitive, HitIn>>,
            user_occluded<Primitive, ray_hit_t<Primitive, HitIn>>};
}

}  // namespace

Accel::Accel(const Scene& scene) : scene_(scene), clips_(scene_clips(scene)) {
    if (scene.spheres.empty() && scene.meshes.empty() && scene.cylinders.empty() &&
        scene.rings.empty()) {
        return;
    }

    device_ = rtcNewDevice(kEmbreeConfig);
    if (device_ == nullptr) throw std::runtime_error("Embree: cannot create a device");
    rtcSetDeviceMemoryMonitorFunction(device_, monitor_memory, memory_.get());
    rtc_scene_ = rtcNewScene(device_);
    // Robust traversal: no cracks between triangles that share an edge.
    rtcSetSceneFlags(rtc_scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(rtc_scene_, build_quality_for(embree_primitives(scene)));

    // User geometry: Embree's own spheres (and its curves) intersect in single precision,
    // which turns a ground sphere of radius 1e6 into shadow acne (sphere_intersection.h).
    // With clip groups, every user geometry takes the callbacks that skip clipped roots.
    if (!scene.spheres.empty()) {
        const UserCallbacks c = callbacks_for<Sphere, sphere_bounds, sphere_hit_in>(scene, clips_);
        add_user_geometry(GeometryKind::Spheres, scene.spheres.size(), c.data, c.bounds,
                          c.intersect, c.occluded);
    }
    if (!scene.cylinders.empty()) {
        const UserCallbacks c =
            callbacks_for<Cylinder, cylinder_bounds, cylinder_hit_in>(scene, clips_);
        add_user_geometry(GeometryKind::Cylinders, scene.cylinders.size(), c.data, c.bounds,
                          c.intersect, c.occluded);
    }
    if (!scene.rings.empty()) {
        const UserCallbacks c = callbacks_for<Ring, ring_bounds, ring_hit_in>(scene, clips_);
        add_user_geometry(GeometryKind::Rings, scene.rings.size(), c.data, c.bounds, c.intersect,
                          c.occluded);
    }
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        if (mesh.triangles.empty()) continue;  // nothing to hit, and no index array to share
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
        // The scene's own index array, shared: a copy would be 12 bytes a triangle more, kept
        // for the whole render (the scene outlives the Accel and never changes).
        static_assert(sizeof(UVec3) == 3 * sizeof(unsigned), "UINT3 indices");
        rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   mesh.triangles.data(), 0, sizeof(UVec3), mesh.triangles.size());
        if (const ClipGroup* group = clip_group_of(scene, mesh.material)) {
            rtcSetGeometryUserData(geom, const_cast<ClipGroup*>(group));
            rtcSetGeometryIntersectFilterFunction(geom, clip_filter);
            rtcSetGeometryOccludedFilterFunction(geom, clip_filter);
        }
        rtcCommitGeometry(geom);
        const unsigned id = rtcAttachGeometry(rtc_scene_, geom);
        rtcReleaseGeometry(geom);
        if (geometries_.size() <= id) geometries_.resize(id + 1);
        geometries_[id] = GeometryRef{GeometryKind::Mesh, static_cast<std::uint32_t>(m)};
    }
    rtcSetSceneProgressMonitorFunction(rtc_scene_, continue_build, nullptr);
    g_build_handoff.fetch_add(1, std::memory_order_release);
    rtcCommitScene(rtc_scene_);
    g_build_handoff.load(std::memory_order_acquire);
    if (stop_requested()) {
        // The constructor does not finish, so the destructor will not release these.
        rtcReleaseScene(std::exchange(rtc_scene_, nullptr));
        rtcReleaseDevice(std::exchange(device_, nullptr));
        throw StopRequested(stop_request_signal());
    }
    throw_on_embree_error(device_, "building the scene");
}

void Accel::add_user_geometry(GeometryKind kind, std::size_t count, void* data,
                              RTCBoundsFunction bounds, RTCIntersectFunctionN intersect_fn,
                              RTCOccludedFunctionN occluded_fn) {
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(count));
    rtcSetGeometryUserData(geom, data);
    rtcSetGeometryBoundsFunction(geom, bounds, nullptr);
    rtcSetGeometryIntersectFunction(geom, intersect_fn);
    rtcSetGeometryOccludedFunction(geom, occluded_fn);
    rtcCommitGeometry(geom);
    const unsigned id = rtcAttachGeometry(rtc_scene_, geom);
    rtcReleaseGeometry(geom);
    if (geometries_.size() <= id) geometries_.resize(id + 1);
    geometries_[id] = GeometryRef{kind, 0};
}

bool Accel::monitor_memory(void* user, ssize_t bytes, bool) {
    auto* m = static_cast<EmbreeMemory*>(user);
    const std::int64_t now = m->now.fetch_add(bytes, std::memory_order_relaxed) + bytes;
    std::int64_t peak = m->peak.load(std::memory_order_relaxed);
    while (now > peak && !m->peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
    }
    return true;  // never refuses an allocation
}

Accel::~Accel() {
    if (rtc_scene_ != nullptr) rtcReleaseScene(rtc_scene_);
    if (device_ != nullptr) rtcReleaseDevice(device_);
}

// The user geometry's hit parameter, computed in double but kept by Embree as a float, again
// in double: the root of `hit_in` within the float's rounding. A float t is exact to 6e-8 of
// itself, more than the whole of a sphere of radius 1e-4 seen from 1e4; origin + t * dir with
// the float t would land beside the surface and turn its normal sideways.
template <class Primitive,
          double (*HitIn)(const Primitive&, const glm::dvec3&, const glm::dvec3&, double, double)>
double refined_t(const Primitive& p, const glm::dvec3& org, const glm::dvec3& dir, float t) {
    const double slack = 2.5e-7 * double(t) + 1e-30;
    const double exact = HitIn(p, org, dir, double(t) - slack, double(t) + slack);
    return exact >= 0.0 ? exact : double(t);
}

void Accel::fill_embree_hit(const RTCRayHit& rh, const Ray& ray, Hit& hit) const {
    const GeometryRef ref = geometries_[rh.hit.geomID];
    hit.t = rh.ray.tfar;
    hit.color = Vec3(1.0f);
    const glm::dvec3 org(ray.origin), dir(ray.dir);
    const glm::dvec3 p = org + double(hit.t) * dir;
    if (ref.kind == GeometryKind::Cylinders) {
        const Cylinder& c = scene_.cylinders[rh.hit.primID];
        const CylinderFrame f = cylinder_frame(c);
        const double t = refined_t<Cylinder, cylinder_hit_in>(c, org, dir, hit.t);
        const CylinderPoint cp =
            project_onto_cylinder(org + t * dir, f.base, f.axis, c.radius, -dir);
        hit.position = Vec3(cp.position);
        hit.geometric_normal = Vec3(cp.normal);
        hit.shading_normal = hit.geometric_normal;
        hit.material = c.material;
        return;
    }
    if (ref.kind == GeometryKind::Rings) {
        const Ring& r = scene_.rings[rh.hit.primID];
        hit.position = Vec3(project_onto_ring_plane(p, glm::dvec3(r.center), glm::dvec3(r.normal)));
        hit.geometric_normal = r.normal;
        hit.shading_normal = r.normal;
        hit.material = r.material;
        return;
    }
    if (ref.kind == GeometryKind::Spheres) {
        const Sphere& s = scene_.spheres[rh.hit.primID];
        // Re-project onto the sphere in double precision: origin + t * dir drifts off the
        // surface with distance, and for a huge sphere centre + r * n cancels in float.
        const glm::dvec3 c(s.center);
        const double t = refined_t<Sphere, sphere_hit_in>(s, org, dir, hit.t);
        const glm::dvec3 v = org + t * dir - c;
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
    hit.position = Vec3(double(w) * mesh.positions[tri.x] + double(u) * mesh.positions[tri.y] +
                        double(v) * mesh.positions[tri.z]);
    Vec3 ng(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    const float ng_len = glm::length(ng);
    ng = ng_len > 0.0f ? ng / ng_len : -ray.dir;
    hit.geometric_normal = ng;
    hit.shading_normal = ng;
    if (!mesh.normals.empty()) {
        const Vec3 ns = w * mesh.normals[tri.x] + u * mesh.normals[tri.y] + v * mesh.normals[tri.z];
        const float ns_len = glm::length(ns);
        if (ns_len > 0.0f) {
            // Onto the geometric normal's side, or (Tachyon) the side the winding gives it:
            // shading then flips it with the geometric normal wherever the viewer is behind.
            const Vec3 side = mesh.normals_follow_winding
                                  ? Vec3(glm::cross(mesh.positions[tri.y] - mesh.positions[tri.x],
                                                    mesh.positions[tri.z] - mesh.positions[tri.x]))
                                  : ns;
            hit.shading_normal = glm::dot(side, ng) < 0.0f ? -ns / ns_len : ns / ns_len;
        }
    }
    if (!mesh.colors.empty()) {
        hit.color = w * mesh.colors[tri.x] + u * mesh.colors[tri.y] + v * mesh.colors[tri.z];
    }
    hit.material = mesh.material;
}

bool Accel::intersect(const Ray& ray, float t_max, Hit& hit) const {
    float best = t_max;
    bool found = false;
    if (rtc_scene_ != nullptr && embree_takes(ray)) {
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
        if (t > 0.0f && t < best && within_hit_range(point_at(ray, t))) {
            if (clips_ && clipped_at(scene_, plane.material, point_at(ray, t))) continue;
            best = t;
            found = true;
            hit.t = t;
            Vec3 p = ray.origin + t * ray.dir;
            p -= glm::dot(p - Vec3(plane.point), plane.normal) * plane.normal;  // back onto it
            hit.position = p;
            hit.geometric_normal = plane.normal;
            hit.shading_normal = plane.normal;
            hit.material = plane.material;
            hit.color = Vec3(1.0f);
        }
    }
    for (const InfiniteCylinder& c : scene_.infinite_cylinders) {
        const double t = infinite_cylinder_t(c, ray, best, clips_ ? &scene_ : nullptr);
        if (t < 0.0 || !within_hit_range(point_at(ray, t))) continue;
        best = static_cast<float>(t);
        found = true;
        hit.t = best;
        const glm::dvec3 p = glm::dvec3(ray.origin) + t * glm::dvec3(ray.dir);
        const CylinderPoint cp = project_onto_cylinder(p, glm::dvec3(c.point), unit_axis(c),
                                                       c.radius, -glm::dvec3(ray.dir));
        hit.position = Vec3(cp.position);
        hit.geometric_normal = Vec3(cp.normal);
        hit.shading_normal = hit.geometric_normal;
        hit.material = c.material;
        hit.color = Vec3(1.0f);
    }
    return found;
}

bool Accel::occluded(const Ray& ray, float t_max) const {
    for (const Plane& plane : scene_.planes) {
        const float t = plane_t(plane, ray);
        if (t > 0.0f && t < t_max && within_hit_range(point_at(ray, t))) {
            if (clips_ && clipped_at(scene_, plane.material, point_at(ray, t))) continue;
            return true;
        }
    }
    for (const InfiniteCylinder& c : scene_.infinite_cylinders) {
        const double t = infinite_cylinder_t(c, ray, t_max, clips_ ? &scene_ : nullptr);
        if (t >= 0.0 && within_hit_range(point_at(ray, t))) return true;
    }
    if (rtc_scene_ == nullptr || !embree_takes(ray)) return false;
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
