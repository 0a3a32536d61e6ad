#!/usr/bin/env python3
"""The SLURM job scripts (scripts/slurm/) against a real single-node SLURM.

Run by ctest, one case per test:  slurm_jobs.py --build DIR CASE
  start / stop   bring the local cluster (scripts/slurm/local-cluster.sh) up and down: the
                 ctest fixture around every other case
  bits           fastrt.sbatch (srun, and the mpirun variant): fastrt's bits
  timelimit      a real time limit: SIGUSR1 from SLURM, checkpoint, exit 3; resubmit: same bits
  requeue        the time-limit warning (scancel --signal=USR1 --batch) with
                 REQUEUE_ON_TIMEOUT=1: the job requeues itself and finishes with the same bits
  scancel        scancel of a running job leaves no process behind
  array          fastrt-frames.sbatch renders every entry of a list
Exit code 77 (a ctest skip) when SLURM or munge is not installed or the daemons cannot start,
unless FASTRT_REQUIRE_SLURM=1 (then it is a failure).
"""
import argparse
import json
import os
import re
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


def wait_for_tiles(c, jid, ck, min_bytes, timeout=90):
    t0 = time.time()
    while time.time() - t0 < timeout:
        if os.path.exists(ck) and os.path.getsize(ck) >= min_bytes:
            return
        check(c.alive(jid), f"job {jid} ended before it could be interrupted: {c.job(jid)}")
        time.sleep(0.05)
    raise Fail(f"checkpoint {ck} did not grow")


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
        png = os.path.join(out, f"fastrt-{jid}.png")
        check(os.path.exists(png), f"{launcher}: no {png}")
        with open(os.path.join(out, f"fastrt-{jid}.stats.json")) as f:
            stats = json.load(f)
        ranks = 2 if launcher == "srun" else 3
        check(stats["ranks"] == ranks and len(stats["workers"]) == ranks - 1,
              f"{launcher}: {stats['ranks']} ranks")
        threads = 2 if launcher == "srun" else 1
        check(all(w["threads"] == threads for w in stats["workers"]),
              f"{launcher}: threads per rank {[w['threads'] for w in stats['workers']]}, "
              f"expected {threads} (from --cpus-per-task)")
        check(not os.path.exists(os.path.join(out, "fastrt-default.ckpt")),
              "the checkpoint was kept after the image was written")
        m = re.search(r"done in ([\d.]+) s", logtext)
        log(f"MEASURE bits {launcher}: submit to gone {t_end - t0:.2f} s, running to gone "
            f"{t_end - t_start:.2f} s, launcher step {m.group(1) if m else '?'} s, fastrt-mpi "
            f"render {stats['render_seconds']:.3f} s; fastrt (whole program) "
            f"{sorted(t_fastrt)[1]:.2f} s median of 3")


def case_timelimit(c, work):
    """A job whose time limit is shorter than its render. SLURM checks limits every 30 s
    and sends the warning once limit - N - 30 s have passed (up to 30 s early, never late):
    with --time=1 --signal=B:USR1@20, at the first check 10 s or more into the job, 10 to
    40 s in (20 to 50 s before the limit). So
    that the render outlasts that on any machine without costing CPU, the test freezes the
    worker rank (SIGSTOP) once a few tiles are in: the render then cannot finish before the
    limit, like a long one. The master gets the signal, flushes, exits 3; the resubmitted job
    (same name and scene) resumes and ends with the bits of an uninterrupted render."""
    out = os.path.join(work, "out")
    ck = os.path.join(out, "limit-default.ckpt")
    exr1 = os.path.join(work, "first.exr")
    jid = c.sbatch(SBATCH, work, ["-J", "limit", "--time=1", "--signal=B:USR1@20"],
                   base_export(c, out, FASTRT_OPTS=f"{SLOW} --exr {exr1}"))
    wait_for_tiles(c, jid, ck, 60_000)
    worker = rank_pid(jid, 1)
    os.kill(worker, signal.SIGSTOP)
    ref = reference(c, work, SLOW, "ref")  # meanwhile: the CPUs are free
    info = c.wait_gone(jid, 90)
    logtext = read(os.path.join(work, f"limit-{jid}.out"))
    check("got SIGUSR1" in logtext, f"no time-limit signal reached the script:\n{logtext}")
    check(info.get("ExitCode") == "3:0", f"exit code {info.get('ExitCode')}, expected 3:\n{logtext}")
    check(info.get("JobState") != "TIMEOUT", "the job ran into its limit instead of stopping")
    check(os.path.getsize(ck) >= 60_000, "the checkpoint has no tiles")
    check(not os.path.exists(exr1), "an interrupted job wrote the final image")
    sig, end = log_times(logtext)
    start = info.get("StartTime", "")
    log(f"MEASURE timelimit: job {jid} started {start}, time limit 60 s, --signal=B:USR1@20: "
        f"signal {logtext.split('got SIGUSR1 at ')[1].split(';')[0]}, ranks ended "
        f"{(end - sig) if sig and end else float('nan'):.3f} s after the signal")
    exr2 = os.path.join(work, "final.exr")
    jid2 = c.sbatch(SBATCH, work, ["-J", "limit"],
                    base_export(c, out, FASTRT_OPTS=f"{SLOW} --exr {exr2}"))
    info2 = c.wait_gone(jid2, 120)
    logtext2 = read(os.path.join(work, f"limit-{jid2}.out"))
    check(info2.get("ExitCode") == "0:0", f"resubmitted job: {info2.get('ExitCode')}:\n{logtext2}")
    with open(os.path.join(out, f"limit-{jid2}.stats.json")) as f:
        stats = json.load(f)
    check(stats["tiles_resumed"] > 0, "the resubmitted job did not resume")
    check(same_file(exr2, ref), "the resumed image differs from an uninterrupted render")
    log(f"MEASURE timelimit: resumed {stats['tiles_resumed']} of {stats['tiles']} tiles")


