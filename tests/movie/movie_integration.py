#!/usr/bin/env python3
"""Movies in one job (issue 21): fastrt and fastrt-mpi render several scenes.

Run by ctest, one case per test:  movie_integration.py --build DIR CASE
Each frame's PNG is compared byte for byte with a single-frame fastrt render of its scene.
"""
import argparse
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_btl_tcp_if_include="lo", OMPI_MCA_oob_tcp_if_include="lo")
SIZE = ["--width", "64", "--height", "48"]


class Fail(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Fail(what)


def mpirun(np):
    return ["mpirun", "--oversubscribe", "--bind-to", "none", "-np", str(np)]


def run(cmd, timeout=120):
    return subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=timeout)


def own_lines(stderr):
    """The programs' lines of stderr, without mpirun's report of a non-zero exit."""
    lines = []
    for line in stderr.splitlines():
        if line.startswith("-----"):
            break
        lines.append(line)
    return lines


def read(path):
    with open(path, "rb") as f:
        return f.read()


def scene_text(k):
    """Frame k: a sphere moved a little to the right of frame k - 1's."""
    return json.dumps({
        "image": {"width": 64, "height": 48},
        "camera": {"position": [0, 1.5, -6], "look_at": [0, 0.8, 0], "up": [0, 1, 0],
                   "fov_deg": 40},
        "background": [0.05, 0.07, 0.12],
        "sampling": {"aa_samples": 4, "shadow_samples": 4},
        "materials": {"floor": {"diffuse": [0.7, 0.7, 0.7]}, "red": {"diffuse": [0.8, 0.2, 0.1]}},
        "lights": [{"type": "rect", "corner": [-1, 4, -1], "edge_u": [2, 0, 0],
                    "edge_v": [0, 0, 2], "color": [0.9, 0.9, 0.8]}],
        "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"},
                    {"type": "sphere", "center": [-1.0 + 0.4 * k, 0.8, 0], "radius": 0.8,
                     "material": "red"}]})


def make_frames(work, n, bad=None):
    """n scenes in work/frames, their list work/movie.txt (relative paths) and references."""
    folder = os.path.join(work, "frames")
    os.makedirs(folder, exist_ok=True)
    scenes = []
    for k in range(1, n + 1):
        path = os.path.join(folder, f"f{k}.json")
        with open(path, "w") as f:
            f.write('{"objects": [}' if k == bad else scene_text(k))
        scenes.append(path)
    with open(os.path.join(work, "movie.txt"), "w") as f:
        f.write("# a test movie\n\n" + "".join(f"frames/f{k}.json\n" for k in range(1, n + 1)))
    return scenes


def references(build, work, scenes, extra=()):
    """Each scene rendered alone by fastrt: {frame number: PNG bytes}."""
    refs = {}
    for k, scene in enumerate(scenes, 1):
        out = os.path.join(work, f"ref{k}.png")
        r = run([os.path.join(build, "fastrt"), scene, "-q", "-o", out] + SIZE + list(extra))
        check(r.returncode == 0, f"fastrt {scene}: {r.stderr}")
        refs[k] = read(out)
    return refs


def pattern(work, name):
    return os.path.join(work, name, "frame-%03d.png")


def frame_png(work, name, k):
    return os.path.join(work, name, f"frame-{k:03d}.png")


def check_frames(work, name, refs, frames):
    for k in frames:
        p = frame_png(work, name, k)
        check(os.path.exists(p), f"{name}: frame {k} not written")
        check(read(p) == refs[k], f"{name}: frame {k} differs from its single-frame render")


def commands(build):
    """The programs a movie runs under: fastrt, fastrt-mpi -np 2 and -np 3."""
    return [("fastrt", [os.path.join(build, "fastrt")]),
            ("np2", mpirun(2) + [os.path.join(build, "fastrt-mpi")]),
            ("np3", mpirun(3) + [os.path.join(build, "fastrt-mpi"), "--threads", "1"])]


