#!/usr/bin/env python3
"""Renders Tachyon's own example scenes with tachyon-nox and with fastrt, reports the PSNR (sRGB)
of fastrt's image against Tachyon's, and lays the pairs side by side in one PNG (Tachyon left,
fastrt right).

    scripts/tachyon_compare.py [--scenes all|balls,teapot,...] [--mode own|converged|both]
                               [--size N] [--floors FILE] [--table FILE] [--montage FILE]

Two ways of rendering each scene, both at NxN (--size, default 256; 0: the file's RESOLUTION):
  own        the file's own settings and no flags: `tachyon-nox X.dat` against `fastrt X.dat`,
             what a Tachyon user sees on switching;
  converged  both nearly converged (`tachyon-nox -aasamples S-1` against `fastrt --sampling
             naive --spp S`, S = --converged-spp), so the PSNR measures the shading rather than
             where each program happens to put its few samples.
"all" is every scene file of the examples folder (`.dat` and `.ac`) that tachyon-nox renders
(texture.dat, which it refuses with a syntax error, is left out). --floors names a file of
lines `scene own=DB converged=DB`; the exit code is 1 when a scene falls below its floor or
fails to render (the ctest `tachyon.compare_with_tachyon_nox` uses this). --table writes the
results as a Markdown table (the one in docs/tachyon.md).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

from tachyon_threaded import threaded_tachyon_env

SCENE_DIR = "/usr/share/doc/tachyon/examples/scenes"
# Example files tachyon-nox itself refuses (a syntax error), so there is nothing to compare.
REFUSED_BY_TACHYON = {"texture.dat"}


def example_scenes():
    return sorted(f for f in os.listdir(SCENE_DIR)
                  if f.lower().endswith((".dat", ".ac")) and f not in REFUSED_BY_TACHYON)


def scene_file(name):
    if name.lower().endswith((".dat", ".ac")):
        return name
    return name + (".ac" if os.path.exists(os.path.join(SCENE_DIR, name + ".ac")) else ".dat")


def read_floors(path):
    floors = {}
    if not path:
        return floors
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            if line:
                floors[line[0]] = dict(item.split("=") for item in line[1:])
    return floors


def render_pair(o, env, fastrt, scene, mode):
    """Renders `scene` both ways for `mode`; returns (psnr, tachyon s, fastrt s, pngs)."""
    stem = os.path.splitext(scene)[0]
    out = os.path.abspath(o.out)
    t_png = os.path.join(out, f"{stem}-{mode}-tachyon.png")
    f_png = os.path.join(out, f"{stem}-{mode}-fastrt.png")
    stats = os.path.join(out, f"{stem}-{mode}-fastrt.json")
    t_args = ["-res", str(o.size), str(o.size)] if o.size else []
    f_args = ["--width", str(o.size), "--height", str(o.size)] if o.size else []
    if mode == "converged":
        t_args += ["-aasamples", str(o.converged_spp - 1)]
        f_args += ["--sampling", "naive", "--spp", str(o.converged_spp)]
    # Tachyon opens the files a scene names relative to the current folder: run both from the
    # examples folder.
    start = time.perf_counter()
    subprocess.run(["tachyon-nox", scene, "-numthreads", str(o.threads), "-format", "PNG",
                    "-o", t_png] + t_args, check=True, env=env, cwd=SCENE_DIR,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    t_seconds = time.perf_counter() - start
    start = time.perf_counter()
    subprocess.run([fastrt, scene, "-q", "--threads", str(o.threads), "--reference", t_png,
                    "--stats", stats, "-o", f_png] + f_args + o.fastrt_args.split(),
                   check=True, cwd=SCENE_DIR)
    f_seconds = time.perf_counter() - start
    with open(stats) as f:
        error = json.load(f)["error"]
    psnr = error["psnr_db"] if error["psnr_db"] is not None else float("inf")
    return psnr, t_seconds, f_seconds, [t_png, f_png]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenes", default="all")
    ap.add_argument("--mode", choices=["own", "converged", "both"], default="both")
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--converged-spp", type=int, default=64)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--build", default=os.environ.get("FASTRT_BUILD_DIR", "build"))
    ap.add_argument("--out", default="build/tachyon_compare")
    ap.add_argument("--floors", default="")
    ap.add_argument("--table", default="")
    ap.add_argument("--montage", default="", help="the own-settings pairs, Tachyon left")
    ap.add_argument("--fastrt-args", default="", help="extra fastrt arguments, space-separated")
    o = ap.parse_args()

    if shutil.which("tachyon-nox") is None or not os.path.isdir(SCENE_DIR):
        print("tachyon_compare: tachyon-nox or tachyon-doc not installed: SKIP")
        return 77
    os.makedirs(o.out, exist_ok=True)
    fastrt = os.path.abspath(os.path.join(o.build, "fastrt"))
    env = threaded_tachyon_env(os.path.abspath(o.out)) or dict(os.environ)
    floors = read_floors(o.floors)
    scenes = example_scenes() if o.scenes == "all" else [scene_file(s) for s in
                                                         o.scenes.split(",")]
    modes = ["own", "converged"] if o.mode == "both" else [o.mode]

    failures, pairs, rows = [], [], []
    print(f"{'scene':<18}" + "".join(f"{m + ' dB':>14}" for m in modes) + "   tachyon s  fastrt s")
    for scene in scenes:
        name = os.path.splitext(scene)[0]
        row = {"scene": scene}
        for mode in modes:
            try:
                psnr, t_s, f_s, pngs = render_pair(o, env, fastrt, scene, mode)
            except subprocess.CalledProcessError as e:
                failures.append(f"{scene} ({mode}): {os.path.basename(e.cmd[0])} exited "
                                f"{e.returncode}")
                row[mode] = None
                continue
            row[mode] = psnr
            row[mode + "_seconds"] = (t_s, f_s)
            if mode == "own":
                pairs += pngs
            floor = floors.get(name, {}).get(mode)
            if floor is not None and psnr < float(floor):
                failures.append(f"{scene} ({mode}): PSNR {psnr:.2f} dB below {floor} dB")
        rows.append(row)
        cells = "".join(f"{row[m]:14.2f}" if row.get(m) is not None else f"{'-':>14}"
                        for m in modes)
        t_s, f_s = row.get(modes[0] + "_seconds", (0.0, 0.0))
        print(f"{scene:<18}{cells}   {t_s:9.2f} {f_s:9.2f}", flush=True)

    if o.table:
        with open(o.table, "w") as f:
            f.write("| scene | " + " | ".join(f"{m} PSNR dB" for m in modes) + " |\n")
            f.write("|---|" + "---:|" * len(modes) + "\n")
            for row in rows:
                f.write(f"| {row['scene']} | " + " | ".join(
                    f"{row[m]:.2f}" if row.get(m) is not None else "-" for m in modes) + " |\n")
        print(f"table: {o.table}")
    if o.montage and pairs:
        subprocess.run([os.path.join(o.build, "fastrt_montage"), "-o", o.montage, "--columns",
                        "6", "--cell-height", "128", "--gap", "2"] + pairs, check=True)
        print(f"montage: {o.montage} (pairs: Tachyon left, fastrt right)")
    for f in failures:
        print(f"tachyon_compare: FAIL {f}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
