#!/usr/bin/env python3
"""What double-precision positions cost: two builds of fastrt side by side, interleaved, on
the default scene's render time and on a VMD-like 1M-sphere scene's load time and peak memory.

    scripts/bench/positions_cost.py --base BASE_BUILD [--build build] [--atoms 1000000]
                                    [--repeats 5] [--out /tmp/positions_cost]

BASE_BUILD is a build folder of the commit to compare with (for example a worktree of the
commit before positions became double). The 1M-sphere file (about 150 MB, the form VMD's
Tachyon exporter writes: a Sphere and an inline Texture per atom) is generated under --out,
outside the repository. Each repeat runs both builds on both scenes in turn; the table gives
medians and the ratio new / base. Render time is fastrt's own render_seconds (--stats), so the
start-up is left out; peak memory is the child's maximum resident set (GNU time).
"""
import argparse
import json
import os
import random
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vs_tachyon import run_timed  # noqa: E402  (GNU time: see run_timed)

# Element colours and radii, as a VMD CPK representation might give them.
ELEMENTS = [((0.25, 0.75, 0.75), 1.7), ((0.0, 0.0, 1.0), 1.55), ((1.0, 0.0, 0.0), 1.52),
            ((1.0, 1.0, 1.0), 1.2), ((1.0, 1.0, 0.0), 1.8)]


def write_vmd_like(path, atoms, seed=1):
    """A Tachyon file of `atoms` spheres on a jittered lattice, each with its inline texture."""
    rng = random.Random(seed)
    side = round(atoms ** (1.0 / 3.0)) + 1
    spacing = 2.2
    half = side * spacing / 2.0
    with open(path, "w") as f:
        f.write("BEGIN_SCENE\nRESOLUTION 1024 1024\n\nCamera\n  Projection Perspective\n"
                "  Zoom 1\n  Aspectratio 1\n  Antialiasing 0\n  Raydepth 6\n"
                f"  Center 0 0 {-3.2 * half:g}\n  Viewdir 0 0 1\n  Updir 0 1 0\nEnd_Camera\n\n"
                "Light Center 0.1 0.1 -1e4 Rad 0 Color 1 1 1\n"
                "Light Center -0.3 1.0 -1e4 Rad 0 Color 0.5 0.5 0.5\n"
                "Background 1 1 1\n\n")
        n = 0
        for i in range(side):
            for j in range(side):
                for k in range(side):
                    if n == atoms:
                        break
                    (c, r) = ELEMENTS[rng.randrange(len(ELEMENTS))]
                    x = i * spacing - half + rng.uniform(-0.4, 0.4)
                    y = j * spacing - half + rng.uniform(-0.4, 0.4)
                    z = k * spacing - half + rng.uniform(-0.4, 0.4)
                    f.write(f"Sphere \n  Center {x:g} {y:g} {z:g} \n  Rad {0.3 * r:g} \n"
                            "Texture\n  Ambient 0 Diffuse 0.65 Specular 0 Opacity 1\n"
                            f"  Phong Plastic 0.5 Phong_size 40 Color {c[0]:g} {c[1]:g} "
                            f"{c[2]:g} TexFunc 0\n\n")
                    n += 1
        f.write("END_SCENE\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", required=True)
    ap.add_argument("--build", default="build")
    ap.add_argument("--atoms", type=int, default=1000000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", default="/tmp/positions_cost")
    o = ap.parse_args()
    os.makedirs(o.out, exist_ok=True)
    big = os.path.join(o.out, f"spheres-{o.atoms}.dat")
    if not os.path.exists(big):
        write_vmd_like(big, o.atoms)
    builds = {"base": o.base, "new": o.build}
    results = {name: {"render": [], "big_wall": [], "big_load": [], "big_mib": []}
               for name in builds}
    for _ in range(o.repeats):
        for name, build in builds.items():
            fastrt = os.path.join(build, "fastrt")
            stats = os.path.join(o.out, f"{name}.json")
            run_timed([fastrt, "-q", "--threads", "2", "--width", "1600", "--height", "1200",
                       "-o", os.path.join(o.out, f"{name}-default.png"), "--stats", stats])
            with open(stats) as f:
                results[name]["render"].append(json.load(f)["render_seconds"])
            wall, mib = run_timed([fastrt, big, "-q", "--threads", "2", "--spp", "1",
                                   "--sampling", "naive", "-o",
                                   os.path.join(o.out, f"{name}-big.png"), "--stats", stats])
            with open(stats) as f:
                results[name]["big_load"].append(json.load(f)["load_seconds"])
            results[name]["big_wall"].append(wall)
            results[name]["big_mib"].append(mib)
    print(f"{o.repeats} interleaved runs each, medians; the 1M-sphere scene is {o.atoms} "
          f"spheres ({os.path.getsize(big) / 1e6:.0f} MB), 1024x1024, 1 sample a pixel")
    print("| measure | base | new | new / base |\n|---|---:|---:|---:|")
    rows = [("default scene 1600x1200, render s", "render", "%.3f"),
            (f"{o.atoms} spheres: load s", "big_load", "%.2f"),
            (f"{o.atoms} spheres: wall s", "big_wall", "%.2f"),
            (f"{o.atoms} spheres: peak MiB", "big_mib", "%.1f")]
    for label, key, form in rows:
        a = statistics.median(results["base"][key])
        b = statistics.median(results["new"][key])
        print(f"| {label} | {form % a} | {form % b} | {b / a:.3f} |")


if __name__ == "__main__":
    main()
