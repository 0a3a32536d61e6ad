#!/usr/bin/env python3
"""fastrt-mpi through a real mpirun: bits, bad input, kill -9, signals, resume.

Run by ctest, one case per test:  mpi_integration.py --build DIR CASE
"""
import argparse
import glob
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
    # A NUL byte, and a key that would drive the terminal (docs/robustness.md, classes 6, 7):
    # the same one escaped line as fastrt, printable, from rank 0 only.
    for name, text in [("nul.json", b'{"image": {"width": 8, "height": 8}}\n\x00 garbage\n'),
                       ("esc.json", b'{"\\u001b]0;title\\u0007": 1}\n')]:
        scene = os.path.join(work, name)
        with open(scene, "wb") as f:
            f.write(text)
        single = run([os.path.join(build, "fastrt"), scene, "-o", out])
        check(single.returncode == 2, f"{name}: fastrt exit {single.returncode}")
        r = run(mpirun(3) + [os.path.join(build, "fastrt-mpi"), scene, "-o", out], timeout=60)
        check(r.returncode == 2, f"{name}: exit {r.returncode}, expected 2: {r.stderr!r}")
        check(r.stderr.count(single.stderr) == 1, f"{name}: {r.stderr!r} vs {single.stderr!r}")
        line = single.stderr.rstrip("\n")
        check(("NUL byte in the file" in line) if name == "nul.json" else ("\\x1B]0;title" in line),
              f"{name}: {line!r}")
        check(all(0x20 <= ord(c) != 0x7F for c in line), f"{name}: control byte in {line!r}")
        check(not os.path.exists(out), f"{name}: an output file was written")
    r = run(mpirun(2) + [os.path.join(build, "fastrt-mpi"), "--sampling", "ad\x1b[2Japtive"],
            timeout=60)
    check(r.returncode == 2, f"bad option value: exit {r.returncode}")
    check("ad\\x1B[2Japtive" in r.stderr and "\x1b" not in r.stderr, f"option: {r.stderr!r}")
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


def wait_for_ranks(proc, n, timeout=10):
    """{rank: pid} once mpirun has started n ranks (or what there is after `timeout` s)."""
    ranks = {}
    t0 = time.time()
    while time.time() - t0 < timeout:
        ranks = rank_pids(proc.pid)
        if len(ranks) == n:
            break
        time.sleep(0.05)
    return ranks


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
    elif how in ("worker_first", "master_only"):
        # One rank gets the signal: a worker (it tells the master), or rank 0 alone (the
        # workers, which never see it, are told to halt).
        ranks = wait_for_ranks(proc, 3, timeout=5)
        victim = 2 if how == "worker_first" else 0
        check(victim in ranks, f"rank {victim} not found among {ranks}")
        os.kill(ranks[victim], signal.SIGTERM if how == "worker_first" else signal.SIGUSR1)
    else:
        ranks = wait_for_ranks(proc, 3, timeout=5)
        victim = {"kill_worker": 2, "kill_master": 0}[how]
        check(victim in ranks, f"rank {victim} not found among {ranks}")
        os.kill(ranks[victim], signal.SIGKILL)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise Fail(f"{how}: the job hung instead of ending")
    check(proc.returncode != 0, f"{how}: exit code 0 after interruption")
    if how in ("sigterm", "sigusr1", "worker_first", "master_only"):
        check("--resume" in err, f"no resume hint in: {err!r}")
        check(os.path.exists(os.path.join(work, "out.preview.png")), "no preview written")
        # A coordinated stop: every rank finalizes, no MPI_Abort.
        check("MPI_ABORT" not in err, f"{how}: the stop ended by MPI_Abort: {err!r}")
        name = "SIGUSR1" if how in ("sigusr1", "master_only") else "SIGTERM"
        check(f"stopped by {name}" in err, f"{how}: no 'stopped by {name}' in {err!r}")
    if how in ("worker_first", "master_only"):
        check(proc.returncode == 3, f"{how}: exit {proc.returncode}, expected 3: {err!r}")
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


