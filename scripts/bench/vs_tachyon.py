#!/usr/bin/env python3
"""fastrt against tachyon-nox on Tachyon's own scenes, same machine, same threads, one run.

    scripts/bench/vs_tachyon.sh [--scenes balls,teapot] [--size 1024] [--threads 2]
                                [--repeats 3] [--out build/vs_tachyon]

For each scene (from Debian's tachyon-doc examples):
  (a) wall time at one sample per pixel: tachyon-nox (its threaded library, -aasamples 0)
      against fastrt --sampling naive --spp 1 --hard-shadows; the median of --repeats runs,
      and each program's peak resident memory (the largest over the runs).
  (b) error against time: each renderer against its *own* converged reference (tachyon-nox
      -aasamples --tachyon-ref-aa; fastrt naive --fastrt-ref-spp), PSNR on the PNGs' 8-bit
      codes, for a sweep of sample counts; and the time each needs to reach 35 and 40 dB
      (interpolated in log time between the two runs around the target; those two are timed
      --repeats times, interleaved, and their medians used).
Writes results.csv, results.md and error_vs_time.png (gnuplot) to --out and prints the tables.
fastrt renders with --hard-shadows throughout: Tachyon's lights cast hard shadows.
"""
import argparse
import csv
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from tachyon_threaded import threaded_tachyon_env  # noqa: E402

SCENE_DIR = "/usr/share/doc/tachyon/examples/scenes"
GNU_TIME = "/usr/bin/time"
TACHYON_AA = [0, 1, 3, 7, 15, 31, 63]
FASTRT_ADAPTIVE_SPP = [1, 2, 4, 9, 16, 36, 64]
FASTRT_NAIVE_SPP = [1, 2, 4, 8, 16, 32, 64]
TARGETS_DB = [35.0, 40.0]


