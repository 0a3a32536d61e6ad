#!/usr/bin/env python3
"""Renders the feature scenes of tests/scenes/tachyon_features/ with tachyon-nox and with
fastrt, and checks fastrt's PSNR (sRGB) against Tachyon's image.

    scripts/tachyon_features.py [--build DIR] [--only NAME,...] [--out DIR] [--montage FILE]

Each scene NAME.dat starts with a line

    # compare: min_psnr=DB spp=N [fastrt="extra args"] [json_min_psnr=DB]

tachyon-nox renders it with -aasamples N-1 and fastrt with --sampling naive --spp N
--hard-shadows plus the extra arguments, at the file's own resolution. A sibling NAME.json is a
fastrt-JSON scene meant to show the same picture: it is rendered the same way and compared
with the same Tachyon image against json_min_psnr. The exit code is 1 when any image falls
below its floor, 77 when tachyon-nox is not installed (ctest shows it skipped).
"""
import argparse
import json
import os
import shlex
import shutil
import subprocess
import sys

from tachyon_threaded import threaded_tachyon_env

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE_DIR = os.path.join(HERE, "..", "tests", "scenes", "tachyon_features")


def read_header(path):
    """The `# compare:` line's items as a dict; a scene without one is an error."""
    with open(path, encoding="utf-8", errors="replace") as f:
        first = f.readline().strip()
    prefix = "# compare:"
    if not first.startswith(prefix):
        raise SystemExit(f"{path}:1: expected a '{prefix} min_psnr=DB spp=N' line")
    items = dict(item.split("=", 1) for item in shlex.split(first[len(prefix):]))
    for key in ("min_psnr", "spp"):
        if key not in items:
            raise SystemExit(f"{path}:1: the compare line needs {key}=")
    return items


def fastrt_psnr(fastrt, scene, reference, spp, extra, out_png, stats):
    subprocess.run([fastrt, scene, "-q", "--hard-shadows", "--threads", "2", "--sampling",
                    "naive", "--spp", str(spp), "--reference", reference, "--stats", stats,
                    "-o", out_png] + extra, check=True)
    with open(stats) as f:
        psnr = json.load(f)["error"]["psnr_db"]
    return float("inf") if psnr is None else psnr


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.environ.get("FASTRT_BUILD_DIR", "build"))
    ap.add_argument("--out", default="build/tachyon_features")
    ap.add_argument("--only", default="", help="comma-separated scene names")
    ap.add_argument("--montage", default="", help="PNG of every pair, Tachyon left")
    o = ap.parse_args()

    if shutil.which("tachyon-nox") is None:
        print("tachyon_features: tachyon-nox not installed: SKIP")
        return 77
    os.makedirs(o.out, exist_ok=True)
    fastrt = os.path.join(o.build, "fastrt")
    env = threaded_tachyon_env(o.out) or dict(os.environ)
    names = sorted(f[:-4] for f in os.listdir(SCENE_DIR) if f.endswith(".dat"))
    if o.only:
        wanted = o.only.split(",")
        missing = [n for n in wanted if n not in names]
        if missing:
            raise SystemExit(f"tachyon_features: no scene {', '.join(missing)} in {SCENE_DIR}")
        names = wanted

    failures = []
    pairs = []
    print(f"{'scene':<28} {'format':<6} {'PSNR dB':>8} {'floor':>6}")
    for name in names:
        dat = os.path.join(SCENE_DIR, name + ".dat")
        header = read_header(dat)
        spp = int(header["spp"])
        extra = shlex.split(header.get("fastrt", ""))
        t_png = os.path.abspath(os.path.join(o.out, f"{name}-tachyon.png"))
        # tachyon-nox opens image files relative to the current folder; fastrt relative to the
        # scene file: run it from the scene's folder so both find them.
        subprocess.run(["tachyon-nox", dat, "-numthreads", "2", "-aasamples", str(spp - 1),
                        "-format", "PNG", "-o", t_png], check=True, env=env,
                       stdout=subprocess.DEVNULL, cwd=SCENE_DIR)
        runs = [("dat", dat, float(header["min_psnr"]))]
        js = os.path.join(SCENE_DIR, name + ".json")
        if os.path.exists(js):
            if "json_min_psnr" not in header:
                raise SystemExit(f"{dat}:1: {name}.json exists: the compare line needs "
                                 "json_min_psnr=")
            runs.append(("json", js, float(header["json_min_psnr"])))
        for fmt, scene, floor in runs:
            f_png = os.path.join(o.out, f"{name}-fastrt-{fmt}.png")
            stats = os.path.join(o.out, f"{name}-fastrt-{fmt}.json")
            psnr = fastrt_psnr(fastrt, scene, t_png, spp, extra, f_png, stats)
            ok = psnr >= floor
            print(f"{name:<28} {fmt:<6} {psnr:8.2f} {floor:6.1f}{'' if ok else '  FAIL'}")
            if not ok:
                failures.append(f"{name} ({fmt}): PSNR {psnr:.2f} dB below {floor} dB")
            pairs += [t_png, f_png]

    if o.montage and pairs:
        subprocess.run([os.path.join(o.build, "fastrt_montage"), "-o", o.montage, "--columns",
                        "4", "--cell-height", "200"] + pairs, check=True)
        print(f"montage: {o.montage} (pairs: Tachyon left, fastrt right)")
    for f in failures:
        print(f"tachyon_features: FAIL {f}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
