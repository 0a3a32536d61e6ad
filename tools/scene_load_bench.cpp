// fastrt_load_bench: CPU seconds of loading a scene file (the parse and scene set-up, one
// thread) and wall seconds of building its acceleration structure, with the text's MB/s and
// the process's peak resident set. CPU time, not wall, for the load: steadier on a shared
// machine. Behind scripts/bench/big_scene.py's numbers in docs/results.md.
//
//     build/fastrt_load_bench SCENE [--repeats 5] [--no-accel]
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/render/accel.h"
#include "common/scene/scene_loader.h"

using namespace fastrt;

namespace {

double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"CPU seconds of loading a scene, wall seconds of its BVH build"};
    std::string path;
    int repeats = 5;
    bool no_accel = false;
    app.add_option("scene", path, "scene file")->required();
    app.add_option("--repeats", repeats, "loads (median)")->check(CLI::Range(1, 1000));
    app.add_flag("--no-accel", no_accel, "load only");
    CLI11_PARSE(app, argc, argv);

    std::vector<double> load, accel;
    std::size_t embree_bytes = 0, embree_peak = 0;
    std::size_t primitives = 0;
    for (int i = 0; i < repeats; ++i) {
        const double t0 = cpu_seconds();
        const Scene scene = load_scene_file(path, SceneLoadOptions{});
        load.push_back(cpu_seconds() - t0);
        primitives = scene.spheres.size() + scene.cylinders.size() + scene.rings.size();
        for (const Mesh& m : scene.meshes) primitives += m.triangles.size();
        if (!no_accel) {
            const auto w0 = std::chrono::steady_clock::now();
            const Accel a(scene);
            accel.push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
            embree_bytes = a.embree_bytes();
            embree_peak = a.embree_peak_bytes();
        }
    }
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const double mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
    const double l = median(load);
    std::printf("load_cpu_s %.4f MB %.1f MB_per_s %.1f primitives %zu", l, mb, mb / l, primitives);
    if (!accel.empty()) {
        const double n = static_cast<double>(std::max<std::size_t>(primitives, 1));
        std::printf(" accel_wall_s %.4f embree_bytes_per_primitive %.1f (peak %.1f)", median(accel),
                    static_cast<double>(embree_bytes) / n, static_cast<double>(embree_peak) / n);
    }
    std::printf(" peak_MiB %.1f\n", static_cast<double>(ru.ru_maxrss) / 1024.0);
    return 0;
}