def case_bits(build, work):
    """4 frames by scenes on the line and by --frames with a range: every PNG's bytes."""
    scenes = make_frames(work, 4)
    refs = references(build, work, scenes)
    for name, cmd in commands(build):
        os.makedirs(os.path.join(work, name))
        r = run(cmd + scenes + SIZE + ["-q", "-o", pattern(work, name)])
        check(r.returncode == 0, f"{name}: exit {r.returncode}: {r.stderr}")
        check_frames(work, name, refs, [1, 2, 3, 4])
        sel = name + "_range"
        os.makedirs(os.path.join(work, sel))
        r = run(cmd + ["--frames", os.path.join(work, "movie.txt"), "--frame-range", "2-4x2"] +
                SIZE + ["-q", "-o", pattern(work, sel)])
        check(r.returncode == 0, f"{sel}: exit {r.returncode}: {r.stderr}")
        check_frames(work, sel, refs, [2, 4])
        check(sorted(os.listdir(os.path.join(work, sel))) == ["frame-002.png", "frame-004.png"],
              f"{sel}: {os.listdir(os.path.join(work, sel))}")


def case_stats(build, work):
    """--stats of a movie: one object, a frame list and the job's block, the keys named."""
    scenes = make_frames(work, 3)
    for name, cmd in commands(build):
        os.makedirs(os.path.join(work, name))
        # Frame 2 exists already: it is skipped and listed so.
        with open(frame_png(work, name, 2), "wb") as f:
            f.write(b"old")
        stats_path = os.path.join(work, name + ".json")
        r = run(cmd + scenes + SIZE + ["-q", "-o", pattern(work, name), "--stats", stats_path])
        check(r.returncode == 0, f"{name}: exit {r.returncode}: {r.stderr}")
        with open(stats_path) as f:
            stats = json.load(f)
        check(list(stats) == ["frames", "job"], f"{name}: top-level keys {list(stats)}")
        frames = stats["frames"]
        check([f["frame"] for f in frames] == [1, 2, 3], f"{name}: frames {frames}")
        check([f["skipped"] for f in frames] == [False, True, False], f"{name}: skipped")
        for f in frames:
            check(f["scene"] == scenes[f["frame"] - 1], f"{name}: scene {f['scene']}")
            check(f["output"] == frame_png(work, name, f["frame"]), f"{name}: {f['output']}")
            if not f["skipped"]:
                for key in ("wall_seconds", "rays", "timeline"):
                    check(key in f, f"{name}: frame {f['frame']} lacks {key}: {list(f)}")
        job = stats["job"]
        check(job["frames"] == 3 and job["frames_rendered"] == 2 and job["frames_skipped"] == 1
              and job["frames_failed"] == 0, f"{name}: job counts {job}")
        check(job["wall_seconds"] > 0, f"{name}: job wall {job}")
        if name == "fastrt":
            continue
        ranks = int(name[2:])
        check(sorted(job["timeline"]) == [f"rank {r}" for r in range(ranks)],
              f"{name}: timeline ranks {list(job['timeline'])}")
        master = job["timeline"]["rank 0"]
        check([f["frame"] for f in master] == [1, 3], f"{name}: rank 0 frames {master}")
        for f in master:
            for key in ("scene_loaded", "scene_encoded", "scene_broadcast", "first_tile_sent",
                        "last_tile_received"):
                check(key in f, f"{name}: rank 0 frame {f['frame']} lacks {key}: {f}")
        for r in range(1, ranks):
            for f in job["timeline"][f"rank {r}"]:
                for key in ("scene_received", "bvh_built"):
                    check(key in f, f"{name}: rank {r} frame {f['frame']} lacks {key}: {f}")
        # Frame 3 is loaded once frame 1 is broadcast (while its tiles render: frame 2 was
        # skipped) and broadcast once frame 1's last tile is in.
        check(master[1]["frame_started"] >= master[0]["scene_broadcast"],
              f"{name}: frame 3 loaded before frame 1 was broadcast: {master}")
        check(master[1]["scene_broadcast"] >= master[0]["last_tile_received"],
              f"{name}: frame 3 broadcast before frame 1 ended: {master}")
        idle, fraction = job["worker_idle_seconds"], job["worker_idle_fraction"]
        check(idle >= 0 and 0 <= fraction <= 1, f"{name}: idle {idle}, fraction {fraction}")
        check(abs(fraction - idle / ((ranks - 1) * job["wall_seconds"])) < 1e-9,
              f"{name}: idle fraction {fraction} is not idle / (workers x wall)")