def run_timed(cmd, env=None):
    """Runs cmd; returns (wall seconds, peak RSS in MiB of that child).

    The RSS comes from GNU time (/usr/bin/time -f %M), not from os.wait4: a child forked (or
    vforked) by this Python process inherits Python's own resident set, about 15 MiB, as the
    starting point of its ru_maxrss, which hid every peak below that (fastrt's streamed PNG
    runs peak at about 12 MiB)."""
    if not os.access(GNU_TIME, os.X_OK):
        sys.exit(f"vs_tachyon: {GNU_TIME} not found (apt-get install time)")
    fd, rss_file = tempfile.mkstemp(prefix="vs_tachyon_rss_")
    os.close(fd)
    try:
        start = time.perf_counter()
        proc = subprocess.run([GNU_TIME, "-f", "%M", "-o", rss_file] + cmd, env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        wall = time.perf_counter() - start
        with open(rss_file) as f:
            lines = f.read().split()
    finally:
        os.remove(rss_file)
    if proc.returncode != 0:
        err = proc.stderr.decode(errors="replace")
        sys.exit(f"vs_tachyon: command failed ({proc.returncode}): {' '.join(cmd)}\n{err}")
    return wall, int(lines[-1]) / 1024.0


class Renderers:
    def __init__(self, o):
        self.o = o
        self.fastrt = os.path.join(o.build, "fastrt")
        self.compare = os.path.join(o.build, "fastrt_compare")
        for exe in (self.fastrt, self.compare):
            if not os.access(exe, os.X_OK):
                sys.exit(f"vs_tachyon: {exe} not found: build first (scripts/build.sh)")
        # Debian's default libtachyon runs one thread per rank: use the threaded one.
        self.tachyon_env = threaded_tachyon_env(o.out)
        if shutil.which("tachyon-nox") is None or self.tachyon_env is None:
            sys.exit("vs_tachyon: tachyon-nox not installed (apt-get install tachyon-bin-nox)")

    def tachyon(self, scene, aa, png, threads=None):
        s = str(self.o.size)
        threads = self.o.threads if threads is None else threads
        return run_timed(["tachyon-nox", scene, "-numthreads", str(threads), "-res", s, s,
                          "-aasamples", str(aa), "-format", "PNG", "-o", png],
                         env=self.tachyon_env)

    def fastrt_run(self, scene, args, png):
        # The PNG is the only output, so fastrt streams it (no whole film): keep it so, or the
        # memory column measures the film path instead (src/app/render_job.h, can_stream_png).
        s = str(self.o.size)
        return run_timed([self.fastrt, scene, "-q", "--threads", str(self.o.threads),
                          "--width", s, "--height", s, "--hard-shadows", "-o", png] + args)

    def psnr(self, png, reference):
        out = subprocess.run([self.compare, png, reference], check=True, capture_output=True,
                             text=True).stdout
        p = json.loads(out)["psnr_db"]
        return math.inf if p is None else p


def first_reaching(points, target):
    """Index of the first of points (seconds, psnr), in time order, whose PSNR reaches target,
    or None."""
    order = sorted(range(len(points)), key=lambda i: points[i][0])
    return next((k for k, i in enumerate(order) if points[i][1] >= target), None), order


def time_to_reach(points, target):
    """The interpolated time where PSNR first reaches target along points (seconds, psnr),
    or None."""
    k, order = first_reaching(points, target)
    if k is None:
        return None
    t, p = points[order[k]]
    if k == 0:
        return t
    t0, p0 = points[order[k - 1]]
    if p0 >= p:
        return t
    f = (target - p0) / (p - p0)
    return math.exp(math.log(t0) + f * (math.log(t) - math.log(t0)))


def ensure_reference(o, r, name, scene, kind):
    """Cached converged reference of one renderer; remade when its settings change."""
    png = os.path.join(o.out, f"{name}-{kind}-reference.png")
    meta = os.path.join(o.out, f"{name}-{kind}-reference.json")
    # Tachyon's reference does not depend on this build: only fastrt's is remade with it.
    settings = ({"size": o.size, "tachyon_aa": o.tachyon_ref_aa, "tachyon_threads": 1}
                if kind == "tachyon" else
                {"size": o.size, "fastrt_spp": o.fastrt_ref_spp,
                 "fastrt_mtime": os.path.getmtime(r.fastrt)})
    if os.path.exists(png) and os.path.exists(meta):
        with open(meta) as f:
            if json.load(f) == settings:
                return png
    print(f"  rendering the {kind} reference of {name} ...", flush=True)
    if kind == "tachyon":
        # Tachyon's jitter comes from one fixed random stream per thread: with the sweep's
        # thread count the reference would reuse the sweep's own samples (an image at the
        # reference's setting compares as identical) and flatter Tachyon's error. One thread
        # gives another stream.
        r.tachyon(scene, o.tachyon_ref_aa, png, threads=1)
    else:
        r.fastrt_run(scene, ["--sampling", "naive", "--spp", str(o.fastrt_ref_spp), "--seed",
                             "9191"], png)
    with open(meta, "w") as f:
        json.dump(settings, f)
    return png


def bench_scene(o, r, name):
    scene = os.path.join(SCENE_DIR, f"{name}.dat")
    if not os.path.exists(scene):
        sys.exit(f"vs_tachyon: {scene} not found (apt-get install tachyon-doc)")
    print(f"{name}: one sample per pixel, {o.repeats} runs each ...", flush=True)
    tmp = os.path.join(o.out, f"{name}-run.png")
    # Interleave the two programs so drift on this shared machine hits both alike.
    t_runs, f_runs = [], []
    for _ in range(o.repeats):
        t_runs.append(r.tachyon(scene, 0, tmp))
        f_runs.append(r.fastrt_run(scene, ["--sampling", "naive", "--spp", "1"], tmp))
    one = {
        "tachyon_s": statistics.median(x[0] for x in t_runs),
        "fastrt_s": statistics.median(x[0] for x in f_runs),
        "tachyon_mib": max(x[1] for x in t_runs),
        "fastrt_mib": max(x[1] for x in f_runs),
    }

    t_ref = ensure_reference(o, r, name, scene, "tachyon")
    f_ref = ensure_reference(o, r, name, scene, "fastrt")
    # Each sweep point: (renderer, setting, a function that renders it to a PNG, reference).
    points = [("tachyon-nox", f"aasamples {aa}",
               lambda png, aa=aa: r.tachyon(scene, aa, png), t_ref) for aa in TACHYON_AA]
    for mode, spps in (("adaptive", FASTRT_ADAPTIVE_SPP), ("naive", FASTRT_NAIVE_SPP)):
        points += [(f"fastrt {mode}", f"spp {spp}",
                    lambda png, mode=mode, spp=spp: r.fastrt_run(
                        scene, ["--sampling", mode, "--spp", str(spp)], png), f_ref)
                   for spp in spps]
    rows = []
    print(f"{name}: error against time ...", flush=True)
    for renderer, mode, render, ref in points:
        png = os.path.join(o.out, f"{name}-{renderer.split()[-1]}-{mode.replace(' ', '')}.png")
        sec, mib = render(png)
        rows.append({"scene": name, "renderer": renderer, "mode": mode, "seconds": sec,
                     "runs": 1, "peak_mib": mib, "psnr_db": r.psnr(png, ref)})
    retime_crossings(o, points, rows, os.path.join(o.out, f"{name}-retime.png"))
    return one, rows


def crossing_points(rows, renderer, targets):
    """Indices into rows of the sweep points either side of each target's first crossing."""
    idx = [i for i, x in enumerate(rows) if x["renderer"] == renderer]
    points = [(rows[i]["seconds"], rows[i]["psnr_db"]) for i in idx]
    out = set()
    for target in targets:
        k, order = first_reaching(points, target)
        if k is not None:
            out.update(idx[j] for j in order[max(0, k - 1):k + 1])
    return out


def retime_crossings(o, points, rows, png):
    """The interpolated times to each target rest on the two points around it: time those
    --repeats times in all (the renderers interleaved, so drift on this shared machine hits
    all alike) and keep the medians. Their PSNR stays that of the first run."""
    chosen = set()
    for renderer in dict.fromkeys(x["renderer"] for x in rows):
        chosen |= crossing_points(rows, renderer, TARGETS_DB)
    chosen = sorted(chosen)
    times = {i: [rows[i]["seconds"]] for i in chosen}
    for _ in range(o.repeats - 1):
        for i in chosen:
            times[i].append(points[i][2](png)[0])
    for i in chosen:
        rows[i]["seconds"] = statistics.median(times[i])
        rows[i]["runs"] = len(times[i])


def fmt_time(t):
    return "not reached" if t is None else f"{t:.3f} s"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenes", default="balls,teapot")
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--tachyon-ref-aa", type=int, default=127)
    ap.add_argument("--fastrt-ref-spp", type=int, default=128)
    ap.add_argument("--build", default=os.environ.get("FASTRT_BUILD_DIR", "build"))
    ap.add_argument("--out", default="build/vs_tachyon")
    o = ap.parse_args()
    os.makedirs(o.out, exist_ok=True)
    r = Renderers(o)

    ones, rows = {}, []
    for name in o.scenes.split(","):
        ones[name], scene_rows = bench_scene(o, r, name)
        rows += scene_rows

    with open(os.path.join(o.out, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)

    md = [f"Size {o.size}x{o.size}, {o.threads} threads, medians of {o.repeats} interleaved runs; "
          "fastrt with --hard-shadows.", "",
          "| scene | tachyon-nox 1 spp | fastrt 1 spp | fastrt / tachyon | peak MiB tachyon | "
          "peak MiB fastrt |", "|---|---|---|---|---|---|"]
    for name, one in ones.items():
        md.append(f"| {name} | {one['tachyon_s']:.3f} s | {one['fastrt_s']:.3f} s | "
                  f"{one['fastrt_s'] / one['tachyon_s']:.2f}x | {one['tachyon_mib']:.0f} | "
                  f"{one['fastrt_mib']:.0f} |")
    md += ["", "Time to reach a PSNR against each renderer's own converged reference "
           f"(tachyon-nox -aasamples {o.tachyon_ref_aa} on 1 thread; fastrt naive {o.fastrt_ref_spp} spp, "
           "another seed):",
           "", "| scene | target | tachyon-nox | fastrt adaptive | fastrt naive | "
           "fastrt's best / tachyon |", "|---|---|---|---|---|---|"]
    for name in ones:
        for target in TARGETS_DB:
            t = {}
            for renderer in ("tachyon-nox", "fastrt adaptive", "fastrt naive"):
                pts = [(x["seconds"], x["psnr_db"]) for x in rows
                       if x["scene"] == name and x["renderer"] == renderer]
                t[renderer] = time_to_reach(pts, target)
            ours = [x for x in (t["fastrt adaptive"], t["fastrt naive"]) if x]
            ratio = (f"{min(ours) / t['tachyon-nox']:.2f}x" if ours and t["tachyon-nox"]
                     else "n/a")
            md.append(f"| {name} | {target:.0f} dB | {fmt_time(t['tachyon-nox'])} | "
                      f"{fmt_time(t['fastrt adaptive'])} | {fmt_time(t['fastrt naive'])} | "
                      f"{ratio} |")
    md += ["", "Every sweep point; the points either side of each target are medians of "
           f"{o.repeats} interleaved runs (runs), the others one run.", "",
           "| scene | renderer | setting | seconds | runs | PSNR dB |", "|---|---|---|---|---|---|"]
    for x in rows:
        md.append(f"| {x['scene']} | {x['renderer']} | {x['mode']} | {x['seconds']:.3f} | "
                  f"{x['runs']} | {x['psnr_db']:.2f} |")
    text = "\n".join(md) + "\n"
    with open(os.path.join(o.out, "results.md"), "w") as f:
        f.write(text)
    print(text)

    if shutil.which("gnuplot"):
        plot_path = os.path.join(o.out, "error_vs_time.png")
        series = []
        for name in ones:
            for renderer in ("tachyon-nox", "fastrt adaptive", "fastrt naive"):
                pts = sorted((x["seconds"], x["psnr_db"]) for x in rows
                             if x["scene"] == name and x["renderer"] == renderer)
                path = os.path.join(o.out, f"plot-{name}-{renderer.replace(' ', '_')}.dat")
                with open(path, "w") as f:
                    for t, p in pts:
                        if math.isfinite(p):
                            f.write(f"{t} {p}\n")
                series.append(f"'{path}' using 1:2 with linespoints title '{name}: {renderer}'")
        script = (f"set terminal png size 900,600\nset output '{plot_path}'\n"
                  "set logscale x\nset xlabel 'wall time (s)'\n"
                  "set ylabel 'PSNR against own reference (dB)'\nset key bottom right\n"
                  "set grid\nplot " + ", ".join(series) + "\n")
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
        print(f"plot: {plot_path}")


if __name__ == "__main__":
    main()