def case_worker_first_resume(build, work):
    interrupted_then_resumed(build, work, "worker_first")


def case_master_only_resume(build, work):
    interrupted_then_resumed(build, work, "master_only")


def case_unanswered_stop(build, work):
    """A worker that cannot answer the stop (SIGSTOP) while rank 0 gets SIGTERM: rank 0 waits
    protocol.h's kHaltAnswerSeconds (5 s) for it, then ends the job with MPI_Abort, the
    checkpoint flushed: the job ends rather than hanging in MPI_Finalize."""
    ck = os.path.join(work, "ck.bin")
    mpi = os.path.join(build, "fastrt-mpi")
    proc = subprocess.Popen(mpirun(3) + [mpi] + SLOW + ["--checkpoint", ck, "-o",
                                                        os.path.join(work, "out.png")],
                            env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_for_tiles(ck, 100_000, proc)
    ranks = wait_for_ranks(proc, 3, timeout=5)
    check(0 in ranks and 2 in ranks, f"ranks {ranks}")
    os.kill(ranks[2], signal.SIGSTOP)
    os.kill(ranks[0], signal.SIGTERM)
    t0 = time.time()
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise Fail("the job hung with a worker that does not answer")
    took = time.time() - t0
    check(proc.returncode == 3, f"exit {proc.returncode}, expected 3: {err!r}")
    check("did not answer the stop within 5 s" in err, f"no fallback line: {err!r}")
    check(5 <= took < 30, f"the job ended {took:.1f} s after the signal")
    check(os.path.getsize(ck) >= 100_000, "the checkpoint was not kept")
    print(f"unanswered stop: job ended {took:.2f} s after SIGTERM to rank 0")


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


def case_straggler(build, work):
    """A worker that stops dead mid-frame (SIGSTOP: a node paused by its hypervisor or swapping)
    while holding tiles: the master gives its tiles to the other worker, so every tile of the
    frame is in (the checkpoint holds them all) while the straggler is still stopped. Without
    the re-issue the frame could not end before the straggler resumes. The outputs are renamed
    into place once every worker has reported (docs/robustness.md, class 9). Same bits as
    fastrt."""
    args = ["--width", "200", "--height", "150", "--sampling", "naive", "--spp", "16",
            "--shadow-samples", "16", "--threads", "1", "--tile-rows", "2", "-q"]
    ref = reference(build, work, args)
    # The size of the checkpoint of the whole frame (the same tiles: full-width 2-row bands).
    full_ck = os.path.join(work, "full.bin")
    r = run([os.path.join(build, "fastrt")] + args + ["--checkpoint", full_ck, "-o",
                                                      os.path.join(work, "full.png")])
    check(r.returncode == 0, f"fastrt failed: {r.stderr}")
    full_size = os.path.getsize(full_ck)
    ck = os.path.join(work, "ck.bin")
    png = os.path.join(work, "out.png")
    exr = os.path.join(work, "out.exr")
    stats = os.path.join(work, "s.json")
    mpi = os.path.join(build, "fastrt-mpi")
    proc = subprocess.Popen(mpirun(3) + [mpi] + args + ["--checkpoint", ck, "-o", png, "--exr",
                                                        exr, "--stats", stats],
                            env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    ranks = wait_for_ranks(proc, 3)
    check(2 in ranks, f"rank 2 not found among {ranks}")
    wait_for_tiles(ck, 30_000, proc)  # a few tiles of 200x2 pixels (~5 KB each) are in
    os.kill(ranks[2], signal.SIGSTOP)
    stopped_at = time.time()
    stop_for = 30.0  # the straggler resumes after this, or once the frame is complete
    png_after = None
    try:
        while time.time() - stopped_at < stop_for:
            if os.path.getsize(ck) >= full_size:
                png_after = time.time() - stopped_at
                break
            check(proc.poll() is None, "the job ended while a worker was stopped")
            time.sleep(0.02)
    finally:
        os.kill(ranks[2], signal.SIGCONT)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise Fail("the job hung after the straggler resumed")
    check(png_after is not None,
          f"the frame was not complete {stop_for} s after a worker stopped: its tiles were not "
          "re-issued")
    check(proc.returncode == 0, f"exit {proc.returncode}: {err}")
    check(same_file(exr, ref), "the image differs from fastrt's")
    import json
    with open(stats) as f:
        s = json.load(f)
    check(s["duplicates_issued"] >= 1, f"no duplicate issued: {s['duplicates_issued']}")
    check(os.path.exists(png), "no PNG written")
    print(f"straggler: every tile in {png_after:.2f} s after the worker stopped; "
          f"duplicates issued {s['duplicates_issued']}, wasted {s['duplicates_wasted']}; "
          f"tiles by rank {[w['tiles'] for w in s['workers']]}")


def case_mpirun_sigterm_exit(build, work):
    """SIGTERM to mpirun itself: the ranks checkpoint and stop with 3, but Open MPI's mpirun
    reports 1 for a job it was told to terminate, whatever the ranks returned. The job script
    (scripts/slurm/fastrt.sbatch with LAUNCHER=mpirun, run here as a plain script) maps a
    non-zero status after a signal it forwarded to the documented 3; the resubmission resumes
    to the bits of an uninterrupted render."""
    ref = reference(build, work, SLOW)
    out = os.path.join(work, "out")
    env = dict(ENV, LAUNCHER="mpirun", LAUNCHER_OPTS="--oversubscribe", SLURM_NTASKS="3",
               SLURM_JOB_NAME="term", FASTRT_BIN=build, OUTPUT=out, EXR="1",
               FASTRT_OPTS=" ".join(SLOW))
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                          "slurm", "fastrt.sbatch")
    proc = subprocess.Popen(["bash", script], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    # The script keys the checkpoint's name by the settings: term-default-KEY.ckpt.
    t0 = time.time()
    while not glob.glob(os.path.join(out, "term-default-*.ckpt")):
        check(time.time() - t0 < 60 and proc.poll() is None, "no checkpoint appeared")
        time.sleep(0.05)
    ck = glob.glob(os.path.join(out, "term-default-*.ckpt"))[0]
    wait_for_tiles(ck, 100_000, proc)
    proc.send_signal(signal.SIGTERM)
    try:
        _, err = proc.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise Fail("the job script hung after SIGTERM")
    check("stopped by SIGTERM" in err, f"the master did not report the stop: {err!r}")
    check("mpirun exit code 1" in err, f"mpirun's own exit code changed (docs): {err!r}")
    check(proc.returncode == 3, f"job script exit {proc.returncode}, expected 3: {err!r}")
    check(os.path.getsize(ck) >= 100_000, "the checkpoint was not kept")
    r = subprocess.run(["bash", script], env=env, capture_output=True, text=True, timeout=120)
    check(r.returncode == 0, f"resubmission: exit {r.returncode}: {r.stderr}")
    exrs = [f for f in os.listdir(out) if f.endswith(".exr")]
    check(len(exrs) == 1, f"expected one EXR, found {exrs}")
    check(same_file(os.path.join(out, exrs[0]), ref), "the resumed image differs")


def case_stop_while_loading(build, work):
    """SIGTERM to rank 0 while it loads a large mesh and the workers wait in the start
    broadcast: every rank ends, the job exits 3 within seconds, nothing is written."""
    obj = os.path.join(work, "big.obj")
    n = 400  # a (n+1)^2-vertex grid: 160,801 vertices, 320,000 triangles
    with open(obj, "w") as f:
        f.write("".join(f"v {i / n} {j / n} 0\n" for i in range(n + 1) for j in range(n + 1)))
        f.write("".join(f"f {i * (n + 1) + j + 1} {i * (n + 1) + j + 2} {(i + 1) * (n + 1) + j + 1}\n"
                        f"f {i * (n + 1) + j + 2} {(i + 1) * (n + 1) + j + 2} {(i + 1) * (n + 1) + j + 1}\n"
                        for i in range(n) for j in range(n)))
    scene = os.path.join(work, "big.json")
    meshes = ",".join(f'{{"type": "mesh", "file": "big.obj", "material": "m", '
                      f'"transform": {{"translate": [0, 0, {-k}]}}}}' for k in range(40))
    with open(scene, "w") as f:
        f.write('{"camera": {"position": [0.5, 0.5, 3], "look_at": [0.5, 0.5, 0]},'
                '"materials": {"m": {"diffuse": [0.8, 0.8, 0.8]}},'
                f'"objects": [{meshes}],'
                '"lights": [{"type": "point", "position": [0, 0, 5], "color": [1, 1, 1]}]}')
    png = os.path.join(work, "out.png")
    proc = subprocess.Popen(mpirun(3) + [os.path.join(build, "fastrt-mpi"), scene, "-o", png,
                                         "-q"],
                            env=ENV, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    ranks = wait_for_ranks(proc, 3)
    check(0 in ranks, f"rank 0 not found among {ranks}")
    # In the load: rank 0 has read a few mesh files (each about 9 MB).
    t0 = time.time()
    while time.time() - t0 < 60:
        try:
            with open(f"/proc/{ranks[0]}/io") as f:
                rchar = int(next(l for l in f if l.startswith("rchar")).split()[1])
        except OSError:
            rchar = 0  # rank 0 has ended: the poll below says how
        if rchar > 30_000_000:
            break
        if proc.poll() is not None:
            raise Fail(f"the job ended before it could be interrupted: {proc.communicate()[1]!r}")
        time.sleep(0.01)
    os.kill(ranks[0], signal.SIGTERM)
    sent = time.time()
    try:
        _, err = proc.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        proc.kill()
        raise Fail("the job hung after rank 0 was stopped while loading")
    took = time.time() - sent
    check(proc.returncode == 3, f"exit {proc.returncode}, expected 3: {err!r}")
    check("stopped by SIGTERM" in err, f"no stop message: {err!r}")
    check(not os.listdir(work) or not any(f.startswith("out") for f in os.listdir(work)),
          f"an output was written: {os.listdir(work)}")
    check(took < 10, f"the job took {took:.1f} s to end")
    print(f"stop while loading: job ended {took:.2f} s after SIGTERM to rank 0")

MASTER_EVENTS = ["mpi_init", "hellos", "scene_loaded", "scene_encoded", "scene_broadcast",
                 "first_tile_sent", "last_tile_received", "stops_sent", "image_encoded",
                 "workers_reported", "report"]
WORKER_EVENTS = ["mpi_init", "hellos", "start_received", "scene_received", "scene_decoded",
                 "bvh_built", "first_tile_started", "last_tile_sent", "stop_received"]
LOCAL_EVENTS = ["scene_loaded", "bvh_built", "last_tile_done", "image_encoded", "report"]


def check_timeline(timeline, expected, who):
    """The events are these, in this order, at non-negative, non-decreasing times."""
    check(list(timeline) == expected, f"{who}: events {list(timeline)}, expected {expected}")
    times = list(timeline.values())
    check(all(t >= 0 for t in times), f"{who}: a negative time in {timeline}")
    check(all(a <= b for a, b in zip(times, times[1:])), f"{who}: not in order: {timeline}")


def case_timeline(build, work):
    """--stats has every rank's timeline, its events in order; the stop messages go out before
    the image's final work; the master's streamed PNG (no other output) is fastrt's, byte for
    byte, for in-order bands and for out-of-order tiles of several columns; --verbose prints
    one timeline line per rank, each rank's MPI_Finalize and the one-node start-up settings."""
    import json
    base = ["--width", "120", "--height", "90", "-q"]
    ref_png = os.path.join(work, "ref.png")
    ref_stats = os.path.join(work, "ref.json")
    r = run([os.path.join(build, "fastrt")] + base + ["-o", ref_png, "--stats", ref_stats])
    check(r.returncode == 0, f"fastrt failed: {r.stderr}")
    with open(ref_stats) as f:
        check_timeline(json.load(f)["timeline"], LOCAL_EVENTS, "fastrt")
    mpi = os.path.join(build, "fastrt-mpi")
    for np, extra in [(2, []), (3, ["--threads", "1"]),
                      (3, ["--threads", "1", "--tile-rows", "3", "--tile-cols", "17"])]:
        png = os.path.join(work, "m.png")
        stats = os.path.join(work, "m.json")
        r = run(mpirun(np) + [mpi] + base + extra + ["-o", png, "--stats", stats])
        check(r.returncode == 0, f"np {np} {extra}: exit {r.returncode}: {r.stderr}")
        check(same_file(png, ref_png), f"np {np} {extra}: streamed PNG differs from fastrt's")
        with open(stats) as f:
            s = json.load(f)
        check_timeline(s["timeline"], MASTER_EVENTS, f"np {np} rank 0")
        check(len(s["workers"]) == np - 1, f"np {np}: {len(s['workers'])} workers reported")
        for w in s["workers"]:
            check_timeline(w["timeline"], WORKER_EVENTS, f"np {np} rank {w['rank']}")
            check(w["start_after_master_seconds"] is not None, f"rank {w['rank']}: no offset")
    # --verbose, not -q: a line per rank, and the finalize lines after the report.
    r = run(mpirun(3) + [mpi, "--width", "48", "--height", "36", "--threads", "1", "-v", "-o",
                         os.path.join(work, "v.png")])
    check(r.returncode == 0, f"verbose: exit {r.returncode}: {r.stderr}")
    for rank in range(3):
        check(f"rank {rank} timeline (s): mpi_init " in r.stderr, f"no rank {rank} line: {r.stderr}")
        check(f"rank {rank}: MPI_Finalize " in r.stderr, f"no rank {rank} finalize: {r.stderr}")
    # Every rank on this node: fastrt-mpi's own start-up settings, or the user's where set.
    check("MPI start-up: every rank on this node: pml ob1, no hwloc I/O discovery\n" in r.stderr,
          f"no one-node start-up line: {r.stderr}")
    r = run(mpirun(2) + ["-x", "OMPI_MCA_pml=ob1", "-x", "HWLOC_COMPONENTS=-pci", mpi, "--width",
                         "8", "--height", "8", "-v", "-o", os.path.join(work, "v.png")])
    check(r.returncode == 0, f"user settings: exit {r.returncode}: {r.stderr}")
    check("pml ob1 (yours), HWLOC_COMPONENTS=-pci (yours)\n" in r.stderr,
          f"user settings not kept: {r.stderr}")


def case_disk_full(build, work):
    """An output that cannot be written (a full disk, simulated by a file size limit with SIGXFSZ
    ignored): exit 2, one line naming the file and the reason, none of the outputs left and no
    temporary file (docs/robustness.md, "Class 9"); with workers and with one rank."""
    mpi = os.path.join(build, "fastrt-mpi")
    # No shared-memory transport: its segment files would meet the size limit first. The
    # limit is in sh's ulimit blocks (512 bytes in dash): here a 64x48 PNG is about 5 KB and
    # its EXR 30 KB.
    for np, limit_blocks, args, victim in [
            (2, 16, ["--width", "64", "--height", "48", "--exr", "a.exr", "--heatmap", "h.png",
                     "--stats", "s.json"], "a.exr"),
            (1, 16, ["--width", "64", "--height", "48", "--exr", "a.exr"], "a.exr"),
            (2, 1, ["--width", "8", "--height", "8", "--heatmap", "h.png", "--stats", "s.json"],
             "s.json"),
            # The PNG alone: the master streams it, and the write fails in the frame.
            (3, 4, ["--width", "160", "--height", "120", "--threads", "1", "--tile-rows", "4"],
             "a.png")]:
        folder = os.path.join(work, f"np{np}_{victim}")
        os.mkdir(folder)
        inner = " ".join([mpi, "-q", "-o", "a.png"] + args)
        r = run(mpirun(np) + ["--mca", "btl", "self,tcp", "sh", "-c",
                              f"trap '' XFSZ; ulimit -f {limit_blocks}; exec {inner}"],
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