def case_skip_existing(build, work):
    """A rerun skips the frames written; a removed one is rendered; --overwrite renders all."""
    scenes = make_frames(work, 3)
    refs = references(build, work, scenes)
    for name, cmd in commands(build)[:2]:
        os.makedirs(os.path.join(work, name))
        base = cmd + scenes + SIZE + ["-o", pattern(work, name)]
        r = run(base + ["-q"])
        check(r.returncode == 0, f"{name}: {r.stderr}")
        before = {k: os.stat(frame_png(work, name, k)).st_mtime_ns for k in (1, 2, 3)}
        os.remove(frame_png(work, name, 2))
        time.sleep(0.02)
        r = run(base)
        check(r.returncode == 0, f"{name}: rerun: {r.stderr}")
        for k in (1, 3):
            check(f"frame {k} of 3" in r.stderr and "skipped" in r.stderr,
                  f"{name}: no skip line for frame {k}: {r.stderr!r}")
            check(os.stat(frame_png(work, name, k)).st_mtime_ns == before[k],
                  f"{name}: frame {k} rewritten")
        check_frames(work, name, refs, [1, 2, 3])
        r = run(base + ["-q", "--overwrite"])
        check(r.returncode == 0 and r.stderr == "", f"{name}: --overwrite: {r.stderr}")
        for k in (1, 3):
            check(os.stat(frame_png(work, name, k)).st_mtime_ns != before[k],
                  f"{name}: --overwrite left frame {k}")
        check_frames(work, name, refs, [1, 2, 3])
        # One scene on the command line is not a movie: rendered over its old image.
        single = os.path.join(work, name, "single.png")
        with open(single, "wb") as f:
            f.write(b"old")
        r = run(cmd + [scenes[0], "-q", "-o", single] + SIZE)
        check(r.returncode == 0 and read(single) == refs[1], f"{name}: single scene: {r.stderr}")


def case_bad_frame(build, work):
    """Frame 2 of 3 bad: frame 1 written, 2 and 3 not, one line naming frame 2, exit 2; with
    --keep-going frame 3 is written too and the job still exits 2."""
    scenes = make_frames(work, 3, bad=2)
    refs = references(build, work, [scenes[0], scenes[0], scenes[2]])
    for name, cmd in commands(build):
        os.makedirs(os.path.join(work, name))
        r = run(cmd + scenes + SIZE + ["-q", "-o", pattern(work, name)])
        check(r.returncode == 2, f"{name}: exit {r.returncode}, expected 2: {r.stderr}")
        lines = own_lines(r.stderr)
        program = "fastrt" if name == "fastrt" else "fastrt-mpi"
        expected = f'{program}: frame 2 of 3 ("{scenes[1]}"): {scenes[1]}:1:'
        check(len(lines) == 1 and lines[0].startswith(expected),
              f"{name}: stderr {r.stderr!r}, expected one line starting {expected!r}")
        check(os.listdir(os.path.join(work, name)) == ["frame-001.png"],
              f"{name}: outputs {os.listdir(os.path.join(work, name))}")
        check_frames(work, name, refs, [1])
        keep = name + "_keep"
        os.makedirs(os.path.join(work, keep))
        stats_path = os.path.join(work, keep + ".json")
        r = run(cmd + scenes + SIZE + ["-q", "--keep-going", "-o", pattern(work, keep),
                                       "--stats", stats_path])
        check(r.returncode == 2, f"{keep}: exit {r.returncode}, expected 2: {r.stderr}")
        lines = own_lines(r.stderr)
        check(len(lines) == 1 and lines[0].startswith(expected), f"{keep}: {r.stderr!r}")
        check(sorted(os.listdir(os.path.join(work, keep))) == ["frame-001.png", "frame-003.png"],
              f"{keep}: outputs {os.listdir(os.path.join(work, keep))}")
        check_frames(work, keep, refs, [1, 3])
        with open(stats_path) as f:
            stats = json.load(f)
        check(stats["job"]["frames_failed"] == 1 and "error" in stats["frames"][1],
              f"{keep}: stats {stats['job']}")


