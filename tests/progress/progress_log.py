#!/usr/bin/env python3
"""Progress off a terminal (master/progress_bar.h): with stderr to a file, fastrt (and fastrt-mpi's
rank 0, where it is built) prints plain progress lines at the pace FASTRT_PROGRESS_SECONDS sets,
each of the documented form, with tiles and percent rising to a last line at 100%; -q prints
none; a bad interval is refused with one line, exit 2.

Usage: progress_log.py --build BUILD_DIR
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

LINE = re.compile(
    r"^(?P<program>fastrt(?:-mpi)?): (?P<percent>\d+\.\d)% done, (?P<tiles>\d+)/(?P<total>\d+) "
    r"tiles, (?P<mrays>\d+\.\d\d) Mrays/s, (?P<elapsed>\d+\.\d) s elapsed, "
    r"(?P<left>\d+\.\d) s left$")

# A scene of 128 rows in 4-row tiles: 32 tiles, each 3.1% of the frame, so that with the
# interval at 0 every tile but the last prints a line and the finish prints the last.
SCENE = ('{"image": {"width": 96, "height": 128}, "objects": ['
         '{"type": "sphere", "center": [0, 0, 0], "radius": 1}]}')


def run(cmd, env_extra, cwd):
    env = dict(os.environ)
    env.update(env_extra)
    with open(os.path.join(cwd, "stderr"), "w") as err:
        code = subprocess.call(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=err,
                               timeout=120)
    with open(os.path.join(cwd, "stderr")) as f:
        return code, f.read()


def check_lines(text, program, failures):
    lines = [line for line in text.splitlines() if LINE.match(line)]
    others = [line for line in text.splitlines() if "% done" in line and not LINE.match(line)]
    if others:
        failures.append(f"{program}: malformed progress lines: {others[:3]}")
    if len(lines) < 10:
        failures.append(f"{program}: {len(lines)} progress lines, expected one per tile:\n{text}")
        return
    previous = None
    for line in lines:
        m = LINE.match(line)
        if m["program"] != program:
            failures.append(f"{program}: line names {m['program']}: {line}")
        if m["total"] != "32":
            failures.append(f"{program}: total tiles {m['total']}, expected 32: {line}")
        value = (float(m["percent"]), int(m["tiles"]), float(m["elapsed"]))
        if previous and not (value[0] > previous[0] and value[1] > previous[1] and
                             value[2] >= previous[2]):
            failures.append(f"{program}: not increasing: {line} after {previous}")
        previous = value
    last = LINE.match(lines[-1])
    if last["percent"] != "100.0" or last["tiles"] != "32" or last["left"] != "0.0":
        failures.append(f"{program}: last line is not the finished frame: {lines[-1]}")
    print(f"{program}: {len(lines)} lines, first: {lines[0]}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", required=True)
    args = parser.parse_args()
    build = os.path.abspath(args.build)
    fastrt = os.path.join(build, "fastrt")
    failures = []
    folder = tempfile.mkdtemp(prefix="fastrt_progress_")
    try:
        with open(os.path.join(folder, "s.json"), "w") as f:
            f.write(SCENE)
        base = [fastrt, "s.json", "--tile-rows", "4", "--threads", "2", "-o", "o.png"]
        code, text = run(base, {"FASTRT_PROGRESS_SECONDS": "0"}, folder)
        if code != 0:
            failures.append(f"fastrt exited {code}: {text}")
        check_lines(text, "fastrt", failures)
        if "\r" in text or "[###" in text:
            failures.append("the terminal bar was drawn into a file")

        # The default pace (10 s) prints nothing for a render this short.
        code, text = run(base, {}, folder)
        if code != 0 or "% done" in text:
            failures.append(f"default pace printed lines for a short render: {text}")

        code, text = run(base + ["-q"], {"FASTRT_PROGRESS_SECONDS": "0"}, folder)
        if code != 0 or text != "":
            failures.append(f"-q printed: {text!r}")

        code, text = run(base, {"FASTRT_PROGRESS_SECONDS": "soon"}, folder)
        expected = 'fastrt: FASTRT_PROGRESS_SECONDS: expected a decimal number, got "soon"\n'
        if code != 2 or text != expected:
            failures.append(f"bad interval: exit {code}, stderr {text!r}, expected {expected!r}")

        mpi = os.path.join(build, "fastrt-mpi")
        mpirun = shutil.which("mpirun")
        if os.path.exists(mpi) and mpirun:
            env = {"FASTRT_PROGRESS_SECONDS": "0", "OMPI_ALLOW_RUN_AS_ROOT": "1",
                   "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1", "OMPI_MCA_rmaps_base_oversubscribe": "1"}
            cmd = [mpirun, "-n", "2", "-x", "FASTRT_PROGRESS_SECONDS", mpi, "s.json",
                   "--tile-rows", "4", "--threads", "1", "-o", "m.png"]
            code, text = run(cmd, env, folder)
            if code != 0:
                failures.append(f"fastrt-mpi exited {code}: {text}")
            else:
                check_lines(text, "fastrt-mpi", failures)
        else:
            print("fastrt-mpi or mpirun missing: only fastrt checked")
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