def case_requeue(c, work):
    """The time-limit warning as SLURM sends it with --signal=B:USR1 (scancel --signal=USR1
    --batch), REQUEUE_ON_TIMEOUT=1: checkpoint, exit 3, scontrol requeue; the requeued job
    (same id) resumes and ends with the bits of an uninterrupted render."""
    out = os.path.join(work, "out")
    ck = os.path.join(out, "rq-default.ckpt")
    exr = os.path.join(work, "rq.exr")
    jid = c.sbatch(SBATCH, work, ["-J", "rq"], base_export(
        c, out, REQUEUE_ON_TIMEOUT=1, FASTRT_OPTS=f"{SLOW} --exr {exr}"))
    wait_for_tiles(c, jid, ck, 60_000)
    t_sig = time.time()
    r = c.run(["scancel", "--signal=USR1", "--batch", jid])
    check(r.returncode == 0, f"scancel --signal: {r.stderr}")
    ref = reference(c, work, SLOW, "ref")
    info = c.wait_gone(jid, 120)
    logtext = read(os.path.join(work, f"rq-{jid}.out"))
    check(info.get("JobState") == "COMPLETED", f"{info.get('JobState')}:\n{logtext}")
    check(info.get("Restarts") == "1", f"Restarts={info.get('Restarts')}, expected 1:\n{logtext}")
    check("requeueing job" in logtext and "restart 1" in logtext, f"no requeue in:\n{logtext}")
    check(same_file(exr, ref), "the requeued job's image differs from an uninterrupted render")
    with open(os.path.join(out, f"rq-{jid}.stats.json")) as f:
        stats = json.load(f)
    check(stats["tiles_resumed"] > 0, "the requeued job did not resume")
    sig, end = log_times(logtext)
    log(f"MEASURE requeue: signal to ranks ended {end - sig:.3f} s; signal to requeued job "
        f"done {time.time() - t_sig:.1f} s; resumed {stats['tiles_resumed']} of "
        f"{stats['tiles']} tiles")


def case_scancel(c, work):
    """scancel of a running job: the ranks checkpoint on SIGTERM, and no process is left."""
    out = os.path.join(work, "out")
    ck = os.path.join(out, "cancel-default.ckpt")
    jid = c.sbatch(SBATCH, work, ["-J", "cancel"], base_export(c, out, FASTRT_OPTS=SLOW))
    wait_for_tiles(c, jid, ck, 60_000)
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
    log(f"MEASURE scancel: job gone {t_gone:.2f} s after scancel, no process left")


def case_array(c, work):
    """fastrt-frames.sbatch: every entry of a list (comments and blank lines skipped, the
    default scene, a scene file relative to the list) gives its own image, fastrt's bits."""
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
        exr = os.path.join(out, f"anim-{i:04d}.exr")
        logf = os.path.join(work, f"anim-{jid}_{i}.out")
        text = read(logf) if os.path.exists(logf) else "(no log)"
        check(os.path.exists(exr), f"frame {i} missing:\n{text}")
        check(same_file(exr, refs[i - 1]), f"frame {i} differs from fastrt's")
        check(os.path.exists(os.path.join(out, f"anim-{i:04d}.png")), f"frame {i}: no png")
        check(not os.path.exists(os.path.join(out, f"anim-{i:04d}.ckpt")), "checkpoint kept")
    # An entry past the end of the list is a clear error, exit 2.
    jid2 = c.sbatch(FRAMES, work, ["-J", "anim", "--array=9", "--cpus-per-task=1"],
                    base_export(c, out, LIST=lst))
    info = c.wait_gone(jid2, 60)
    check(info.get("ExitCode") == "2:0", f"entry 9: exit {info.get('ExitCode')}")
    check("has no entry 9" in read(os.path.join(work, f"anim-{jid2}_9.out")), "no message")
    log(f"MEASURE array: {len(entries)} frames in {took:.2f} s from submission")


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
        if a.case not in ("start", "stop"):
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