def case_cli_errors(build, work):
    """Movie options refused before anything renders: one line, exit 2, no file."""
    scenes = make_frames(work, 2)
    out = os.path.join(work, "out")
    os.makedirs(out)
    fastrt = os.path.join(build, "fastrt")
    cases = [
        (scenes + ["-o", os.path.join(out, "movie.png")],
         f'fastrt: -o: "{out}/movie.png" names one file for 2 frames; give it the frame number, '
         "e.g. %04d"),
        (scenes, "fastrt: -o: 2 frames need an output pattern with the frame number, e.g. -o "
                 "'frame-%04d.png'"),
        (scenes + ["-o", os.path.join(out, "f%d.png"), "--frame-range", "1-3"],
         'fastrt: --frame-range: "1-3": frame 3 is past the end: there are 2 frames'),
        (scenes + ["-o", os.path.join(out, "f%d.png"), "--frame-range", "2-1"],
         'fastrt: --frame-range: "2-1": a reversed range (the first frame is after the last)'),
        (scenes + ["-o", os.path.join(out, "f%s.png")],
         f"fastrt: -o: \"{out}/f%s.png\": '%' must begin %d, %5d or %05d (the frame number) or "
         "be written %%"),
        (scenes + ["--frames", os.path.join(work, "movie.txt"), "-o", os.path.join(out, "%d.png")],
         "fastrt: --frames: scenes come from the list or from the command line, not both"),
        (["--frames", os.path.join(work, "nothing.txt"), "-o", os.path.join(out, "%d.png")],
         f"{work}/nothing.txt: cannot read the frame list (--frames)"),
    ]
    for args, message in cases:
        for prog, cmd in [("fastrt", [fastrt]),
                          ("fastrt-mpi", mpirun(2) + [os.path.join(build, "fastrt-mpi")])]:
            r = run(cmd + args + SIZE)
            expected = message.replace("fastrt:", prog + ":", 1)
            check(r.returncode == 2 and own_lines(r.stderr) == [expected],
                  f"{prog} {args}: exit {r.returncode}, stderr {r.stderr!r}, expected {expected!r}")
            check(os.listdir(out) == [], f"{prog} {args}: wrote {os.listdir(out)}")


def case_stop_resume(build, work):
    """SIGUSR1 after frame 1 of 3: frame 1 written, frame 2 checkpointed, exit 3; the same
    command with --resume and another rank count completes the movie, every frame's bits."""
    stop_then_resume(build, work, mpirun(3) + [os.path.join(build, "fastrt-mpi")],
                     mpirun(2) + [os.path.join(build, "fastrt-mpi")])


def case_stop_resume_local(build, work):
    """The same with fastrt."""
    fastrt = os.path.join(build, "fastrt")
    stop_then_resume(build, work, [fastrt], [fastrt])


