#!/usr/bin/env python3
"""A movie in one job against one job per frame, measured side by side (issue 21).

    scripts/bench/movie.py FRAMES_DIR [--repeats 3] [--np 3] [--plain] [--threads 2]
                           [--count N] [--out DIR] [-- OPTION...]

FRAMES_DIR holds a frames.list and its scenes (scripts/bench/make_movie_frames.py writes one).
Each repeat runs, in turn (interleaved, so both see the same machine load):

  (a) one job:        mpirun -np NP --oversubscribe fastrt-mpi -q --frames LIST
                          -o a/frame-%05d.png --stats job.json OPTION...
  (b) separate jobs:  for every frame, mpirun -np NP --oversubscribe fastrt-mpi -q SCENE
                          -o b/frame-NNNNN.png OPTION...

With --plain, both use `fastrt --threads THREADS` instead of mpirun and fastrt-mpi. Every run
starts with empty output folders (so nothing is skipped as already rendered). Prints the median
wall seconds of (a) and (b) (whole commands, start-up included) and their ratio (issue 21's
goal: (a) at most 0.75x (b)), checks that every frame's PNG is byte-identical between (a) and
(b), and from the last job's --stats the medians over frames of the load, encode, broadcast
and BVH build times and the workers' idle fraction (goal: under 5%).

A build whose fastrt-mpi takes no --frames (before issue 21 item 1) runs (b) only. The build
folder is $FASTRT_BUILD_DIR (default: build), e.g. FASTRT_BUILD_DIR=/work/wt-frames/build.
--count N renders only the first N frames of the list (a shorter check).
"""
import argparse
import filecmp
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}


def read_list(path):
    """The scenes of a frames list, in order: one a line, '#' comments, relative to its folder."""
    folder = os.path.dirname(os.path.abspath(path))
    scenes = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                scenes.append(os.path.join(folder, line))
    return scenes


def timed(cmd, env):
    start = time.perf_counter()
    done = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"movie.py: exit {done.returncode} from {' '.join(cmd)}\n{done.stderr}")
    return seconds


