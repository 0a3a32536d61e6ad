#!/usr/bin/env python3
"""Per-ray speed against the limit: fastrt's whole render beside its acceleration structure
alone (tools/ray_speed.cpp) for the same kinds of rays, in one run.

    scripts/bench/rays.py [--build build] [--threads 1] [--size 1024] [--repeats 3]
                          [--atoms 0] [--out /tmp/fastrt-rays] [SCENE...]

For each scene (default: tachyon-doc's balls.dat and teapot.dat; --atoms N adds a VMD-like
scene of N spheres, written under --out), interleaved R times: `fastrt --sampling naive --spp 1
--hard-shadows` at SIZE x SIZE (render_seconds and the rays by kind from --stats), and
`fastrt_ray_speed` (camera rays through the pixel centres, a shadow ray from every hit to every
light, a mirror ray from every hit; each kind timed alone). Prints M rays/s per thread: fastrt's
over all its rays, the structure's per kind, and the structure's time for fastrt's own mix of
rays (camera, shadow and secondary counts divided by the kinds' speeds), whose ratio to fastrt's
render time is what shading, sampling and bookkeeping cost on top of tracing. Medians.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from positions_cost import write_vmd_like  # noqa: E402

EXAMPLES = "/usr/share/doc/tachyon/examples/scenes"


def fastrt_render(build, scene, size, threads, stats):
    cmd = [os.path.join(build, "fastrt"), scene, "-q", "--width", str(size), "--height",
           str(size), "--threads", str(threads), "--spp", "1", "--sampling", "naive",
           "--hard-shadows", "-o", stats + ".png", "--stats", stats]
    subprocess.run(cmd, check=True)
    with open(stats) as f:
        j = json.load(f)
    return j["render_seconds"], j["rays"]


def structure_speed(build, scene, size, threads):
    cmd = [os.path.join(build, "fastrt_ray_speed"), scene, "--width", str(size), "--height",
           str(size), "--threads", str(threads), "--repeats", "1"]
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenes", nargs="*")
    ap.add_argument("--build", default="build")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--atoms", type=int, default=0, help="add a VMD-like scene of N spheres")
    ap.add_argument("--out", default="/tmp/fastrt-rays")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    scenes = a.scenes or [os.path.join(EXAMPLES, n) for n in ("balls.dat", "teapot.dat")]
    if a.atoms:
        big = os.path.join(a.out, f"vmd-{a.atoms}.dat")
        if not os.path.exists(big):
            write_vmd_like(big, a.atoms)
        scenes.append(big)

    print(f"{a.size}x{a.size}, 1 sample a pixel, hard shadows, {a.threads} thread(s), "
          f"medians of {a.repeats}; M rays/s per thread\n")
    print("| scene | fastrt, all rays | structure: camera | shadow | reflection | structure's "
          "time for fastrt's rays / fastrt's render time |")
    print("|---|---:|---:|---:|---:|---:|")
    for scene in scenes:
        runs = {"fastrt": [], "camera": [], "shadow": [], "reflection": [], "share": []}
        stats = os.path.join(a.out, "stats.json")
        for _ in range(a.repeats):
            seconds, rays = fastrt_render(a.build, scene, a.size, a.threads, stats)
            s = structure_speed(a.build, scene, a.size, a.threads)
            runs["fastrt"].append(rays["total"] / seconds / a.threads * 1e-6)
            for kind in ("camera", "shadow", "reflection"):
                runs[kind].append(s[kind]["mrays_per_thread"])
            # The structure's seconds for fastrt's own rays (corner and refinement rays are
            # camera rays; ambient occlusion rays are shadow rays).
            per_thread = {k: s[k]["mrays_per_thread"] * 1e6 * a.threads
                          for k in ("camera", "shadow", "reflection")}
            alone = ((rays["camera"] + rays["corner"] + rays["refinement"]) / per_thread["camera"]
                     + (rays["shadow"] + rays["ambient_occlusion"]) / per_thread["shadow"]
                     + rays["secondary"] / per_thread["reflection"])
            runs["share"].append(alone / seconds)
        m = {k: statistics.median(v) for k, v in runs.items()}
        print(f"| {os.path.basename(scene)} | {m['fastrt']:.2f} | {m['camera']:.2f} | "
              f"{m['shadow']:.2f} | {m['reflection']:.2f} | {m['share']:.2f} |")


if __name__ == "__main__":
    main()