def stop_then_resume(build, work, first, second):
    scenes = make_frames(work, 3)
    slow = ["--width", "320", "--height", "240", "--spp", "16", "--shadow-samples", "16",
            "--tile-rows", "4", "--threads", "1"]
    refs = {}
    for k, scene in enumerate(scenes, 1):
        out = os.path.join(work, f"ref{k}.png")
        r = run([os.path.join(build, "fastrt"), scene, "-q", "-o", out] + slow)
        check(r.returncode == 0, f"fastrt {scene}: {r.stderr}")
        refs[k] = read(out)
    os.makedirs(os.path.join(work, "m"))
    ck = os.path.join(work, "m", "frame-%03d.ckpt")
    movie = scenes + slow + ["-q", "-o", pattern(work, "m"), "--checkpoint", ck, "--resume"]
    proc = subprocess.Popen(first + movie, env=ENV, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    ck2 = os.path.join(work, "m", "frame-002.ckpt")
    t0 = time.time()
    while not (os.path.exists(ck2) and os.path.getsize(ck2) > 50_000):
        check(proc.poll() is None, "the movie ended before frame 2 could be interrupted")
        check(time.time() - t0 < 60, "frame 2's checkpoint did not grow")
        time.sleep(0.02)
    proc.send_signal(signal.SIGUSR1)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise Fail("the stopped movie hung")
    check(proc.returncode == 3, f"exit {proc.returncode}, expected 3: {err!r}")
    check("MPI_ABORT" not in err, f"the stop ended by MPI_Abort: {err!r}")
    check_frames(work, "m", refs, [1])
    check(os.path.exists(ck2), "frame 2's checkpoint is gone")
    check(not os.path.exists(os.path.join(work, "m", "frame-001.ckpt")),
          "frame 1's checkpoint was left")
    check(not os.path.exists(frame_png(work, "m", 2)), "frame 2 written by a stopped job")
    check(not os.path.exists(frame_png(work, "m", 3)), "frame 3 written by a stopped job")
    stats_path = os.path.join(work, "resume.json")
    r = run(second + movie + ["--stats", stats_path])
    check(r.returncode == 0, f"resume: exit {r.returncode}: {r.stderr}")
    check_frames(work, "m", refs, [1, 2, 3])
    with open(stats_path) as f:
        frames = json.load(f)["frames"]
    check([f["skipped"] for f in frames] == [True, False, False], f"resume: {frames}")
    # fastrt-mpi counts the tiles taken from the checkpoint; fastrt lists those it rendered
    # (60 bands of 4 rows make the frame).
    resumed = frames[1].get("tiles_resumed", 60 - len(frames[1]["tile_seconds"]))
    check(resumed > 0, "frame 2 took nothing from its checkpoint")
    check(sorted(os.listdir(os.path.join(work, "m"))) ==
          ["frame-001.png", "frame-002.png", "frame-003.png"],
          f"leftovers: {os.listdir(os.path.join(work, 'm'))}")


def case_progress(build, work):
    """The plain progress lines of a movie name the frame and the frames done, and end with
    the movie's time left."""
    scenes = make_frames(work, 3)
    env = dict(ENV, FASTRT_PROGRESS_SECONDS="0")
    for name, cmd in commands(build)[:2]:
        os.makedirs(os.path.join(work, name))
        r = subprocess.run(cmd + scenes + SIZE + ["--tile-rows", "8", "-o", pattern(work, name)],
                           env=env, capture_output=True, text=True, timeout=120)
        check(r.returncode == 0, f"{name}: {r.stderr}")
        program = "fastrt" if name == "fastrt" else "fastrt-mpi"
        lines = [l for l in own_lines(r.stderr) if "% done" in l]
        for k in (1, 2, 3):
            mine = [l for l in lines if l.startswith(f"{program}: frame {k}, {k - 1}/3 frames done, ")]
            check(mine, f"{name}: no progress line for frame {k}: {r.stderr!r}")
            for l in mine:
                check(re.search(r", [0-9.]+ s left, movie [0-9.]+ s left$", l), f"{name}: {l!r}")
        check(len(lines) == sum(1 for l in lines if ", movie " in l), f"{name}: {lines}")


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--build", required=True)
    ap.add_argument("case", choices=sorted(CASES))
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="fastrt_movie_") as work:
        try:
            CASES[a.case](os.path.abspath(a.build), work)
        except Fail as e:
            print(f"FAIL {a.case}: {e}", file=sys.stderr)
            return 1
    print(f"ok {a.case}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
