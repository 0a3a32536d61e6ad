#!/usr/bin/env python3
"""What deflating a PNG in independent pieces of N rows costs against one zlib stream.

    scripts/bench/png_pieces_cost.py IMAGE.png [--levels 1,4,6,9] [--rows 1,16] [--repeats 3]

fastrt writes its PNGs in independent pieces of 16 rows (common/image/png_pieces.h), so that
workers can encode their pieces and rank 0 only writes them. This reads a PNG's filtered rows
back (any PNG fastrt wrote: its rows are Sub-filtered) and deflates them both ways with
Python's zlib, the library fastrt links: bytes and CPU seconds (median of the repeats) per
level and piece height, and the ratios.
"""
import argparse
import statistics
import struct
import sys
import time
import zlib


def filtered_rows(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    at, idat, width = 8, b"", None
    while at + 8 <= len(data):
        (n,) = struct.unpack(">I", data[at:at + 4])
        kind = data[at + 4:at + 8]
        if kind == b"IHDR":
            width, _, depth, colour = struct.unpack(">IIBB", data[at + 8:at + 18])
            if depth != 8 or colour != 2:
                sys.exit(f"{path}: not an 8-bit RGB PNG")
        elif kind == b"IDAT":
            idat += data[at + 8:at + 8 + n]
        at += 12 + n
    raw = zlib.decompress(idat)
    row = 1 + 3 * width
    return [raw[i:i + row] for i in range(0, len(raw), row)]


def cpu(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
    return statistics.median(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("png")
    ap.add_argument("--levels", default="1,4,6,9")
    ap.add_argument("--rows", default="1,16", help="rows per piece to try")
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    rows = filtered_rows(a.png)
    whole = b"".join(rows)

    def pieces(level, n):
        out = 0
        for i in range(0, len(rows), n):
            c = zlib.compressobj(level, zlib.DEFLATED, -15, 8, zlib.Z_FILTERED)
            out += len(c.compress(b"".join(rows[i:i + n])) + c.flush(zlib.Z_SYNC_FLUSH))
        return out

    def one_stream(level):
        c = zlib.compressobj(level, zlib.DEFLATED, 15, 8, zlib.Z_FILTERED)
        return len(c.compress(whole) + c.flush())

    print(f"{a.png}: {len(rows)} rows of {len(rows[0])} bytes")
    print("| level | rows a piece | one stream bytes | pieces bytes | ratio | one stream CPU s | pieces CPU s |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for level in (int(x) for x in a.levels.split(",")):
        b1 = one_stream(level)
        t1 = cpu(lambda: one_stream(level), a.repeats)
        for n in (int(x) for x in a.rows.split(",")):
            b2 = pieces(level, n)
            t2 = cpu(lambda: pieces(level, n), a.repeats)
            print(f"| {level} | {n} | {b1:,} | {b2:,} | {b2 / b1:.3f} | {t1:.3f} | {t2:.3f} |")


if __name__ == "__main__":
    main()
