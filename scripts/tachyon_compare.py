#!/usr/bin/env python3
"""Renders Tachyon example scenes with tachyon-nox and with fastrt --hard-shadows at the same
resolution, reports the PSNR of fastrt's image against Tachyon's, and lays the pairs side by
side in one PNG (Tachyon left, fastrt right).

    scripts/tachyon_compare.py [--scenes balls,teapot,...] [--size N] [--out DIR]
                               [--montage FILE] [--min-psnr SCENE=DB ...]

--size N renders at NxN instead of each scene's own resolution. With --min-psnr the exit code
is 1 when a scene falls below its bound (the ctest uses this). Both renderers use one sample
per pixel by default (--spp; fastrt jitters it, Tachyon does not), with the scene's own camera
and lights; a larger --spp compares nearly converged images, so the PSNR measures the shading
rather than where each program happens to sample sub-pixel detail.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

from tachyon_threaded import threaded_tachyon_env

SCENE_DIR = "/usr/share/doc/tachyon/examples/scenes"
DEFAULT_SCENES = "balls,teapot,tetra,dna,lattice,trypsin4pti"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenes", default=DEFAULT_SCENES)
    ap.add_argument("--size", type=int, default=0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--build", default=os.environ.get("FASTRT_BUILD_DIR", "build"))
    ap.add_argument("--out", default="build/tachyon_compare")
    ap.add_argument("--montage", default="")
    ap.add_argument("--min-psnr", nargs="*", default=[])
    ap.add_argument("--spp", type=int, default=1,
                    help="samples per pixel for both: tachyon-nox -aasamples SPP-1, fastrt "
                         "--sampling naive --spp SPP (1: each program's own 1-sample image)")
    ap.add_argument("--fastrt-args", default="", help="extra fastrt arguments, space-separated")
    o = ap.parse_args()

    if shutil.which("tachyon-nox") is None or not os.path.isdir(SCENE_DIR):
        print("tachyon_compare: tachyon-nox or tachyon-doc not installed: SKIP")
        return 77
    os.makedirs(o.out, exist_ok=True)
    fastrt = os.path.join(o.build, "fastrt")
    env = threaded_tachyon_env(o.out) or dict(os.environ)
    bounds = dict(b.split("=") for b in o.min_psnr)

    failures = []
    pairs = []
    print(f"{'scene':<14} {'PSNR dB':>8}  size")
    for name in o.scenes.split(","):
        # A bare name is a .dat file; a name with its extension (f117.ac) is taken as it is.
        scene = os.path.join(SCENE_DIR, name if os.path.splitext(name)[1] else f"{name}.dat")
        t_png = os.path.join(o.out, f"{name}-tachyon.png")
        f_png = os.path.join(o.out, f"{name}-fastrt.png")
        stats = os.path.join(o.out, f"{name}-fastrt.json")
        size = ["-res", str(o.size), str(o.size)] if o.size else []
        subprocess.run(["tachyon-nox", scene, "-numthreads", str(o.threads), "-aasamples",
                        str(o.spp - 1),
                        "-format", "PNG", "-o", t_png] + size, check=True, env=env,
                       stdout=subprocess.DEVNULL)
        fsize = ["--width", str(o.size), "--height", str(o.size)] if o.size else []
        subprocess.run([fastrt, scene, "-q", "--hard-shadows", "--threads", str(o.threads),
                        "--sampling", "naive", "--spp", str(o.spp),
                        "--reference", t_png, "--stats", stats, "-o", f_png] + fsize +
                       o.fastrt_args.split(), check=True)
        with open(stats) as f:
            report = json.load(f)
        error = report["error"]
        psnr = error["psnr_db"] if error["psnr_db"] is not None else float("inf")
        print(f"{name:<14} {psnr:8.2f}  {report['width']}x{report['height']}")
        pairs += [t_png, f_png]
        if name in bounds and psnr < float(bounds[name]):
            failures.append(f"{name}: PSNR {psnr:.2f} dB below {bounds[name]} dB")

    if o.montage:
        subprocess.run([os.path.join(o.build, "fastrt_montage"), "-o", o.montage, "--columns",
                        "4", "--cell-height", "256"] + pairs, check=True)
        print(f"montage: {o.montage} (pairs: Tachyon left, fastrt right)")
    for f in failures:
        print(f"tachyon_compare: FAIL {f}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
