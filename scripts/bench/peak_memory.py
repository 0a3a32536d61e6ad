#!/usr/bin/env python3
"""Peak resident memory of fastrt (streamed PNG and film path) against tachyon-nox, and
fastrt's time from the end of the render to exit, on Tachyon's scenes at several sizes.

    scripts/bench/peak_memory.py [--build build] [--scenes balls,teapot] [--sizes 256,1024,2048]
                                 [--repeats 3] [--out build/peak_memory]

fastrt runs as vs_tachyon.py's 1-spp row does (--hard-shadows --spp 1 --sampling naive), once
as it is (the PNG is the only output, so it is streamed) and once with --preview-every 1e9,
which changes nothing in the image but keeps the whole film (a preview that never comes due).
tachyon-nox runs as Debian installs it (`tachyon-nox SCENE -res W H -format PNG -o FILE`).
Memory is each child's peak resident set from GNU time (median of --repeats); "after render" is fastrt's
wall_seconds - load_seconds - render_seconds from --stats (median). Prints a Markdown table.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vs_tachyon import SCENE_DIR, run_timed  # noqa: E402  (GNU time: see run_timed)


def peak_kib(cmd):
    return round(run_timed(cmd)[1] * 1024)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--scenes", default="balls,teapot")
    ap.add_argument("--sizes", default="256,1024,2048")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default="build/peak_memory")
    o = ap.parse_args()
    os.makedirs(o.out, exist_ok=True)
    fastrt = os.path.join(o.build, "fastrt")
    have_tachyon = subprocess.run(["which", "tachyon-nox"], capture_output=True).returncode == 0
    print("| scene | size | tachyon-nox KiB | fastrt streamed KiB | fastrt film KiB | "
          "after render, streamed ms | after render, film ms | PNG bytes fastrt / tachyon |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for name in o.scenes.split(","):
        scene = os.path.join(SCENE_DIR, f"{name}.dat")
        if not os.path.exists(scene):
            sys.exit(f"peak_memory: {scene} not found (apt-get install tachyon-doc)")
        for size in [int(s) for s in o.sizes.split(",")]:
            s = str(size)
            png = os.path.join(o.out, f"{name}-{s}.png")
            stats = os.path.join(o.out, f"{name}-{s}.json")
            row = {}
            for path, extra in (("streamed", []), ("film", ["--preview-every", "1e9"])):
                kib, after = [], []
                for _ in range(o.repeats):
                    kib.append(peak_kib([fastrt, scene, "-q", "--hard-shadows", "--spp", "1",
                                         "--sampling", "naive", "--width", s, "--height", s,
                                         "-o", png, "--stats", stats] + extra))
                    with open(stats) as f:
                        j = json.load(f)
                    after.append(j["wall_seconds"] - j["load_seconds"] - j["render_seconds"])
                row[path] = (statistics.median(kib), 1e3 * statistics.median(after))
            fastrt_bytes = os.path.getsize(png)
            t_kib, t_bytes = "-", "-"
            if have_tachyon:
                tpng = os.path.join(o.out, f"{name}-{s}-tachyon.png")
                t_kib = statistics.median(
                    peak_kib(["tachyon-nox", scene, "-res", s, s, "-format", "PNG", "-o", tpng])
                    for _ in range(o.repeats))
                t_bytes = os.path.getsize(tpng)
            print(f"| {name} | {size} | {t_kib} | {row['streamed'][0]} | {row['film'][0]} | "
                  f"{row['streamed'][1]:.1f} | {row['film'][1]:.1f} | {fastrt_bytes} / {t_bytes} |",
                  flush=True)


if __name__ == "__main__":
    main()
