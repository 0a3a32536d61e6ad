#!/usr/bin/env python3
"""fastrt-mpi through a real mpirun: bits, bad input, kill -9, signals, resume.

Run by ctest, one case per test:  mpi_integration.py --build DIR CASE
"""
import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_btl_tcp_if_include="lo", OMPI_MCA_oob_tcp_if_include="lo")
# A render that lasts a few seconds, so a test can interrupt it midway.
SLOW = ["--width", "400", "--height", "300", "--sampling", "naive", "--spp", "16",
        "--shadow-samples", "16", "--threads", "1", "--tile-rows", "4", "-q"]


class Fail(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Fail(what)


def mpirun(np):
    return ["mpirun", "--oversubscribe", "--bind-to", "none", "-np", str(np)]


def run(cmd, timeout=120, **kw):
    return subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=timeout, **kw)


def same_file(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


def reference(build, work, args, name="ref"):
    exr = os.path.join(work, name + ".exr")
    r = run([os.path.join(build, "fastrt")] + args + ["-o", os.path.join(work, name + ".png"),
                                                      "--exr", exr])
    check(r.returncode == 0, f"fastrt failed: {r.stderr}")
    return exr


def case_bits(build, work):
    """-np 1..4 (4 oversubscribed), several thread counts and tile heights: fastrt's bits."""
    base = ["--width", "96", "--height", "72", "-q"]
    ref = reference(build, work, base)
    mpi = os.path.join(build, "fastrt-mpi")
    for np, extra in [(1, []), (2, ["--threads", "1"]), (2, ["--tile-rows", "5"]),
                      (3, ["--threads", "1", "--tile-rows", "1"]), (4, ["--threads", "2"]),
                      (3, ["--threads", "1", "--tile-rows", "7", "--tile-cols", "20"])]:
        exr = os.path.join(work, f"np{np}.exr")
        r = run(mpirun(np) + [mpi] + base + extra + ["-o", os.path.join(work, "m.png"), "--exr", exr])
        check(r.returncode == 0, f"np {np} {extra}: exit {r.returncode}: {r.stderr}")
        check(same_file(exr, ref), f"np {np} {extra}: image differs from fastrt's")
    # Naive sampling too (other code paths, same invariant).
    ref_n = reference(build, work, base + ["--sampling", "naive"], "refn")
    exr = os.path.join(work, "naive3.exr")
    r = run(mpirun(3) + [mpi] + base + ["--sampling", "naive", "--threads", "1", "-o",
                                        os.path.join(work, "n.png"), "--exr", exr])
    check(r.returncode == 0 and same_file(exr, ref_n), f"naive np 3 differs: {r.stderr}")
    # A Tachyon scene (loaded on rank 0, broadcast encoded): cylinders, rings, a sphere light's
    # soft shadows and ambient occlusion, the same bits as fastrt.
    dat = os.path.join(work, "t.dat")
    with open(dat, "w") as f:
        f.write(TACHYON_SCENE)
    ref_t = reference(build, work, [dat, "-q"], "reft")
    exr = os.path.join(work, "tachyon3.exr")
    r = run(mpirun(3) + [mpi, dat, "-q", "--threads", "1", "-o", os.path.join(work, "t.png"),
                         "--exr", exr])
    check(r.returncode == 0 and same_file(exr, ref_t), f"Tachyon scene np 3 differs: {r.stderr}")


TACHYON_SCENE = """BEGIN_SCENE
RESOLUTION 64 48
SHADER_MODE FULL AMBIENT_OCCLUSION AMBIENT_COLOR 0.3 0.3 0.3 RESCALE_DIRECT 0.8 SAMPLES 4
END_SHADER_MODE
CAMERA ZOOM 1 ASPECTRATIO 1 ANTIALIASING 3 RAYDEPTH 3
  CENTER 0 1 -6 VIEWDIR 0 -0.1 1 UPDIR 0 1 0 END_CAMERA
LIGHT CENTER 2 4 -3 RAD 0.5 COLOR 0.8 0.8 0.8
TEXDEF red AMBIENT 0.1 DIFFUSE 0.8 SPECULAR 0.2 OPACITY 1 PHONG PLASTIC 0.5 PHONG_SIZE 30
  COLOR 1 0.2 0.2 TEXFUNC 0
TEXDEF grey AMBIENT 0.1 DIFFUSE 0.8 SPECULAR 0 OPACITY 1 COLOR 0.8 0.8 0.8 TEXFUNC 0
SPHERE CENTER 0 0.5 0 RAD 0.7 red
FCYLINDER BASE 1.2 -0.2 0.5 APEX 1.2 1.5 0.5 RAD 0.2 red
RING CENTER -1.2 0.3 0 NORMAL 0 0.3 -1 INNER 0.2 OUTER 0.5 red
PLANE CENTER 0 -0.2 0 NORMAL 0 1 0 grey
END_SCENE
"""


def case_chunked_broadcast(build, work):
    """The scene broadcast in chunks of a few hundred bytes (FASTRT_MPI_CHUNK_BYTES, a
    diagnostic): many MPI_Bcast calls, a partial last chunk, and fastrt's bits."""
    import json
    mpi = os.path.join(build, "fastrt-mpi")
    dat = os.path.join(work, "t.dat")
    with open(dat, "w") as f:
        f.write(TACHYON_SCENE)
    for scene, name in [([], "default"), ([dat], "tachyon")]:
        base = scene + ["--width", "64", "--height", "48", "-q"]
        ref = reference(build, work, base, "ref_" + name)
        exr = os.path.join(work, name + ".exr")
        stats = os.path.join(work, name + ".json")
        env = dict(ENV, FASTRT_MPI_CHUNK_BYTES="300")
        r = subprocess.run(mpirun(3) + ["-x", "FASTRT_MPI_CHUNK_BYTES", mpi] + base +
                           ["--threads", "1", "-o", os.path.join(work, name + ".png"), "--exr",
                            exr, "--stats", stats], env=env, capture_output=True, text=True,
                           timeout=120)
        check(r.returncode == 0, f"{name}: exit {r.returncode}: {r.stderr}")
        check(same_file(exr, ref), f"{name}: chunked broadcast gave another image than fastrt's")
        with open(stats) as f:
            s = json.load(f)
        expected = (s["scene_bytes"] + 299) // 300
        check(s["broadcast_chunks"] == expected and expected >= 2,
              f"{name}: {s['broadcast_chunks']} chunks for {s['scene_bytes']} bytes")
    # A malformed value is refused on rank 0 with one line, exit 2 on every rank.
    env = dict(ENV, FASTRT_MPI_CHUNK_BYTES="lots")
    r = subprocess.run(mpirun(2) + ["-x", "FASTRT_MPI_CHUNK_BYTES", mpi, "-q", "-o",
                                    os.path.join(work, "never.png")], env=env,
                       capture_output=True, text=True, timeout=60)
    check(r.returncode == 2, f"malformed chunk size: exit {r.returncode}: {r.stderr}")
    check("FASTRT_MPI_CHUNK_BYTES" in r.stderr, f"no message naming the variable: {r.stderr!r}")
    check(not os.path.exists(os.path.join(work, "never.png")), "an output file was written")


def case_bad_scene(build, work):
    """A bad scene: the same one line as fastrt, exit 2 from every rank, quickly, no output."""
    scene = os.path.join(work, "bad.json")
    with open(scene, "w") as f:
        f.write('{"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": -1}]}\n')
    out = os.path.join(work, "never.png")
    single = run([os.path.join(build, "fastrt"), scene, "-o", out])
    t0 = time.time()
    r = run(mpirun(3) + [os.path.join(build, "fastrt-mpi"), scene, "-o", out], timeout=60)
    check(time.time() - t0 < 30, "bad scene took too long")
    check(r.returncode == 2, f"exit {r.returncode}, expected 2: {r.stderr}")
    check(single.stderr.strip() in r.stderr, f"message differs: {r.stderr!r} vs {single.stderr!r}")
    check(not os.path.exists(out), "an output file was written")
    r = run(mpirun(2) + [os.path.join(build, "fastrt-mpi"), "--spp", "0"], timeout=60)
    check(r.returncode == 2, f"bad option: exit {r.returncode}")
    # Two options that name one file (docs/robustness.md, "Paths"): refused on rank 0 by the
    # same check as fastrt's, before anything is written.
    good = os.path.join(work, "good.json")
    text = '{"image": {"width": 16, "height": 12}}\n'
    with open(good, "w") as f:
        f.write(text)
    r = run(mpirun(2) + [os.path.join(build, "fastrt-mpi"), good, "-q", "--checkpoint", good,
                         "-o", out], timeout=60)
    check(r.returncode == 2, f"clash: exit {r.returncode}, expected 2: {r.stderr}")
    check("--checkpoint and the scene file name the same file" in r.stderr, f"clash: {r.stderr!r}")
    with open(good) as f:
        check(f.read() == text, "the scene was overwritten")
    check(not os.path.exists(out), "an output file was written")


def wait_for_tiles(ck, min_bytes, proc, timeout=60):
    t0 = time.time()
    while time.time() - t0 < timeout:
        if os.path.exists(ck) and os.path.getsize(ck) >= min_bytes:
            return
        check(proc.poll() is None, "render ended before it could be interrupted")
        time.sleep(0.05)
    raise Fail("checkpoint did not grow")


def rank_pids(mpirun_pid):
    """{rank: pid} of the processes mpirun started."""
    out = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/environ", "rb") as f:
                env = f.read().split(b"\0")
            with open(f"/proc/{pid}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
        except OSError:
            continue
        if ppid != mpirun_pid:
            continue
        for e in env:
            if e.startswith(b"OMPI_COMM_WORLD_RANK="):
                out[int(e.split(b"=")[1])] = int(pid)
    return out


def interrupted_then_resumed(build, work, how):
    ref = reference(build, work, SLOW)
    ck = os.path.join(work, "ck.bin")
    png = os.path.join(work, "out.png")
    exr = os.path.join(work, "out.exr")
    mpi = os.path.join(build, "fastrt-mpi")
    cmd = [mpi] + SLOW + ["--checkpoint", ck, "-o", png, "--exr", exr]
    proc = subprocess.Popen(mpirun(3) + cmd, env=ENV, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    wait_for_tiles(ck, 200_000, proc)  # a few tiles of 400x4 pixels (~21 KB each)
    if how in ("sigterm", "sigusr1"):
        # mpirun forwards SIGUSR1 (SLURM's time-limit warning) to every rank.
        proc.send_signal(signal.SIGTERM if how == "sigterm" else signal.SIGUSR1)
    else:
        ranks = {}
        for _ in range(100):
            ranks = rank_pids(proc.pid)
            if len(ranks) == 3:
                break
            time.sleep(0.05)
        victim = {"kill_worker": 2, "kill_master": 0}[how]
        check(victim in ranks, f"rank {victim} not found among {ranks}")
        os.kill(ranks[victim], signal.SIGKILL)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise Fail(f"{how}: the job hung instead of ending")
    check(proc.returncode != 0, f"{how}: exit code 0 after interruption")
    if how in ("sigterm", "sigusr1"):
        check("--resume" in err, f"no resume hint in: {err!r}")
        check(os.path.exists(os.path.join(work, "out.preview.png")), "no preview written")
    check(not os.path.exists(exr), f"{how}: final image written by an interrupted job")
    size_before = os.path.getsize(ck)
    # Resume with another rank count and thread count: same bits as an uninterrupted render.
    # After SIGTERM, also another tile geometry (2-D tiles over the bands done so far).
    geometry = ["--tile-cols", "64"] if how == "sigterm" else []
    r = run(mpirun(2) + [mpi] + [a for a in SLOW if a not in ("--threads", "1")] + geometry +
            ["--threads", "2", "--checkpoint", ck, "--resume", "-o", png, "--exr", exr,
             "--stats", os.path.join(work, "s.json")])
    check(r.returncode == 0, f"resume failed: {r.stderr}")
    check(same_file(exr, ref), f"{how}: resumed image differs from an uninterrupted render")
    import json
    with open(os.path.join(work, "s.json")) as f:
        stats = json.load(f)
    check(stats["tiles_resumed"] > 0, "nothing was taken from the checkpoint")
    check(os.path.getsize(ck) >= size_before, "checkpoint shrank")


def case_sigterm_resume(build, work):
    interrupted_then_resumed(build, work, "sigterm")


def case_sigusr1_resume(build, work):
    interrupted_then_resumed(build, work, "sigusr1")


def case_binding_warning(build, work):
    """mpirun binds each rank to one core when np <= 2: a rank with more threads says so."""
    mpi = os.path.join(build, "fastrt-mpi")
    base = ["--width", "32", "--height", "24", "--threads", "2", "-o", os.path.join(work, "w.png")]
    r = run(["mpirun", "--bind-to", "core", "-np", "2", mpi] + base)
    check(r.returncode == 0, f"exit {r.returncode}: {r.stderr}")
    warnings = [l for l in r.stderr.splitlines() if "warning" in l]
    check(len(warnings) == 1 and "--bind-to none" in warnings[0], f"no single warning: {r.stderr!r}")
    r = run(mpirun(2) + [mpi] + base)
    check("warning" not in r.stderr, f"warning without binding: {r.stderr!r}")


def case_kill_worker_resume(build, work):
    interrupted_then_resumed(build, work, "kill_worker")


def case_kill_master_resume(build, work):
    interrupted_then_resumed(build, work, "kill_master")


def case_foreign_checkpoint(build, work):
    """A checkpoint made for other settings is refused with one clear line."""
    mpi = os.path.join(build, "fastrt-mpi")
    ck = os.path.join(work, "ck.bin")
    base = ["--width", "64", "--height", "48", "-q", "-o", os.path.join(work, "a.png")]
    r = run(mpirun(2) + [mpi] + base + ["--checkpoint", ck])
    check(r.returncode == 0, f"first render failed: {r.stderr}")
    r = run(mpirun(2) + [mpi] + base + ["--spp", "4", "--checkpoint", ck, "--resume"])
    check(r.returncode == 2, f"exit {r.returncode}, expected 2")
    # fastrt-mpi's own output is one line, first; mpirun's banner about the exit code follows.
    ours = [l for l in r.stderr.splitlines() if l.startswith(ck)]
    check(len(ours) == 1 and r.stderr.startswith(ours[0]) and "another scene" in ours[0],
          f"unexpected message: {r.stderr!r}")
    # The same settings resume fine (and find nothing left to do).
    r = run(mpirun(2) + [mpi] + base + ["--checkpoint", ck, "--resume"])
    check(r.returncode == 0, f"matching resume failed: {r.stderr}")


def case_disk_full(build, work):
    """An output that cannot be written (a full disk, simulated by a file size limit with SIGXFSZ
    ignored): exit 2, one line naming the file and the reason, none of the outputs left and no
    temporary file (docs/robustness.md, "Class 9"); with workers and with one rank."""
    mpi = os.path.join(build, "fastrt-mpi")
    # No shared-memory transport: its segment files would meet the size limit first.
    for np, limit_kib, args, victim in [
            (2, 8, ["--width", "64", "--height", "48", "--exr", "a.exr", "--heatmap", "h.png",
                    "--stats", "s.json"], "a.exr"),
            (1, 8, ["--width", "64", "--height", "48", "--exr", "a.exr"], "a.exr"),
            (2, 1, ["--width", "8", "--height", "8", "--heatmap", "h.png", "--stats", "s.json"],
             "s.json")]:
        folder = os.path.join(work, f"np{np}_{victim}")
        os.mkdir(folder)
        inner = " ".join([mpi, "-q", "-o", "a.png"] + args)
        r = run(mpirun(np) + ["--mca", "btl", "self,tcp", "sh", "-c",
                              f"trap '' XFSZ; ulimit -f {limit_kib}; exec {inner}"],
                timeout=60, cwd=folder)
        check(r.returncode == 2, f"np {np} {victim}: exit {r.returncode}, expected 2: {r.stderr}")
        ours = [line for line in r.stderr.splitlines() if line.startswith(victim)]
        check(ours == [f"{victim}: cannot write (File too large)"], f"message: {r.stderr!r}")
        check(os.listdir(folder) == [], f"np {np} {victim}: left {os.listdir(folder)}")


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("case", choices=sorted(CASES))
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="fastrt_mpi_") as work:
        try:
            CASES[a.case](os.path.abspath(a.build), work)
        except Fail as e:
            print(f"FAIL {a.case}: {e}", file=sys.stderr)
            return 1
    print(f"ok {a.case}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