def takes_frames(binary):
    """Whether this build's binary takes several scenes (--frames)."""
    done = subprocess.run([binary, "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True)
    return "--frames" in done.stdout


def fresh(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)


def median_or_none(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def phase(timeline, end, start):
    """Seconds between two timeline events, or None where either is missing."""
    if not isinstance(timeline, dict) or end not in timeline or start not in timeline:
        return None
    return timeline[end] - timeline[start]


def frame_phases(frame):
    """One frame's load, encode, broadcast and BVH build seconds from a single-frame report.

    From rank 0's timeline (the load is the phase that ends at scene_loaded, after the hello
    gather in fastrt-mpi, from the start in fastrt) and workers[].timeline (a frame's build is
    its slowest worker's); None where the report lacks the events."""
    tl = frame.get("timeline", {})
    workers = frame.get("workers", [])
    if workers and "hellos" in tl:
        load = phase(tl, "scene_loaded", "hellos")
        builds = [phase(w.get("timeline"), "bvh_built", "scene_decoded") for w in workers]
    elif workers:
        # A movie's frame: its timeline starts at scene_loaded; load_seconds is the frame's
        # start to its first tile (load, encode, broadcast), so the load is what precedes
        # scene_loaded in it.
        set_up = phase(tl, "first_tile_sent", "scene_loaded")
        load = None if set_up is None or "load_seconds" not in frame else (
            frame["load_seconds"] - set_up)
        builds = [phase(w.get("timeline"), "bvh_built", "scene_decoded") for w in workers]
    else:  # fastrt: one rank, the build is on rank 0's timeline
        load = tl.get("scene_loaded")
        builds = [phase(tl, "bvh_built", "scene_loaded")]
    builds = [b for b in builds if b is not None]
    return {
        "load": load,
        "encode": phase(tl, "scene_encoded", "scene_loaded"),
        "broadcast": phase(tl, "scene_broadcast", "scene_encoded"),
        "bvh_build": max(builds) if builds else None,
        "mpi_init": tl.get("hellos"),
        "render": frame.get("render_seconds"),
    }


def medians(reports):
    per = [frame_phases(r) for r in reports]
    return {key: median_or_none([p[key] for p in per]) for key in per[0]} if per else {}


def timeline_medians(timeline):
    """Per-frame phases from a movie's job.timeline (per rank, one dict of events per frame):
    rank 0's load from frame_started (a frame loaded ahead starts while the workers render the
    one before) to scene_loaded, encode to scene_encoded, broadcast from frame_opened (or
    scene_encoded) to scene_broadcast, a frame's build its slowest worker's; None where the
    timeline lacks frame_started (a build before the loading ahead)."""
    master = timeline.get("rank 0", [])
    if not master or "frame_started" not in master[0]:
        return None
    builds = {}
    for rank, frames in timeline.items():
        if rank == "rank 0":
            continue
        for f in frames:
            b = phase(f, "bvh_built", "scene_decoded")
            if b is not None:
                builds[f.get("frame")] = max(b, builds.get(f.get("frame"), 0.0))
    # Rank 0's wait between frames: frame k-1's last tile in to frame k's first tile out.
    pairs = [(master[k - 1], master[k]) for k in range(1, len(master))
             if "last_tile_received" in master[k - 1] and "first_tile_sent" in master[k]]
    between = [cur["first_tile_sent"] - prev["last_tile_received"] for prev, cur in pairs]
    # Frames loaded and encoded before the frame before them was complete.
    ahead = sum(1 for prev, cur in pairs
                if cur.get("scene_encoded", float("inf")) <= prev["last_tile_received"])
    return {
        "load": median_or_none([phase(f, "scene_loaded", "frame_started") for f in master]),
        "encode": median_or_none([phase(f, "scene_encoded", "scene_loaded") for f in master]),
        "broadcast": median_or_none([
            phase(f, "scene_broadcast", "frame_opened" if "frame_opened" in f else "scene_encoded")
            for f in master]),
        "bvh_build": median_or_none(list(builds.values())),
        "between": median_or_none(between),
        "ahead": ahead,
    }


def job_summary(stats):
    """The medians over rendered frames, and the job's idle figures, from a movie's --stats."""
    frames = [f for f in stats.get("frames", []) if not f.get("skipped")]
    out = medians(frames)
    job = stats.get("job", {})
    from_timeline = timeline_medians(job.get("timeline", {}))
    if from_timeline:
        out.update(from_timeline)
    out["frames"] = len(frames)
    out["wall"] = job.get("wall_seconds")
    out["idle_seconds"] = job.get("worker_idle_seconds")
    out["idle_fraction"] = job.get("worker_idle_fraction")
    return out


def fmt(value, form="%.3f"):
    return "-" if value is None else form % value


def phases_table(label, m):
    """The per-frame medians; "frame" is rank 0's first tile out to its last tile in (the
    report's render_seconds), which holds the workers' BVH build."""
    print()
    print(f"{label}, medians over frames, seconds:")
    print("| MPI start-up | load | encode | broadcast | BVH build | frame |")
    print("|---:|---:|---:|---:|---:|---:|")
    print(f"| {fmt(m.get('mpi_init'))} | {fmt(m.get('load'))} | {fmt(m.get('encode'))} "
          f"| {fmt(m.get('broadcast'))} | {fmt(m.get('bvh_build'))} | {fmt(m.get('render'))} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("frames_dir")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--np", type=int, default=3, help="mpirun's rank count")
    ap.add_argument("--plain", action="store_true", help="fastrt instead of mpirun fastrt-mpi")
    ap.add_argument("--threads", type=int, default=2, help="fastrt's threads with --plain")
    ap.add_argument("--count", type=int, default=0, help="only the first N frames")
    ap.add_argument("--out", default="", help="work folder (default: a temporary one)")
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    o = ap.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    o.options = extra
    build = os.environ.get("FASTRT_BUILD_DIR", "build")
    binary = os.path.join(build, "fastrt" if o.plain else "fastrt-mpi")
    if not os.access(binary, os.X_OK):
        sys.exit(f"movie.py: {binary} not found; build it first (or set FASTRT_BUILD_DIR)")
    list_path = os.path.join(o.frames_dir, "frames.list")
    scenes = read_list(list_path)
    if o.count > 0:
        scenes = scenes[:o.count]
    if not scenes:
        sys.exit(f"movie.py: {list_path}: no frames")
    work = o.out or tempfile.mkdtemp(prefix="fastrt-movie-")
    os.makedirs(work, exist_ok=True)
    job_list = os.path.join(work, "frames.list")
    with open(job_list, "w") as f:  # absolute paths, so that --count can cut it
        f.write("".join(s + "\n" for s in scenes))

    env = dict(os.environ, **MPI_ENV)
    if o.plain:
        launch = [binary, "--threads", str(o.threads)]
        label = f"fastrt --threads {o.threads}"
    else:
        # The README's command line: no binding, so a rank's threads may use every core.
        launch = ["mpirun", "--bind-to", "none", "-np", str(o.np), "--oversubscribe", binary]
        label = f"mpirun -np {o.np} --oversubscribe fastrt-mpi"
    one_job = takes_frames(binary)
    a_dir, b_dir = os.path.join(work, "a"), os.path.join(work, "b")
    job_stats = os.path.join(work, "job.json")
    names = [f"frame-{i:05d}.png" for i in range(1, len(scenes) + 1)]

    load_before = open("/proc/loadavg").read().split()[:3]
    a_times, b_times = [], []
    for _ in range(o.repeats):
        if one_job:
            fresh(a_dir)
            a_times.append(timed(launch + ["-q", "--frames", job_list, "-o",
                                           os.path.join(a_dir, "frame-%05d.png"), "--stats",
                                           job_stats] + o.options, env))
        fresh(b_dir)
        start = time.perf_counter()
        for scene, name in zip(scenes, names):
            timed(launch + ["-q", scene, "-o", os.path.join(b_dir, name), "--stats",
                            os.path.join(b_dir, name + ".json")] + o.options, env)
        b_times.append(time.perf_counter() - start)
    load_after = open("/proc/loadavg").read().split()[:3]

    print(f"{len(scenes)} frames from {list_path}, {label} {' '.join(o.options)}".rstrip())
    print(f"median of {o.repeats} interleaved repeats, wall seconds of the whole commands; "
          f"load average before {' '.join(load_before)}, after {' '.join(load_after)}")
    print()
    print("| run | median s | per frame s | ratio to separate runs |")
    print("|---|---:|---:|---:|")
    b = statistics.median(b_times)
    print(f"| (b) {len(scenes)} separate runs | {b:.2f} | {b / len(scenes):.3f} | 1.000 |")
    if one_job:
        a = statistics.median(a_times)
        print(f"| (a) one job | {a:.2f} | {a / len(scenes):.3f} | {a / b:.3f} |")
    print()
    print("all runs, s: (b) " + " ".join(f"{t:.2f}" for t in b_times)
          + ("; (a) " + " ".join(f"{t:.2f}" for t in a_times) if one_job else ""))
    b_reports = []
    for name in names:
        with open(os.path.join(b_dir, name + ".json")) as f:
            b_reports.append(json.load(f))
    phases_table("(b), each run's own --stats (last repeat)", medians(b_reports))
    if not one_job:
        print()
        print(f"{binary} takes no --frames: (a), one job for the movie, not run")
        return 0
    differ = [n for n in names
              if not filecmp.cmp(os.path.join(a_dir, n), os.path.join(b_dir, n), shallow=False)]
    print()
    if differ:
        print(f"PNGs differ between (a) and (b): {len(differ)} of {len(names)}, first {differ[0]}")
    else:
        print(f"PNGs byte-identical between (a) and (b): all {len(names)}")
    with open(job_stats) as f:
        s = job_summary(json.load(f))
    phases_table(f"(a), the last job's --stats ({s['frames']} frames rendered)", s)
    print()
    print("| job wall s | workers idle s | workers idle fraction | rank 0 between frames s "
          "| frames loaded ahead |\n|---:|---:|---:|---:|---:|")
    ahead = "-" if s.get("ahead") is None else f"{s['ahead']} of {s['frames'] - 1}"
    print(f"| {fmt(s['wall'], '%.2f')} | {fmt(s['idle_seconds'], '%.2f')} "
          f"| {fmt(s['idle_fraction'], '%.4f')} | {fmt(s.get('between'))} | {ahead} |")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
