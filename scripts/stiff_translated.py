#!/usr/bin/env python3
"""The stiff scenes moved far from the origin: fastrt and tachyon-nox, each against its own
untranslated image and against each other (docs/robustness.md, "Far from the origin").

    scripts/stiff_translated.py [--build DIR] [--out DIR] [--only NAME,...]
                                [--offsets 0,1e5,1e6,1e7] [--min-psnr DB] [--check-up-to 1e6]

Each scene is a Tachyon file written by this script, once as it is and once translated by each
offset: every position (camera, light, sphere and plane centres, triangle vertices) gains
(offset - 1.1, offset + 0.01, offset - 0.3), so that the coordinates are not exact in float at
that size (99998.9 100000.01 99999.7 at 1e5), as positions from a real file far from the
origin are not. Both programs render each file at its own resolution with its own settings
(one sample a pixel, hard shadows); PSNR is in sRGB (fastrt_compare). Prints a Markdown table.

The exit code is 1 when fastrt's translated image falls below --min-psnr (default 46 dB)
against its untranslated image at an offset up to --check-up-to, 77 when tachyon-nox is not
installed (then only fastrt's columns are measured and checked, and the exit is 0 or 1).
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from tachyon_threaded import threaded_tachyon_env  # noqa: E402

WHITE = (0.8, 0.8, 0.8)
RED = (0.8, 0.2, 0.2)
GREY = (0.6, 0.6, 0.6)


def sphere(c, r, col=WHITE):
    return ("SPHERE", c, r, col)


def tri(a, b, c, col=WHITE):
    return ("TRI", a, b, c, col)


def grid_floor(n, size, y, col):
    """A floor of 2 n^2 triangles sharing edges and vertices."""
    step = 2.0 * size / n
    out = []
    for i in range(n):
        for j in range(n):
            x0, z0 = -size + i * step, -size + j * step
            a, b = (x0, y, z0), (x0 + step, y, z0)
            c, d = (x0 + step, y, z0 + step), (x0, y, z0 + step)
            out += [tri(a, b, c, col), tri(a, c, d, col)]
    return out


# name: (resolution, camera (center, viewdir, updir, zoom), lights [(center, colour)],
#        background, objects). ZOOM z shows a window 1/z high at distance 1.
SCENES = {
    # The scene: a radius-1e6 ground sphere, balls of radius 0.5, 0.25 and 0.01 on it.
    "ground_balls": ((256, 256), ((0, 2.5, -7), (0, -0.3, 1), (0, 1, 0), 1.0),
                     [((3, 8, -4), (1, 1, 1))], (0.2, 0.3, 0.5),
                     [sphere((0, -1e6, 0), 1e6), sphere((-1, 0.5, 0), 0.5, RED),
                      sphere((1.2, 0.25, 0.5), 0.25, RED), sphere((0.3, 0.01, -1.5), 0.01, RED)]),
    # tests/scenes/stiff/tiny_sphere.json: radius 1e-5 seen from 5e-5.
    "tiny_sphere": ((128, 128), ((0, 0, -5e-5), (0, 0, 1), (0, 1, 0), 1.4),
                    [((0, 0, -1), (1, 1, 1))], (0, 0, 0), [sphere((0, 0, 0), 1e-5)]),
    # tests/scenes/stiff/coplanar_triangles.json: a watertight floor and a coplanar quad.
    "coplanar_triangles": ((128, 128), ((0, 10, 0), (0, -1, 0), (0, 0, 1), 2.8),
                           [((0, 20, 0), (0.8, 0.8, 0.8))], (1, 0, 1),
                           grid_floor(4, 2.0, 0.0, GREY) +
                           [tri((-0.5, 0, -0.5), (0.5, 0, -0.5), (0.5, 0, 0.5), GREY),
                            tri((-0.5, 0, -0.5), (0.5, 0, 0.5), (-0.5, 0, 0.5), GREY),
                            # Hidden under the floor: tachyon-nox 0.99b6 crashes on a scene of
                            # 16 or more triangles that are all in one axis-aligned plane.
                            sphere((0, -5, 0), 0.5)]),
    # tests/scenes/stiff/grazing_plane.json: a camera 1e-3 above a plane, looking along it.
    "grazing_plane": ((200, 100), ((0, 0.001, 0), (0, -0.00001, 1), (0, 1, 0), 1.87),
                      [((0, 100, 50), (1, 1, 1))], (0, 0, 0),
                      [("PLANE", (0, 0, 0), (0, 1, 0), WHITE)]),
    # Small against its distance: two spheres of radius 1e-4, 1e4 away, one shadowing the
    # other, in a window 6e-8 rad high (ZOOM 1.6e7).
    "tiny_far": ((128, 128), ((0, 0, 0), (0, 0, 1), (0, 1, 0), 1.6e7),
                 [((0, 0.02, 1e4 - 0.5), (1, 1, 1))], (0.1, 0.1, 0.2),
                 [sphere((-1e-4, 0, 1e4), 1e-4), sphere((1.5e-4, 0, 1e4 + 1e-3), 1e-4, RED)]),
    # The same seen along a diagonal, where a float direction cannot resolve the window.
    "tiny_far_diagonal": ((128, 128), ((0, 0, 0), (1, 1, 1), (0, 1, 0), 1.6e7),
                          [((5773.5, 5773.9, 5773.0), (1, 1, 1))], (0.1, 0.1, 0.2),
                          [sphere((5773.5027, 5773.5027, 5773.5027), 1e-4)]),
}


def shifted(p, offset):
    if offset == 0:
        return tuple(float(x) for x in p)
    return (p[0] + offset - 1.1, p[1] + offset + 0.01, p[2] + offset - 0.3)


def fmt(v):
    return " ".join(repr(float(x)) for x in v)


def texture(col):
    return (f"  TEXTURE AMBIENT 0.1 DIFFUSE 0.9 SPECULAR 0 OPACITY 1\n"
            f"    COLOR {fmt(col)} TEXFUNC 0\n")


def tachyon_text(scene, offset):
    (w, h), (center, view, up, zoom), lights, background, objects = scene
    out = [f"BEGIN_SCENE\nRESOLUTION {w} {h}\n",
           f"CAMERA\n  ZOOM {zoom!r} ASPECTRATIO 1.0 ANTIALIASING 0 RAYDEPTH 6\n"
           f"  CENTER {fmt(shifted(center, offset))}\n  VIEWDIR {fmt(view)}\n  UPDIR {fmt(up)}\n"
           f"END_CAMERA\n", f"BACKGROUND {fmt(background)}\n"]
    for c, col in lights:
        out.append(f"LIGHT CENTER {fmt(shifted(c, offset))} RAD 0 COLOR {fmt(col)}\n")
    for o in objects:
        if o[0] == "SPHERE":
            out.append(f"SPHERE CENTER {fmt(shifted(o[1], offset))} RAD {o[2]!r}\n" + texture(o[3]))
        elif o[0] == "PLANE":
            out.append(f"PLANE CENTER {fmt(shifted(o[1], offset))} NORMAL {fmt(o[2])}\n" +
                       texture(o[3]))
        else:
            out.append("TRI " + " ".join(f"V{k} {fmt(shifted(o[1 + k], offset))}"
                                         for k in range(3)) + "\n" + texture(o[4]))
    out.append("END_SCENE\n")
    return "".join(out)


def psnr(compare, a, b):
    out = subprocess.run([compare, a, b], check=True, capture_output=True, text=True).stdout
    v = json.loads(out)["psnr_db"]
    return math.inf if v is None else v


def show(v):
    return "identical" if v == math.inf else f"{v:.1f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default="build/stiff_translated")
    ap.add_argument("--only", default="")
    ap.add_argument("--offsets", default="0,1e5,1e6,1e7")
    ap.add_argument("--min-psnr", type=float, default=46.0)
    ap.add_argument("--check-up-to", type=float, default=1e6)
    o = ap.parse_args()
    os.makedirs(o.out, exist_ok=True)
    fastrt = os.path.join(o.build, "fastrt")
    compare = os.path.join(o.build, "fastrt_compare")
    offsets = [float(x) for x in o.offsets.split(",")]
    if offsets[0] != 0:
        offsets.insert(0, 0.0)
    env = threaded_tachyon_env(o.out)
    tachyon = shutil.which("tachyon-nox")
    names = o.only.split(",") if o.only else list(SCENES)
    print("| scene | offset | fastrt vs its untranslated, dB | tachyon-nox vs its untranslated, dB "
          "| fastrt vs tachyon-nox, dB |")
    print("|---|---:|---:|---:|---:|")
    failures = []
    for name in names:
        base_f = base_t = None
        for offset in offsets:
            tag = f"{name}-{offset:g}"
            dat = os.path.join(o.out, tag + ".dat")
            with open(dat, "w") as f:
                f.write(tachyon_text(SCENES[name], offset))
            f_png = os.path.join(o.out, tag + "-fastrt.png")
            subprocess.run([fastrt, dat, "-q", "--threads", "2", "-o", f_png], check=True)
            t_png = None
            if tachyon:
                t_png = os.path.join(o.out, tag + "-tachyon.png")
                # tachyon-nox is the reference, not the subject: where it fails on a file (it
                # crashes on some), its columns say so and fastrt's checks still run.
                done = subprocess.run([tachyon, dat, "-format", "PNG", "-o", t_png,
                                       "-numthreads", "2"], stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL, env=env)
                if done.returncode != 0 or (offset != 0 and base_t is None):
                    t_png = None
            if offset == 0:
                base_f, base_t = f_png, t_png
            na = "n/a" if not tachyon else "failed"
            own_f = psnr(compare, f_png, base_f)
            own_t = psnr(compare, t_png, base_t) if t_png else None
            cross = psnr(compare, f_png, t_png) if t_png else None
            print(f"| {name} | {offset:g} | {show(own_f) if offset else '-'} | "
                  f"{(show(own_t) if offset else '-') if t_png else na} | "
                  f"{show(cross) if t_png else na} |", flush=True)
            if 0 < offset <= o.check_up_to and own_f < o.min_psnr:
                failures.append(f"{name} at {offset:g}: {own_f:.1f} dB < {o.min_psnr} dB")
    for f in failures:
        print("stiff_translated: FAIL " + f, file=sys.stderr)
    if failures:
        return 1
    return 0 if tachyon else 77


if __name__ == "__main__":
    sys.exit(main())
