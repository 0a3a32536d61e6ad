#!/usr/bin/env python3
"""The SLURM job scripts (scripts/slurm/) against a real single-node SLURM.

Run by ctest, one case per test:  slurm_jobs.py --build DIR CASE
  start / stop   bring the local cluster (scripts/slurm/local-cluster.sh) up and down: the
                 ctest fixture around every other case
  bits           fastrt.sbatch (srun, and the mpirun variant): fastrt's bits
  timelimit      a real time limit: SIGUSR1 from SLURM, checkpoint, exit 3; resubmit: same bits
  requeue        the time-limit warning (scancel --signal=USR1 --batch) with
                 REQUEUE_ON_TIMEOUT=1: the job requeues itself and finishes with the same bits
  scancel        scancel of a running job: a clean stop (no MPI_ABORT banner, no killed task,
                 the script's own last lines), no process left behind
  unanswered     a worker that does not answer the stop (SIGSTOP): MPI_Abort after 5 s ends
                 the job; a worker killed outright (SIGKILL) ends it too
  requeue_cap    REQUEUE_ON_TIMEOUT=1 with MAX_REQUEUES=1: the second stop is not requeued
  shared         a second job of the same name and scene is refused while the first runs,
                 and other settings get a checkpoint of their own
  array          fastrt-frames.sbatch renders every entry of a list; a second list cannot
                 overwrite the first's frames
  array_resume   a frame stopped by scancel resumes with the command its log prints
  messages       the scripts' refusals that need no cluster (mpirun as root, task 0, ...)
  movie          fastrt-movie.sbatch renders a 3-frame movie in one job: every frame fastrt's
                 bits; run again, it skips them; other settings are refused
  movie_requeue  the time-limit warning in the middle of a movie with REQUEUE_ON_TIMEOUT=1:
                 the job requeues itself, skips the finished frames, resumes the current one
Exit code 77 (a ctest skip) when SLURM or munge is not installed or the daemons cannot start,
unless FASTRT_REQUIRE_SLURM=1 (then it is a failure).
"""
import argparse
import glob
import json
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import time

SKIP = 77
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLUSTER_SH = os.path.join(ROOT, "scripts", "slurm", "local-cluster.sh")
SBATCH = os.path.join(ROOT, "scripts", "slurm", "fastrt.sbatch")
FRAMES = os.path.join(ROOT, "scripts", "slurm", "fastrt-frames.sbatch")
MOVIE = os.path.join(ROOT, "scripts", "slurm", "fastrt-movie.sbatch")
# Renders that last a few seconds (so that a test can interrupt them midway) and small ones.
SLOW = "--width 400 --height 300 --sampling naive --spp 16 --shadow-samples 16 --tile-rows 4 -q"
SMALL = "--width 160 --height 120"


class Fail(Exception):
    pass


