#!/usr/bin/env python3
"""Times the default scene in the paper's configurations, side by side in one run.

Prints the median wall time of each configuration over --repeats runs, its ray counts, and
its speed-up against the naive single-thread row. The machine is shared and noisy: read the
ratios, not the absolute seconds.

    scripts/bench/default_scene.py [--fastrt build/fastrt] [--width 800 --height 600] [--repeats 3]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

from error_vs_time import PAPERS_REFINEMENT  # this folder is on the path of a script run here

ROWS = [
    ("naive, 1 thread", ["--sampling", "naive", "--threads", "1"]),
    ("naive, 2 threads", ["--sampling", "naive", "--threads", "2"]),
    ("adaptive AA only, 1 thread", ["--sampling", "naive", "--adaptive-aa", "on", "--threads", "1"]),
    ("adaptive shadows only, 1 thread",
     ["--sampling", "naive", "--adaptive-shadows", "on", "--threads", "1"]),
    ("both adaptive, 1 thread", ["--sampling", "adaptive", "--threads", "1"]),
    ("both adaptive, 2 threads (final)", ["--sampling", "adaptive", "--threads", "2"]),
    ("final with the paper's plain test, 2 threads",
     ["--sampling", "adaptive"] + PAPERS_REFINEMENT + ["--threads", "2"]),
]


def run(fastrt, args, size, workdir):
    stats = os.path.join(workdir, "stats.json")
    cmd = [fastrt, "-q", "--width", str(size[0]), "--height", str(size[1]),
           "-o", os.path.join(workdir, "out.png"), "--stats", stats] + args
    subprocess.run(cmd, check=True)
    with open(stats) as f:
        return json.load(f)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fastrt", default=os.path.join(here, "..", "..", "build", "fastrt"))
    ap.add_argument("--width", type=int, default=800)
    ap.add_argument("--height", type=int, default=600)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--spp", type=int, default=9, help="AA and shadow samples (9 = 9AA/9SS)")
    opts = ap.parse_args()

    rows = []
    with tempfile.TemporaryDirectory() as workdir:
        # Interleave the configurations so that slow phases of a shared machine hit them all.
        times = {name: [] for name, _ in ROWS}
        last = {}
        for _ in range(opts.repeats):
            for name, args in ROWS:
                extra = ["--spp", str(opts.spp), "--shadow-samples", str(opts.spp)]
                report = run(opts.fastrt, args + extra, (opts.width, opts.height), workdir)
                times[name].append(report["render_seconds"])
                last[name] = report
        base = statistics.median(times[ROWS[0][0]])
        print(f"default scene {opts.width}x{opts.height}, {opts.spp}AA/{opts.spp}SS, "
              f"median of {opts.repeats} (render seconds, excluding load)")
        print(f"| configuration | median s | speed-up vs naive 1T | total rays | shadow rays | refined px |")
        print(f"|---|---:|---:|---:|---:|---:|")
        for name, _ in ROWS:
            med = statistics.median(times[name])
            r = last[name]["rays"]
            print(f"| {name} | {med:.3f} | {base / med:.2f}x | {r['total']:,} | {r['shadow']:,} | "
                  f"{last[name]['refined_pixels']:,} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
