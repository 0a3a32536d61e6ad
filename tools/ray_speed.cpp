// fastrt_ray_speed: the acceleration structure's own speed, without shading or sampling, for the
// rays a one-sample-a-pixel render traces (scripts/bench/rays.py sets it beside fastrt's).
//
//   fastrt_ray_speed SCENE [--width W] [--height H] [--threads N] [--repeats R]
//
// Builds fastrt's Accel (Embree with its double-precision user geometry) for the scene and
// traces, each kind timed alone: a camera ray through every pixel centre; from every camera hit,
// a shadow ray to every light that has a position (point, rect and sphere lights' centres;
// directional lights along their direction); and a mirror reflection. Prints one JSON object
// with each kind's ray count and M rays/s per thread (the best of R repeats). Rays leave
// surfaces with fastrt's own origin offset, so the hits are those a render finds.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <limits>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_reduce.h>
#include <CLI/CLI.hpp>

#include "common/render/accel.h"
#include "common/render/camera_model.h"
#include "common/scene/scene_loader.h"

namespace {

using namespace fastrt;
using Clock = std::chrono::steady_clock;

struct SurfacePoint {
    Vec3 position;
    Vec3 normal;  // facing the incoming ray
    Vec3 incoming;
};

// A shadow ray's direction and length toward `light` from `p` (false: the light has no place).
bool toward_light(const Light& light, Vec3 p, Vec3& dir, float& distance) {
    if (light.type == LightType::Directional) {
        dir = -glm::normalize(light.direction);
        distance = std::numeric_limits<float>::infinity();
        return true;
    }
    Vec3 target = Vec3(light.position);
    if (light.type == LightType::Rect) {
        target = Vec3(light.corner) + 0.5f * (light.edge_u + light.edge_v);
    }
    const Vec3 to = target - p;
    distance = glm::length(to);
    if (!(distance > 0.0f)) return false;
    dir = to / distance;
    return true;
}

struct KindSpeed {
    std::uint64_t rays = 0;
    double best_seconds = std::numeric_limits<double>::infinity();
};

// Runs `trace(i)` (which returns the rays it traced) over [0, n) on the pool, `repeats` times;
// the rays of one pass and the best pass's seconds.
template <typename Trace>
KindSpeed best_of(int repeats, std::size_t n, const Trace& trace) {
    KindSpeed k;
    for (int rep = 0; rep < repeats; ++rep) {
        const auto t0 = Clock::now();
        k.rays = tbb::parallel_reduce(
            tbb::blocked_range<std::size_t>(0, n, 64), std::uint64_t{0},
            [&](const tbb::blocked_range<std::size_t>& r, std::uint64_t sum) {
                for (std::size_t i = r.begin(); i != r.end(); ++i) sum += trace(i);
                return sum;
            },
            [](std::uint64_t a, std::uint64_t b) { return a + b; });
        k.best_seconds =
            std::min(k.best_seconds, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    return k;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app("fastrt_ray_speed: the acceleration structure's speed alone, per ray kind");
    std::string path;
    int width = 0, height = 0, threads = 1, repeats = 3;
    app.add_option("scene", path, "Scene file (.json, .dat or .ac)")->required();
    app.add_option("--width", width, "Image width (default: the scene's)")
        ->check(CLI::Range(1, 16384));
    app.add_option("--height", height, "Image height (default: the scene's)")
        ->check(CLI::Range(1, 16384));
    app.add_option("--threads", threads, "Threads (default 1)")->check(CLI::Range(1, 1024));
    app.add_option("--repeats", repeats, "Repeats; each kind's best is kept (default 3)")
        ->check(CLI::Range(1, 100));
    CLI11_PARSE(app, argc, argv);

    try {
        Scene scene = load_scene_file(path);
        if (width > 0) scene.width = width;
        if (height > 0) scene.height = height;
        tbb::global_control pool(tbb::global_control::max_allowed_parallelism,
                                 static_cast<std::size_t>(threads));
        const auto build0 = Clock::now();
        const Accel accel(scene);
        const double build_seconds = std::chrono::duration<double>(Clock::now() - build0).count();
        const CameraModel camera(scene.camera, scene.width, scene.height);
        const std::size_t pixels = std::size_t(scene.width) * std::size_t(scene.height);

        std::vector<SurfacePoint> hits(pixels);
        std::vector<char> hit_any(pixels, 0);
        const KindSpeed camera_rays = best_of(repeats, pixels, [&](std::size_t i) -> std::uint64_t {
            const float x = float(i % std::size_t(scene.width)) + 0.5f;
            const float y = float(i / std::size_t(scene.width)) + 0.5f;
            const Ray ray = camera.generate(x, y);
            Hit hit;
            hit_any[i] = accel.intersect(ray, std::numeric_limits<float>::infinity(), hit);
            if (hit_any[i]) {
                const Vec3 n = glm::dot(hit.geometric_normal, ray.dir) < 0.0f
                                   ? hit.geometric_normal
                                   : -hit.geometric_normal;
                hits[i] = SurfacePoint{hit.position, n, ray.dir};
            }
            return 1;
        });
        const KindSpeed shadow_rays = best_of(repeats, pixels, [&](std::size_t i) -> std::uint64_t {
            if (!hit_any[i]) return 0;
            const SurfacePoint& s = hits[i];
            const Vec3 origin = offset_ray_origin(s.position, s.normal);
            std::uint64_t traced = 0;
            for (const Light& light : scene.lights) {
                Vec3 dir;
                float distance = 0.0f;
                if (!toward_light(light, origin, dir, distance)) continue;
                (void)accel.occluded(Ray{origin, dir}, distance);
                ++traced;
            }
            return traced;
        });
        const KindSpeed reflection_rays =
            best_of(repeats, pixels, [&](std::size_t i) -> std::uint64_t {
                if (!hit_any[i]) return 0;
                const SurfacePoint& s = hits[i];
                const Vec3 dir =
                    glm::normalize(s.incoming - 2.0f * glm::dot(s.incoming, s.normal) * s.normal);
                Hit hit;
                (void)accel.intersect(Ray{offset_ray_origin(s.position, s.normal), dir},
                                      std::numeric_limits<float>::infinity(), hit);
                return 1;
            });

        auto speed = [&](const KindSpeed& k) {
            return k.best_seconds > 0 ? double(k.rays) / k.best_seconds / threads * 1e-6 : 0.0;
        };
        std::printf(
            "{\"width\": %d, \"height\": %d, \"threads\": %d, "
            "\"build_seconds\": %.6f,\n \"camera\": {\"rays\": %llu, \"mrays_per_thread\": %.4f},\n"
            " \"shadow\": {\"rays\": %llu, \"mrays_per_thread\": %.4f},\n"
            " \"reflection\": {\"rays\": %llu, \"mrays_per_thread\": %.4f}}\n",
            scene.width, scene.height, threads, build_seconds,
            static_cast<unsigned long long>(camera_rays.rays), speed(camera_rays),
            static_cast<unsigned long long>(shadow_rays.rays), speed(shadow_rays),
            static_cast<unsigned long long>(reflection_rays.rays), speed(reflection_rays));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fastrt_ray_speed: %s\n", e.what());
        return 2;
    }
    return 0;
}
