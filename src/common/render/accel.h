// Ray queries against the scene's geometry: spheres, cylinders, rings and triangle meshes
// through Embree, infinite planes and infinite cylinders analytically (they have no bounding
// box). Thread-safe after construction.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include <embree3/rtcore.h>

#include "common/render/ray.h"
#include "common/scene/scene.h"

namespace fastrt {

class Accel {
  public:
    // Builds an Embree scene only when the scene has spheres, meshes, cylinders or rings
    // (invariant 4, docs/architecture.md).
    explicit Accel(const Scene& scene);
    ~Accel();
    Accel(const Accel&) = delete;
    Accel& operator=(const Accel&) = delete;

    // Nearest hit with t in (0, t_max); fills `hit` and returns true when there is one.
    bool intersect(const Ray& ray, float t_max, Hit& hit) const;

    // True when anything lies along the ray with t in (0, t_max).
    bool occluded(const Ray& ray, float t_max) const;

    bool has_embree_scene() const { return rtc_scene_ != nullptr; }
    // What Embree holds once the scene is built (the BVH and its copies of vertices), and the
    // most it held while building: its own allocations, as its memory monitor reports them.
    std::size_t embree_bytes() const { return memory_->now.load(); }
    std::size_t embree_peak_bytes() const { return memory_->peak.load(); }

  private:
    enum class GeometryKind : std::uint8_t { Spheres, Cylinders, Rings, Mesh };
    struct GeometryRef {
        GeometryKind kind;
        std::uint32_t index;  // mesh index for Mesh; unused otherwise (primID is the object)
    };

    // One Embree user geometry holding all `count` objects of a kind.
    void add_user_geometry(GeometryKind kind, std::size_t count, void* data,
                           RTCBoundsFunction bounds, RTCIntersectFunctionN intersect_fn,
                           RTCOccludedFunctionN occluded_fn);
    void fill_embree_hit(const RTCRayHit& rh, const Ray& ray, Hit& hit) const;

    struct EmbreeMemory {
        std::atomic<std::int64_t> now{0};
        std::atomic<std::int64_t> peak{0};
    };
    static bool monitor_memory(void* user, ssize_t bytes, bool post);

    const Scene& scene_;
    std::unique_ptr<EmbreeMemory> memory_ = std::make_unique<EmbreeMemory>();
    bool clips_ = false;  // some material has a clip group
    RTCDevice device_ = nullptr;
    RTCScene rtc_scene_ = nullptr;
    std::vector<GeometryRef> geometries_;  // indexed by Embree geometry ID
};

}  // namespace fastrt
