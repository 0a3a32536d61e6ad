#!/usr/bin/env python3
"""Renders the real VMD exports of ../shared/vmd-real/ (not in the repository) with tachyon-nox
and with fastrt, each with the file's own settings and no flags, and reports fastrt's PSNR
(sRGB) against tachyon-nox; where the folder holds the user's own render (NAME.dat.tga), also
each program's PSNR against it.

    scripts/vmd_real.py [--dir ../shared/vmd-real] [--build build] [--out DIR]
                        [--min-psnr NAME=DB ...] [--montage FILE]

Exit 1 when a file renders below its floor or fails to render, 77 when the folder or
tachyon-nox is missing (ctest shows it skipped).
"""
import argparse
import json
import os
import shutil
import struct
import subprocess
import sys
import zlib

from tachyon_threaded import threaded_tachyon_env

HERE = os.path.dirname(os.path.abspath(__file__))


def tga_to_png(tga_path, png_path):
    """An uncompressed 24/32-bit Targa (what Tachyon writes: linear codes) as an RGB PNG
    marked gAMA 1.0, as tachyon-nox marks its own PNGs, so both decode alike."""
    with open(tga_path, "rb") as f:
        data = f.read()
    id_len, cmap_type, kind = data[0], data[1], data[2]
    width, height = struct.unpack("<HH", data[12:16])
    bpp, desc = data[16], data[17]
    if cmap_type != 0 or kind != 2 or bpp not in (24, 32):
        raise SystemExit(f"{tga_path}: only uncompressed 24/32-bit Targa files are read")
    step = bpp // 8
    pixels = data[18 + id_len:18 + id_len + width * height * step]
    top_down = bool(desc & 0x20)
    rows = []
    for y in range(height):
        src = y if top_down else height - 1 - y
        row = pixels[src * width * step:(src + 1) * width * step]
        rgb = bytearray(width * 3)
        rgb[0::3], rgb[1::3], rgb[2::3] = row[2::step], row[1::step], row[0::step]
        rows.append(b"\0" + bytes(rgb))

    def chunk(tag, body):
        return (struct.pack(">I", len(body)) + tag + body +
                struct.pack(">I", zlib.crc32(tag + body) & 0xffffffff))

    with open(png_path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"gAMA", struct.pack(">I", 100000)))
        f.write(chunk(b"IDAT", zlib.compress(b"".join(rows), 6)))
        f.write(chunk(b"IEND", b""))


def psnr(build, test, reference):
    out = subprocess.run([os.path.join(build, "fastrt_compare"), test, reference], check=True,
                         capture_output=True, text=True).stdout
    value = json.loads(out)["psnr_db"]
    return float("inf") if value is None else value


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dir", default=os.path.join(HERE, "..", "..", "shared", "vmd-real"))
    ap.add_argument("--build", default=os.environ.get("FASTRT_BUILD_DIR", "build"))
    ap.add_argument("--out", default="build/vmd_real")
    ap.add_argument("--min-psnr", nargs="*", default=[])
    ap.add_argument("--montage", default="")
    o = ap.parse_args()
    if not os.path.isdir(o.dir) or shutil.which("tachyon-nox") is None:
        print(f"vmd_real: {o.dir} or tachyon-nox missing: SKIP")
        return 77
    os.makedirs(o.out, exist_ok=True)
    env = threaded_tachyon_env(o.out) or dict(os.environ)
    bounds = dict(b.split("=") for b in o.min_psnr)
    failures, pictures = [], []
    print(f"{'file':<22} {'fastrt vs tachyon':>17} {'tachyon vs user':>15} "
          f"{'fastrt vs user':>14}")
    for name in sorted(f[:-4] for f in os.listdir(o.dir) if f.endswith(".dat")):
        dat = os.path.join(o.dir, name + ".dat")
        t_png = os.path.join(o.out, name + "-tachyon.png")
        f_png = os.path.join(o.out, name + "-fastrt.png")
        subprocess.run(["tachyon-nox", dat, "-numthreads", "2", "-format", "PNG", "-o", t_png],
                       check=True, env=env, stdout=subprocess.DEVNULL)
        run = subprocess.run([os.path.join(o.build, "fastrt"), dat, "-q", "--threads", "2",
                              "-o", f_png], capture_output=True, text=True)
        if run.returncode != 0:
            failures.append(f"{name}: fastrt exit {run.returncode}: {run.stderr.strip()}")
            continue
        vs_tachyon = psnr(o.build, f_png, t_png)
        user = os.path.join(o.dir, name + ".dat.tga")
        cols = ["", ""]
        pictures += [t_png, f_png]
        if os.path.exists(user):
            u_png = os.path.join(o.out, name + "-user.png")
            tga_to_png(user, u_png)
            cols = [f"{psnr(o.build, t_png, u_png):.2f}", f"{psnr(o.build, f_png, u_png):.2f}"]
        print(f"{name:<22} {vs_tachyon:17.2f} {cols[0]:>15} {cols[1]:>14}")
        if name in bounds and vs_tachyon < float(bounds[name]):
            failures.append(f"{name}: PSNR {vs_tachyon:.2f} dB below {bounds[name]} dB")
    if o.montage and pictures:
        subprocess.run([os.path.join(o.build, "fastrt_montage"), "-o", o.montage, "--columns",
                        "2", "--cell-height", "320"] + pictures, check=True)
        print(f"montage: {o.montage} (Tachyon left, fastrt right)")
    for f in failures:
        print(f"vmd_real: FAIL {f}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
