#!/usr/bin/env python3
"""Depth of field: error against time for naive sampling and the adaptive refinement, with the
lens's noise at the pixel corners (corner_lens_samples = max(2, --corner-sample-factor x --spp / 4))
allowed for by the noise-aware test or not (--aa-noise-sigmas 0).

    scripts/bench/dof_error_vs_time.py [--build build] [--scene FILE] [--size 480x360]
                                       [--reference-spp 256] [--out build/dof_error_vs_time]

Renders a converged naive reference with another seed, then each configuration on 2 threads,
and prints a Markdown table: wall time, rays, refined pixels and PSNR (sRGB 8-bit) against the
reference.
"""
import argparse
import json
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SCENE = os.path.join(HERE, "..", "..", "tests", "scenes", "tachyon_features",
                             "dof_tachyon.dat")


def run(fastrt, scene, size, args, out, tag):
    stats = os.path.join(out, f"{tag}.json")
    cmd = [fastrt, scene, "-q", "--hard-shadows", "--threads", "2", "--width", str(size[0]),
           "--height", str(size[1]), "-o", os.path.join(out, f"{tag}.png"),
           "--stats", stats] + args
    subprocess.run(cmd, check=True)
    with open(stats) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--scene", default=DEFAULT_SCENE)
    ap.add_argument("--size", default="480x360")
    ap.add_argument("--reference-spp", type=int, default=256)
    ap.add_argument("--out", default="build/dof_error_vs_time")
    o = ap.parse_args()
    os.makedirs(o.out, exist_ok=True)
    fastrt = os.path.join(o.build, "fastrt")
    size = tuple(int(v) for v in o.size.split("x"))
    ref = os.path.join(o.out, "reference.png")
    run(fastrt, o.scene, size, ["--sampling", "naive", "--spp", str(o.reference_spp),
                                "--seed", "7777777"], o.out, "reference")
    configs = []
    for n in (4, 9, 16, 36):
        configs.append((f"naive {n}", ["--sampling", "naive", "--spp", str(n)]))
    for n in (4, 9, 16):
        for f in (1, 2, 4):
            configs.append((f"adaptive {n}, f {f}: {max(2, f * n // 4)} lens pts/corner",
                            ["--spp", str(n), "--corner-sample-factor", str(f)]))
        configs.append((f"adaptive {n}, f 4, plain test (k 0)",
                        ["--spp", str(n), "--aa-noise-sigmas", "0"]))
    print("| configuration | wall s | rays | refined px | PSNR dB |")
    print("|---|---:|---:|---:|---:|")
    for i, (name, args) in enumerate(configs):
        s = run(fastrt, o.scene, size, args + ["--reference", ref], o.out, f"run{i}")
        print(f"| {name} | {s['render_seconds']:.3f} | {s['rays']['total']:,} | "
              f"{s['refined_pixels']:,} | {s['error']['psnr_db']:.2f} |")


if __name__ == "__main__":
    main()