class Skip(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Fail(what)


def log(msg):
    print(msg, flush=True)


class Cluster:
    def __init__(self, build):
        self.build = build
        self.dir = os.environ.get("FASTRT_SLURM_DIR") or os.path.join(build, "slurm-cluster")
        self.env = dict(os.environ, FASTRT_SLURM_DIR=self.dir,
                        SLURM_CONF=os.path.join(self.dir, "slurm.conf"),
                        OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        for k in list(self.env):  # an outer job's settings must not leak into ours
            if k.startswith(("SLURM_", "SBATCH_", "SRUN_")) and k != "SLURM_CONF":
                del self.env[k]

    def run(self, cmd, timeout=60, **kw):
        return subprocess.run(cmd, env=self.env, capture_output=True, text=True,
                              timeout=timeout, **kw)

    def cluster(self, what, timeout=90):
        return self.run([CLUSTER_SH, what], timeout=timeout)

    def require_up(self):
        r = self.cluster("status", timeout=30)
        if r.returncode != 0:
            raise Skip("the local SLURM cluster is not up (the slurm.start test starts it; "
                       f"it skips when SLURM is not installed): {r.stdout}{r.stderr}")

    def sbatch(self, script, cwd, opts=(), export=None):
        exp = "ALL" + "".join(f",{k}={v}" for k, v in (export or {}).items())
        r = self.run(["sbatch", "--parsable", f"--export={exp}"] + list(opts) + [script],
                     cwd=cwd)
        check(r.returncode == 0, f"sbatch failed: {r.stderr}")
        return r.stdout.strip().split(";")[0]

    def job(self, jid):
        """scontrol's fields of a job (kept MinJobAge=300 s after it ends), {} when unknown."""
        r = self.run(["scontrol", "-o", "show", "job", jid])
        if r.returncode != 0:
            return {}
        fields = {}
        for m in re.finditer(r"(\w+)=(\S*)", r.stdout.splitlines()[0]):
            fields.setdefault(m.group(1), m.group(2))
        return fields

    def alive(self, jid):
        r = self.run(["squeue", "-h", "-j", jid, "-o", "%T"])
        return r.returncode == 0 and r.stdout.strip() != ""

    def wait_state(self, jid, states, timeout):
        t0 = time.time()
        while time.time() - t0 < timeout:
            state = self.job(jid).get("JobState", "")
            if state in states:
                return state
            time.sleep(0.1)
        raise Fail(f"job {jid} not in {states} after {timeout} s: {self.job(jid)}")

    def wait_gone(self, jid, timeout):
        """Waits until the job left the queue; returns its final scontrol fields."""
        t0 = time.time()
        while self.alive(jid):
            if time.time() - t0 > timeout:
                self.run(["scancel", jid])
                raise Fail(f"job {jid} still in the queue after {timeout} s: {self.job(jid)}")
            time.sleep(0.1)
        return self.job(jid)


def same_file(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


def reference(c, work, opts, name):
    exr = os.path.join(work, name + ".exr")
    r = c.run([os.path.join(c.build, "fastrt")] + opts.split() + [
        "-q", "-o", os.path.join(work, name + ".png"), "--exr", exr], timeout=120)
    check(r.returncode == 0, f"fastrt failed: {r.stderr}")
    return exr


def processes():
    """(pid, command name, environment entries as bytes) of every process that can be read;
    one that ends or is not ours to read while we look is passed over."""
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/comm") as f:
                comm = f.read().strip()
            with open(f"/proc/{pid}/environ", "rb") as f:
                env = f.read().split(b"\0")
        except OSError:
            continue
        yield int(pid), comm, env


def procs_of_job(jid):
    """PIDs of every process whose environment says it belongs to SLURM job jid."""
    want = f"SLURM_JOB_ID={jid}".encode()
    return [pid for pid, _, env in processes() if want in env]


def rank_pid(jid, rank, timeout=30):
    job = f"SLURM_JOB_ID={jid}".encode()
    procid = f"SLURM_PROCID={rank}".encode()
    t0 = time.time()
    while time.time() - t0 < timeout:
        for pid, comm, env in processes():
            if comm == "fastrt-mpi" and job in env and procid in env:
                return pid
        time.sleep(0.05)
    raise Fail(f"rank {rank} of job {jid} not found")


def wait_for_tiles(c, jid, pattern, min_bytes, timeout=90):
    """The checkpoint matching `pattern` (a glob: fastrt.sbatch keys its name by the
    settings) once it holds min_bytes."""
    t0 = time.time()
    while time.time() - t0 < timeout:
        for ck in glob.glob(pattern):
            if os.path.getsize(ck) >= min_bytes:
                return ck
        check(c.alive(jid), f"job {jid} ended before it could be interrupted: {c.job(jid)}")
        time.sleep(0.05)
    raise Fail(f"checkpoint {pattern} did not grow")


def check_clean_stop(logtext, what, script="fastrt.sbatch"):
    """The log of a stop holds fastrt's own lines only (no Open MPI abort banner, no task
    that SLURM killed, no PMIx error, no srun report), ending with the script's."""
    # SLURM's own record of a requeue: slurmstepd writes it when slurmctld ends the step of
    # a job that requeued itself before the script has exited, a race the script cannot win.
    requeue_record = re.compile(r"^slurmstepd\S*: error: \*\*\* JOB \d+ ON \S+ CANCELLED AT "
                                r"\S+ DUE TO JOB REQUEUE \*\*\*$")
    foreign = [l for l in logtext.splitlines()
               if not l.startswith((f"{script}: ", "fastrt-mpi: ")) and not requeue_record.match(l)]
    check(not foreign, f"{what}: the log of a stop has lines not fastrt's: {foreign}\n{logtext}")
    check(re.search(rf"^{re.escape(script)}: .*checkpoint .* kept", logtext, re.M),
          f"{what}: the script's own 'checkpoint kept' line is missing:\n{logtext}")
    check("stopped by SIG" in logtext, f"{what}: fastrt-mpi's own stop line is missing")


def read(path):
    with open(path) as f:
        return f.read()


def log_times(text):
    """(signal time, end time) in seconds of the day from fastrt.sbatch's log lines."""
    def secs(s):
        h, m, rest = s.split(":")
        return int(h) * 3600 + int(m) * 60 + float(rest)
    sig = re.search(r"got SIGUSR1 at (\d+:\d+:[\d.]+)", text)
    end = re.search(r"the ranks ended at (\d+:\d+:[\d.]+)", text)
    return (secs(sig.group(1)) if sig else None, secs(end.group(1)) if end else None)


def base_export(c, out, **more):
    e = {"FASTRT_BIN": c.build, "OUTPUT": out}
    e.update(more)
    return e


# ---------------------------------------------------------------------------------- cases

def case_start(c, work):
    r = c.cluster("start")
    sys.stdout.write(r.stdout + r.stderr)
    if r.returncode == 4:
        raise Skip("SLURM or munge is not installed (scripts/install-deps.sh installs "
                   "slurmctld slurmd slurm-client munge)")
    if r.returncode != 0:
        raise Skip(f"the local SLURM daemons could not start (exit {r.returncode})")
    c.require_up()
    # `env` in another shell, without the folder given to start, finds it.
    env = {k: v for k, v in c.env.items() if k != "FASTRT_SLURM_DIR"}
    r = subprocess.run([CLUSTER_SH, "env"], env=env, capture_output=True, text=True, timeout=30)
    want = f"export SLURM_CONF={os.path.realpath(c.dir)}/slurm.conf"
    check(r.stdout.strip() == want, f"env after start: {r.stdout!r}, expected {want!r}")


def case_stop(c, work):
    pids = {}
    for name, rel in [("munged", "munge/munged.pid"), ("slurmctld", "slurmctld.pid"),
                      ("slurmd", "slurmd.pid")]:
        try:
            pids[name] = int(read(os.path.join(c.dir, rel)).strip())
        except (OSError, ValueError):
            pass
    r = c.cluster("stop")
    sys.stdout.write(r.stdout + r.stderr)
    check(r.returncode == 0, f"stop failed: exit {r.returncode}")
    for name, pid in pids.items():
        try:
            with open(f"/proc/{pid}/comm") as f:
                check(f.read().strip() != name, f"{name} ({pid}) still runs after stop")
        except OSError:
            pass
    conf = f"SLURM_CONF={c.env['SLURM_CONF']}".encode()
    left = [f"{pid} {comm}" for pid, comm, env in processes()
            if pid != os.getpid() and conf in env
            and comm in ("fastrt-mpi", "slurmstepd", "srun", "mpirun", "orted")]
    check(not left, f"processes of the local cluster left after stop: {left}")


def case_bits(c, work):
    """fastrt.sbatch as it is (2 ranks x 2 threads, srun), and the mpirun variant with 3
    ranks: fastrt's bits, outputs named from the job, the checkpoint gone once done."""
    ref = reference(c, work, SMALL, "ref")
    out = os.path.join(work, "out")
    t_fastrt = []
    for _ in range(3):
        t0 = time.time()
        reference(c, work, SMALL, "again")
        t_fastrt.append(time.time() - t0)
    for launcher, opts in [("srun", []), ("mpirun", ["--ntasks=3", "--cpus-per-task=1"])]:
        exr = os.path.join(work, f"{launcher}.exr")
        t0 = time.time()
        jid = c.sbatch(SBATCH, work, opts, base_export(
            c, out, LAUNCHER=launcher, FASTRT_OPTS=f"{SMALL} --exr {exr}"))
        c.wait_state(jid, ("RUNNING", "COMPLETING", "COMPLETED", "FAILED"), 60)
        t_start = time.time()
        info = c.wait_gone(jid, 120)
        t_end = time.time()
        logtext = read(os.path.join(work, f"fastrt-{jid}.out"))
        check(info.get("JobState") == "COMPLETED" and info.get("ExitCode") == "0:0",
              f"{launcher}: job {jid}: {info.get('JobState')} {info.get('ExitCode')}:\n{logtext}")
        check(os.path.exists(exr) and same_file(exr, ref),
              f"{launcher}: the image differs from fastrt's:\n{logtext}")
        png = os.path.join(out, "default.png")  # named by the scene
        check(os.path.exists(png), f"{launcher}: no {png}")
        with open(os.path.join(out, "default.stats.json")) as f:
            stats = json.load(f)
        ranks = 2 if launcher == "srun" else 3
        check(stats["ranks"] == ranks and len(stats["workers"]) == ranks - 1,
              f"{launcher}: {stats['ranks']} ranks")
        threads = 2 if launcher == "srun" else 1
        check(all(w["threads"] == threads for w in stats["workers"]),
              f"{launcher}: threads per rank {[w['threads'] for w in stats['workers']]}, "
              f"expected {threads} (from --cpus-per-task)")
        check(not glob.glob(os.path.join(out, "*.ckpt")),
              "the checkpoint was kept after the image was written")
        m = re.search(r"done in ([\d.]+) s", logtext)
        log(f"MEASURE bits {launcher}: submit to gone {t_end - t0:.2f} s, running to gone "
            f"{t_end - t_start:.2f} s, launcher step {m.group(1) if m else '?'} s, fastrt-mpi "
            f"render {stats['render_seconds']:.3f} s; fastrt (whole program) "
            f"{sorted(t_fastrt)[1]:.2f} s median of 3")


def case_timelimit(c, work):
    """A job whose time limit is shorter than its render. SLURM checks limits every 30 s
    and sends the warning once limit - N - 30 s have passed (up to 30 s early, never late):
    with --time=1 --signal=B:USR1@20, 10 to 40 s into the job. So that the render outlasts
    that on any machine without costing CPU, the test freezes the worker rank (SIGSTOP) once a
    few tiles are in. The ranks stop together (a clean log), the script waits for the limit so
    that SLURM records TIMEOUT (TIMEOUT_STATE=1, the default) and says when the warning came
    in the first half of the limit; the resubmitted job (the command the log prints) resumes
    and ends with the bits of an uninterrupted render."""
    out = os.path.join(work, "out")
    exr1 = os.path.join(work, "first.exr")
    jid = c.sbatch(SBATCH, work, ["-J", "limit", "--time=1", "--signal=B:USR1@20"],
                   base_export(c, out, FASTRT_OPTS=f"{SLOW} --exr {exr1}"))
    ck = wait_for_tiles(c, jid, os.path.join(out, "limit-default-*.ckpt"), 60_000)
    worker = rank_pid(jid, 1)
    os.kill(worker, signal.SIGSTOP)
    ref = reference(c, work, SLOW, "ref")  # meanwhile: the CPUs are free
    # The frozen worker is let go as soon as the warning has come, so that it answers the stop
    # (a worker that cannot answer ends the job by MPI_Abort: slurm.unanswered).
    logf = os.path.join(work, f"limit-{jid}.out")
    t0 = time.time()
    while "got SIGUSR1" not in read(logf):
        check(time.time() - t0 < 90 and c.alive(jid), f"no warning came:\n{read(logf)}")
        time.sleep(0.05)
    os.kill(worker, signal.SIGCONT)
    info = c.wait_gone(jid, 120)
    logtext = read(logf)
    check("got SIGUSR1" in logtext, f"no time-limit signal reached the script:\n{logtext}")
    check(info.get("JobState") == "TIMEOUT", f"state {info.get('JobState')}, expected TIMEOUT "
          f"(the script waits for the limit):\n{logtext}")
    check("waiting" in logtext and "SLURM records TIMEOUT" in logtext, f"no wait:\n{logtext}")
    check_clean_stop(logtext.split("fastrt.sbatch: waiting")[0], "time limit")
    check(os.path.getsize(ck) >= 60_000, "the checkpoint has no tiles")
    check(not os.path.exists(exr1), "an interrupted job wrote the final image")
    sig, end = log_times(logtext)
    start = info.get("StartTime", "")
    h, m, sec = start.split("T")[1].split(":")
    elapsed = sig - (int(h) * 3600 + int(m) * 60 + int(sec))
    # The script counts whole seconds from squeue, read a moment after the signal; within a
    # second or so of half the limit either answer is right.
    if not 28.5 <= elapsed <= 30.5:
        check(("more than half the job" in logtext) == (elapsed < 30),
              f"the warning {elapsed} s into a 60 s limit: half-limit note wrong:\n{logtext}")
    log(f"MEASURE timelimit: job {jid} started {start}, time limit 60 s, --signal=B:USR1@20: "
        f"signal {logtext.split('got SIGUSR1 at ')[1].split(';')[0]}, ranks ended "
        f"{(end - sig) if sig and end else float('nan'):.3f} s after the signal")
    m = re.search(r"resubmit \(it resumes\): (sbatch .*)$", logtext, re.M)
    check(m, f"no resubmit command in:\n{logtext}")
    exr2 = os.path.join(work, "final.exr")
    cmd = shlex.split(m.group(1))
    check(cmd[1:3] == ["-J", "limit"] and cmd[-1].endswith("fastrt.sbatch"), f"command {cmd}")
    # The printed command, with the final image going elsewhere: FASTRT_OPTS is part of the
    # checkpoint's key, so the --exr path stays and the file is copied after.
    r = c.run(cmd[:1] + ["--parsable"] + cmd[1:], cwd=work)
    check(r.returncode == 0, f"the printed resubmit command failed: {r.stderr}")
    jid2 = r.stdout.strip().split(";")[0]
    info2 = c.wait_gone(jid2, 120)
    logtext2 = read(os.path.join(work, f"limit-{jid2}.out"))
    check(info2.get("ExitCode") == "0:0", f"resubmitted job: {info2.get('ExitCode')}:\n{logtext2}")
    with open(os.path.join(out, "limit-default.stats.json")) as f:
        stats = json.load(f)
    check(stats["tiles_resumed"] > 0, "the resubmitted job did not resume")
    check(same_file(exr1, ref), "the resumed image differs from an uninterrupted render")
    check(not os.path.exists(os.path.join(out, "limit-default.preview.png")),
          "the preview was left once the image was written")
    log(f"MEASURE timelimit: resumed {stats['tiles_resumed']} of {stats['tiles']} tiles")


def requeued_job(c, work, name, out, more, min_bytes=60_000):
    """A SLOW render with REQUEUE_ON_TIMEOUT=1, given the time-limit warning as SLURM sends
    it with --signal=B:USR1 (scancel --signal=USR1 --batch) once tiles are in; returns the job
    id and its checkpoint, the requeued run started."""
    exr = os.path.join(work, f"{name}.exr")
    jid = c.sbatch(SBATCH, work, ["-J", name], base_export(
        c, out, REQUEUE_ON_TIMEOUT=1, FASTRT_OPTS=f"{SLOW} --exr {exr}", **more))
    ck = wait_for_tiles(c, jid, os.path.join(out, f"{name}-default-*.ckpt"), min_bytes)
    r = c.run(["scancel", "--signal=USR1", "--batch", jid])
    check(r.returncode == 0, f"scancel --signal: {r.stderr}")
    return jid, ck, exr


def case_requeue(c, work):
    """The time-limit warning with REQUEUE_ON_TIMEOUT=1: checkpoint, exit 3, scontrol requeue;
    the requeued job (same id, same names) resumes and ends with the bits of an uninterrupted
    render. The stop's log is clean."""
    out = os.path.join(work, "out")
    t_sig = time.time()
    jid, ck, exr = requeued_job(c, work, "rq", out, {})
    ref = reference(c, work, SLOW, "ref")
    info = c.wait_gone(jid, 120)
    logtext = read(os.path.join(work, f"rq-{jid}.out"))
    check(info.get("JobState") == "COMPLETED", f"{info.get('JobState')}:\n{logtext}")
    check(info.get("Restarts") == "1", f"Restarts={info.get('Restarts')}, expected 1:\n{logtext}")
    check("requeuing (restart 1 of at most 5)" in logtext and "restart 1)" in logtext,
          f"no requeue in:\n{logtext}")
    check_clean_stop(logtext.split("requeuing (restart")[0], "requeue")
    check(same_file(exr, ref), "the requeued job's image differs from an uninterrupted render")
    with open(os.path.join(out, "rq-default.stats.json")) as f:
        stats = json.load(f)
    check(stats["tiles_resumed"] > 0, "the requeued job did not resume")
    sig, end = log_times(logtext)
    log(f"MEASURE requeue: signal to ranks ended {end - sig:.3f} s; signal to requeued job "
        f"done {time.time() - t_sig:.1f} s; resumed {stats['tiles_resumed']} of "
        f"{stats['tiles']} tiles")


def case_requeue_cap(c, work):
    """MAX_REQUEUES=1: the first time-limit stop requeues the job, the second (restart 1) does
    not: the job ends with the checkpoint kept and the resubmit command, instead of requeueing
    forever."""
    out = os.path.join(work, "out")
    jid, ck, _ = requeued_job(c, work, "cap", out, {"MAX_REQUEUES": "1"})
    logf = os.path.join(work, f"cap-{jid}.out")
    t0 = time.time()
    while "restart 1)" not in (read(logf) if os.path.exists(logf) else ""):
        check(time.time() - t0 < 120, f"the job was not requeued: {c.job(jid)}")
        time.sleep(0.2)
    size = os.path.getsize(ck)
    wait_for_tiles(c, jid, ck, size + 20_000)  # the requeued run renders
    r = c.run(["scancel", "--signal=USR1", "--batch", jid])
    check(r.returncode == 0, f"scancel --signal: {r.stderr}")
    info = c.wait_gone(jid, 60)
    logtext = read(logf)
    check(info.get("Restarts") == "1", f"Restarts={info.get('Restarts')}:\n{logtext}")
    check("not requeued: restart 1 of MAX_REQUEUES=1" in logtext, f"no cap:\n{logtext}")
    check(info.get("ExitCode") == "3:0", f"exit {info.get('ExitCode')}:\n{logtext}")
    check("resubmit (it resumes): sbatch -J cap" in logtext, f"no resubmit command:\n{logtext}")
    check(os.path.getsize(ck) > size, "the checkpoint was not kept")
    log(f"MEASURE requeue_cap: stopped twice, requeued once, {time.time() - t0:.1f} s from the "
        "requeue to the end")


def case_scancel(c, work):
    """scancel of a running job: the ranks checkpoint on SIGTERM and stop together, the log
    holds no crash lines and ends with the script's own, and no process is left."""
    out = os.path.join(work, "out")
    jid = c.sbatch(SBATCH, work, ["-J", "cancel"], base_export(c, out, FASTRT_OPTS=SLOW))
    ck = wait_for_tiles(c, jid, os.path.join(out, "cancel-default-*.ckpt"), 60_000)
    check(len(procs_of_job(jid)) >= 2, "no processes of the job found")
    t0 = time.time()
    r = c.run(["scancel", jid])
    check(r.returncode == 0, f"scancel: {r.stderr}")
    info = c.wait_gone(jid, 60)
    t_gone = time.time() - t0
    left = procs_of_job(jid)
    for _ in range(50):
        if not left:
            break
        time.sleep(0.1)
        left = procs_of_job(jid)
    names = []
    for pid in left:
        try:
            names.append(f"{pid} {read(f'/proc/{pid}/cmdline').replace(chr(0), ' ')}")
        except OSError:
            pass
    check(not names, f"processes of cancelled job {jid} left: {names}")
    check(info.get("JobState") == "CANCELLED", f"state {info.get('JobState')}")
    check(os.path.getsize(ck) >= 60_000, "no checkpoint kept")
    # slurmstepd's "*** JOB n CANCELLED ***" lines are SLURM's record of the scancel itself.
    logtext = "\n".join(l for l in read(os.path.join(work, f"cancel-{jid}.out")).splitlines()
                        if "CANCELLED AT" not in l)
    check_clean_stop(logtext, "scancel")
    log(f"MEASURE scancel: job gone {t_gone:.2f} s after scancel, no process left")


def case_unanswered(c, work):
    """A worker that cannot answer the stop (SIGSTOP: a hung node): the master waits 5 s for
    it, then ends the job with MPI_Abort, the checkpoint kept. A worker killed outright
    (SIGKILL) ends the job too (srun --kill-on-bad-exit)."""
    out = os.path.join(work, "out")
    jid = c.sbatch(SBATCH, work, ["-J", "hung"], base_export(c, out, FASTRT_OPTS=SLOW))
    ck = wait_for_tiles(c, jid, os.path.join(out, "hung-default-*.ckpt"), 60_000)
    os.kill(rank_pid(jid, 1), signal.SIGSTOP)
    t0 = time.time()
    r = c.run(["scancel", "--signal=USR1", "--batch", jid])
    check(r.returncode == 0, f"scancel --signal: {r.stderr}")
    info = c.wait_gone(jid, 60)
    took = time.time() - t0
    logtext = read(os.path.join(work, f"hung-{jid}.out"))
    check("did not answer the stop within 5 s" in logtext, f"no fallback line:\n{logtext}")
    check(info.get("ExitCode") == "3:0", f"exit {info.get('ExitCode')}:\n{logtext}")
    check(5 <= took < 40, f"the job ended {took:.1f} s after the signal")
    check(os.path.getsize(ck) >= 60_000, "no checkpoint kept")
    jid2 = c.sbatch(SBATCH, work, ["-J", "dead"], base_export(c, out, FASTRT_OPTS=SLOW))
    wait_for_tiles(c, jid2, os.path.join(out, "dead-default-*.ckpt"), 60_000)
    t1 = time.time()
    os.kill(rank_pid(jid2, 1), signal.SIGKILL)
    info2 = c.wait_gone(jid2, 60)
    check(info2.get("ExitCode") != "0:0", f"a job with a killed worker exited 0")
    check(not procs_of_job(jid2), "processes of the job with a killed worker are left")
    log(f"MEASURE unanswered: a hung worker: job gone {took:.1f} s after the signal; a killed "
        f"worker: job gone {time.time() - t1:.1f} s after the kill")


def case_shared(c, work):
    """Two jobs of the same name and scene (a preview while a long render runs): the second
    is refused at once with advice that keeps the first's checkpoint; the same name with other
    settings, once the first is stopped, gets a checkpoint of its own, the first's untouched."""
    out = os.path.join(work, "out")
    jid = c.sbatch(SBATCH, work, ["-J", "film"], base_export(c, out, FASTRT_OPTS=SLOW))
    ck = wait_for_tiles(c, jid, os.path.join(out, "film-default-*.ckpt"), 60_000)
    # The first job holds the node's CPUs: the second runs as the script alone, as a job that
    # starts beside it on a larger cluster would.
    r = subprocess.run(["bash", SBATCH], capture_output=True, text=True, timeout=60,
                       env=dict(c.env, SLURM_JOB_NAME="film", SLURM_JOB_ID="999999",
                                **base_export(c, out, FASTRT_OPTS=SMALL)))
    log2 = r.stderr
    check(r.returncode == 2, f"second job: exit {r.returncode}:\n{log2}")
    check(f"another job ({jid})" in log2 and "another job name" in log2 and "delete" not in log2,
          f"no safe refusal:\n{log2}")
    check(c.alive(jid), "the first job did not survive the second")
    c.run(["scancel", jid])
    c.wait_gone(jid, 60)
    with open(ck, "rb") as f:
        kept = f.read()
    jid3 = c.sbatch(SBATCH, work, ["-J", "film", "--cpus-per-task=1", "--ntasks=1"],
                    base_export(c, out, FASTRT_OPTS=SMALL, KEEP_CHECKPOINT=1))
    info3 = c.wait_gone(jid3, 60)
    log3 = read(os.path.join(work, f"film-{jid3}.out"))
    check(info3.get("ExitCode") == "0:0", f"other settings: {info3.get('ExitCode')}:\n{log3}")
    cks = glob.glob(os.path.join(out, "film-default-*.ckpt"))
    check(len(cks) == 2, f"expected two checkpoints, one per setting: {cks}")
    with open(ck, "rb") as f:
        check(f.read() == kept, "the first job's checkpoint changed")
    log("MEASURE shared: a second job of one name refused; other settings, another checkpoint")


def case_array(c, work):
    """fastrt-frames.sbatch: every entry of a list (comments and blank lines skipped, the
    default scene, a scene file relative to the list) gives its own image, fastrt's bits,
    named by the list. A second list of the same name in another folder, into the same
    OUTPUT, is refused and leaves the first's frames as they were; --array=0 and an entry past
    the end are clear errors; SKIP_DONE skips a frame only for the same settings."""
    shutil.copy(os.path.join(ROOT, "scenes", "default.json"), os.path.join(work, "room.json"))
    entries = [("-", "--width 64 --height 48"),
               ("-", "--width 80 --height 60 --spp 4 --shadow-samples 4"),
               ("room.json", "--width 72 --height 54")]
    lst = os.path.join(work, "frames.txt")
    with open(lst, "w") as f:
        f.write("# scene  options\n\n")
        for scene, opts in entries:
            f.write(f"{scene} {opts}\n")
    out = os.path.join(work, "out")
    t0 = time.time()
    jid = c.sbatch(FRAMES, work, ["-J", "anim", f"--array=1-{len(entries)}", "--cpus-per-task=1"],
                   base_export(c, out, LIST=lst, EXR=1))
    refs = []
    for i, (scene, opts) in enumerate(entries, 1):
        s = "" if scene == "-" else os.path.join(work, scene) + " "
        refs.append(reference(c, work, s + opts, f"ref{i}"))
    deadline = time.time() + 120
    while c.alive(jid):
        check(time.time() < deadline, f"array job {jid} still running")
        time.sleep(0.1)
    took = time.time() - t0
    for i in range(1, len(entries) + 1):
        exr = os.path.join(out, f"frames-{i:04d}.exr")
        logf = os.path.join(work, f"anim-{jid}_{i}.out")
        text = read(logf) if os.path.exists(logf) else "(no log)"
        check(os.path.exists(exr), f"frame {i} missing:\n{text}")
        check(same_file(exr, refs[i - 1]), f"frame {i} differs from fastrt's")
        check(os.path.exists(os.path.join(out, f"frames-{i:04d}.png")), f"frame {i}: no png")
        check(not os.path.exists(os.path.join(out, f"frames-{i:04d}.ckpt")), "checkpoint kept")
    # Another list named frames.txt (another folder, other entries), same OUTPUT and default
    # job name: refused, the first list's frames unchanged.
    other = os.path.join(work, "other")
    os.makedirs(other)
    lst2 = os.path.join(other, "frames.txt")
    with open(lst2, "w") as f:
        f.write("- --width 32 --height 24\n")
    before = {n: read_bytes(os.path.join(out, n)) for n in os.listdir(out)}
    jid2 = c.sbatch(FRAMES, work, ["--array=1", "--cpus-per-task=1"],
                    base_export(c, out, LIST=lst2))
    info2 = c.wait_gone(jid2, 60)
    log2 = read(os.path.join(work, f"fastrt-frames-{jid2}_1.out"))
    check(info2.get("ExitCode") == "2:0", f"second list: exit {info2.get('ExitCode')}:\n{log2}")
    check("not overwritten" in log2 and lst in log2, f"no refusal naming the first list:\n{log2}")
    after = {n: read_bytes(os.path.join(out, n)) for n in os.listdir(out)}
    check(after == before, "the second list changed the first's outputs")
    # The same list again with SKIP_DONE=1: nothing to do; with other settings: refused.
    jid3 = c.sbatch(FRAMES, work, ["--array=1", "--cpus-per-task=1"],
                    base_export(c, out, LIST=lst, EXR=1, SKIP_DONE=1))
    info3 = c.wait_gone(jid3, 60)
    log3 = read(os.path.join(work, f"fastrt-frames-{jid3}_1.out"))
    check(info3.get("ExitCode") == "0:0" and "skipped (SKIP_DONE=1)" in log3, f"skip:\n{log3}")
    jid4 = c.sbatch(FRAMES, work, ["--array=1", "--cpus-per-task=1"],
                    base_export(c, out, LIST=lst, EXR=1, SKIP_DONE=1, FASTRT_OPTS="--spp 2"))
    info4 = c.wait_gone(jid4, 60)
    log4 = read(os.path.join(work, f"fastrt-frames-{jid4}_1.out"))
    check(info4.get("ExitCode") == "2:0" and "not overwritten" in log4, f"settings:\n{log4}")
    # An entry past the end, and task 0 (entries count from 1), are clear errors, exit 2.
    for task, words in [(9, "has no entry 9"), (0, "numbered from 1")]:
        j = c.sbatch(FRAMES, work, ["-J", "anim", f"--array={task}", "--cpus-per-task=1"],
                     base_export(c, out, LIST=lst))
        info = c.wait_gone(j, 60)
        text = read(os.path.join(work, f"anim-{j}_{task}.out"))
        check(info.get("ExitCode") == "2:0", f"entry {task}: exit {info.get('ExitCode')}")
        check(words in text and "sed" not in text, f"entry {task}: {text}")
    log(f"MEASURE array: {len(entries)} frames in {took:.2f} s from submission")


def case_array_resume(c, work):
    """A frame stopped by scancel: a clean log that ends with the exact resubmit command (the
    task, the list, the settings); that command, run as printed, resumes the frame to fastrt's
    bits and removes the preview and the checkpoint."""
    lst = os.path.join(work, "shots.txt")
    with open(lst, "w") as f:
        f.write(f"- {SLOW}\n")
    out = os.path.join(work, "out")
    jid = c.sbatch(FRAMES, work, ["--array=1", "--cpus-per-task=2"],
                   base_export(c, out, LIST=lst, EXR=1))
    ck = wait_for_tiles(c, jid, os.path.join(out, "shots-0001.ckpt"), 60_000)
    r = c.run(["scancel", jid])
    check(r.returncode == 0, f"scancel: {r.stderr}")
    ref = reference(c, work, SLOW, "ref")
    c.wait_gone(jid, 60)
    logs = glob.glob(os.path.join(work, "fastrt-frames-*_1.out"))
    check(len(logs) == 1, f"logs {logs}")
    logtext = "\n".join(l for l in read(logs[0]).splitlines() if "CANCELLED AT" not in l)
    check_clean_stop(logtext, "array scancel", script="fastrt-frames.sbatch")
    m = re.search(r"resubmit \(it resumes\): (sbatch .*)$", logtext, re.M)
    check(m, f"no resubmit command:\n{logtext}")
    cmd = shlex.split(m.group(1))
    check("--array=1" in cmd and any(f"LIST={lst}" in w for w in cmd), f"command {cmd}")
    check(os.path.getsize(ck) >= 60_000, "no checkpoint kept")
    r = c.run(cmd[:1] + ["--parsable"] + cmd[1:], cwd=work)
    check(r.returncode == 0, f"the printed command failed: {r.stderr}")
    info = c.wait_gone(r.stdout.strip().split(";")[0], 120)
    check(info.get("ExitCode") == "0:0", f"resubmitted frame: {info.get('ExitCode')}")
    with open(os.path.join(out, "shots-0001.stats.json")) as f:
        check(json.load(f)["tiles_resumed"] > 0, "the resubmitted frame did not resume")
    check(same_file(os.path.join(out, "shots-0001.exr"), ref), "the resumed frame differs")
    check(not os.path.exists(ck) and not os.path.exists(os.path.join(out, "shots-0001.preview.png")),
          "the checkpoint or the preview was left once the frame was done")


def movie_scenes(c, work, count, extra):
    """`count` copies of the default scene, each turned a little (a camera move), and a list."""
    with open(os.path.join(ROOT, "scenes", "default.json")) as f:
        scene = json.load(f)
    names = []
    for i in range(count):
        frame = json.loads(json.dumps(scene))
        frame["camera"]["position"][0] += 0.2 * i
        name = f"f{i + 1}.json"
        with open(os.path.join(work, name), "w") as f:
            json.dump(frame, f)
        names.append(name)
    lst = os.path.join(work, "shot.list")
    with open(lst, "w") as f:
        f.write("# a movie\n" + "".join(n + "\n" for n in names))
    return lst, names


def movie_references(c, work, names, extra):
    return [reference(c, work, os.path.join(work, n) + " " + extra, f"ref{i + 1}")
            for i, n in enumerate(names)]


def movie_supported(c):
    r = c.run([os.path.join(c.build, "fastrt-mpi"), "--help"])
    if "--frames" not in r.stdout + r.stderr:
        raise Skip("this build's fastrt-mpi takes no --frames (issue 21 item 1)")


def case_movie(c, work):
    """fastrt-movie.sbatch: a 3-frame movie in one job (2 ranks); every frame has fastrt's bits
    (EXR); the same job again skips every frame and renders nothing; other settings into the
    same OUTPUT and NAME are refused (exit 2) and change no byte."""
    movie_supported(c)
    extra = SMALL + " --spp 4 --shadow-samples 4"
    lst, names = movie_scenes(c, work, 3, extra)
    out = os.path.join(work, "out")
    t0 = time.time()
    jid = c.sbatch(MOVIE, work, ["--cpus-per-task=1"],
                   base_export(c, out, LIST=lst, EXR=1, FASTRT_OPTS=extra))
    refs = movie_references(c, work, names, extra)
    info = c.wait_gone(jid, 120)
    took = time.time() - t0
    logtext = read(os.path.join(work, f"fastrt-movie-{jid}.out"))
    check(info.get("ExitCode") == "0:0", f"exit {info.get('ExitCode')}:\n{logtext}")
    for i in range(1, 4):
        exr = os.path.join(out, f"shot-{i:05d}.exr")
        check(os.path.exists(exr) and os.path.exists(os.path.join(out, f"shot-{i:05d}.png")),
              f"frame {i} missing:\n{logtext}")
        check(same_file(exr, refs[i - 1]), f"frame {i} differs from fastrt's")
        check(not os.path.exists(os.path.join(out, f"shot-{i:05d}.ckpt")), "checkpoint kept")
    with open(os.path.join(out, "shot.stats.json")) as f:
        stats = json.load(f)
    check(len(stats["frames"]) == 3, f"stats frames: {len(stats['frames'])}")
    def frames_bytes():  # the frames and the record of what made them
        return {n: read_bytes(os.path.join(out, n)) for n in os.listdir(out)
                if n.endswith((".png", ".exr", ".ckpt", ".settings"))}
    before = frames_bytes()
    jid2 = c.sbatch(MOVIE, work, ["--cpus-per-task=1"],
                    base_export(c, out, LIST=lst, EXR=1, FASTRT_OPTS=extra))
    info2 = c.wait_gone(jid2, 120)
    check(info2.get("ExitCode") == "0:0", f"again: exit {info2.get('ExitCode')}")
    with open(os.path.join(out, "shot.stats.json")) as f:
        again = json.load(f)
    check(all(fr.get("skipped") for fr in again["frames"]), "a finished frame was rendered again")
    jid3 = c.sbatch(MOVIE, work, ["--cpus-per-task=1"],
                    base_export(c, out, LIST=lst, EXR=1, FASTRT_OPTS=extra + " --spp 2"))
    info3 = c.wait_gone(jid3, 60)
    log3 = read(os.path.join(work, f"fastrt-movie-{jid3}.out"))
    check(info3.get("ExitCode") == "2:0" and "other frames or settings" in log3,
          f"other settings: exit {info3.get('ExitCode')}:\n{log3}")
    check(frames_bytes() == before, "a refused or skipping job changed the frames")
    log(f"MEASURE movie: 3 frames in {took:.2f} s from submission")


def case_movie_requeue(c, work):
    """The time-limit warning (scancel --signal=USR1 --batch) in frame 2 of a 3-frame movie
    with REQUEUE_ON_TIMEOUT=1: the ranks checkpoint and stop, the job requeues itself, and the
    requeued run skips frame 1, resumes frame 2 from its checkpoint and renders frame 3; every
    frame has fastrt's bits."""
    movie_supported(c)
    # Frames of a second or two each, so that frame 2 can be stopped midway.
    slow = "--width 320 --height 240 --sampling naive --spp 8 --shadow-samples 8 --tile-rows 4 -q"
    lst, names = movie_scenes(c, work, 3, slow)
    out = os.path.join(work, "out")
    jid = c.sbatch(MOVIE, work, ["-J", "mrq", "--cpus-per-task=2"],
                   base_export(c, out, LIST=lst, EXR=1, FASTRT_OPTS=slow,
                               REQUEUE_ON_TIMEOUT=1))
    ck = wait_for_tiles(c, jid, os.path.join(out, "shot-00002.ckpt"), 60_000, timeout=120)
    check(os.path.exists(os.path.join(out, "shot-00001.png")), "frame 1 not written first")
    r = c.run(["scancel", "--signal=USR1", "--batch", jid])
    check(r.returncode == 0, f"scancel --signal: {r.stderr}")
    refs = movie_references(c, work, names, slow)
    info = c.wait_gone(jid, 180)
    logtext = read(os.path.join(work, f"mrq-{jid}.out"))
    check(info.get("JobState") == "COMPLETED", f"{info.get('JobState')}:\n{logtext}")
    check(info.get("Restarts") == "1", f"Restarts={info.get('Restarts')}:\n{logtext}")
    check("requeuing (restart 1 of at most 5)" in logtext, f"no requeue in:\n{logtext}")
    for i in range(1, 4):
        check(same_file(os.path.join(out, f"shot-{i:05d}.exr"), refs[i - 1]),
              f"frame {i} differs from fastrt's after the requeue")
    with open(os.path.join(out, "shot.stats.json")) as f:
        frames = json.load(f)["frames"]
    check(frames[0].get("skipped") and not frames[1].get("skipped")
          and frames[1].get("tiles_resumed", 0) > 0,
          f"the requeued run did not skip frame 1 and resume frame 2: {frames[:2]}")
    check(not os.path.exists(ck), "frame 2's checkpoint was left")
    log(f"MEASURE movie_requeue: resumed {frames[1]['tiles_resumed']} of {frames[1]['tiles']} "
        "tiles of frame 2")


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def case_messages(c, work):
    """The scripts' refusals that need no cluster, run as plain scripts: mpirun as root
    without Open MPI's two variables, a list task outside an array, a missing fastrt-mpi, a
    movie without frames, with both LIST and SCENES, with a glob that matches nothing."""
    out = os.path.join(work, "out")
    lst = os.path.join(work, "l.txt")
    with open(lst, "w") as f:
        f.write("-\n")
    env = {k: v for k, v in c.env.items() if not k.startswith("OMPI_ALLOW")}
    runs = [
        (SBATCH, dict(base_export(c, out, LAUNCHER="mpirun")), "mpirun refuses to run as root"
         if os.getuid() == 0 else None),
        (FRAMES, dict(base_export(c, out, LIST=lst)), "not an array task"),
        (FRAMES, dict(base_export(c, out, LIST=lst), SLURM_ARRAY_TASK_ID="0"), "numbered from 1"),
        (SBATCH, dict(base_export(c, out), FASTRT_BIN=work), "set FASTRT_BIN="),
        (MOVIE, dict(base_export(c, out)), "set LIST=/path/frames.list or SCENES="),
        (MOVIE, dict(base_export(c, out, LIST=lst, SCENES="*.dat")), "set LIST or SCENES, not both"),
        (MOVIE, dict(base_export(c, out, SCENES=os.path.join(work, "none-*.dat"))),
         "matches no file"),
        (MOVIE, dict(base_export(c, out, LIST=lst, KEEP_GOING="yes")), "KEEP_GOING must be 0 or 1"),
    ]
    for script, more, words in runs:
        if words is None:
            continue
        r = subprocess.run(["bash", script], env=dict(env, **more), capture_output=True,
                           text=True, timeout=60)
        check(r.returncode == 2 and words in r.stderr and len(r.stderr.splitlines()) == 1,
              f"{os.path.basename(script)} {more}: exit {r.returncode}, {r.stderr!r}")


CASES = {n[5:]: f for n, f in globals().items() if n.startswith("case_")}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("case", choices=sorted(CASES))
    a = ap.parse_args()
    c = Cluster(os.path.abspath(a.build))
    work = os.path.join(c.build, "slurm-tests", a.case)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    require = os.environ.get("FASTRT_REQUIRE_SLURM") == "1"
    try:
        if a.case not in ("start", "stop", "messages"):
            c.require_up()
        CASES[a.case](c, work)
    except Skip as e:
        print(f"SKIP: {e}", flush=True)
        return 1 if require else SKIP
    except Fail as e:
        print(f"FAIL: {e}", flush=True)
        return 1
    print("ok", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
