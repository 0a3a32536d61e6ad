#!/usr/bin/env python3
"""Error against run time: every sampling mode's RMSE against a converged reference, next to
its wall time and ray counts; the paper's Table 1 with an error column.

    scripts/bench/error_vs_time.py [--scene FILE] [--size 400x300] [--table-size scene]
                                   [--out error-vs-time] [--modes LIST] [--no-table1]

1. Renders a converged reference once (naive, --reference-spp AA and light samples) and keeps
   it in the output folder with the settings it was made with (reference.json); a later run
   with other settings or another build renders it again.
2. Renders each mode (naive; adaptive AA only; adaptive shadows only; both) at each sample
   count (N AA and N shadow samples), 2 threads, --repeats times, against the reference.
3. Writes results.csv, results.md (the table), error_vs_time.png (log-log, one curve per mode;
   gnuplot), and prints equal-error and equal-time comparisons.
4. Renders the paper's Table 1 rows (each one command) with time, rays and error against a
   reference of their own size (--table-size; default the scene's own, 800x600 for the default
   scene), beside the paper's own times and speed-ups (--no-table1 skips them).

Everything goes into --out, by default ./error-vs-time/ in the current folder (created), never
into a build folder.
"""
import argparse
import csv
import json
import math
import os
import shutil
import statistics
import subprocess
import sys

REFERENCE_SEED = 7777777

# The paper's refinement: its plain corner-contrast test and jittered samples alone, before the
# noise-aware test and the corner blend (docs/sampling.md). default_scene.py uses it too.
PAPERS_REFINEMENT = ["--corner-sample-factor", "1", "--aa-noise-sigmas", "0",
                     "--aa-corner-weight", "0", "--aa-curvature-test", "off"]

MODES = {
    "naive": ["--sampling", "naive"],
    "adaptive AA only": ["--sampling", "naive", "--adaptive-aa", "on"],
    "adaptive shadows only": ["--sampling", "naive", "--adaptive-shadows", "on"],
    "adaptive (both)": ["--sampling", "adaptive"],
    "adaptive, plain test (before)": ["--sampling", "adaptive"] + PAPERS_REFINEMENT,
    "adaptive, contrast test only": ["--sampling", "adaptive", "--aa-curvature-test", "off"],
}


EXTRA_ARGS = []


def fastrt_run(fastrt, scene, size, args, out_dir, tag):
    stats = os.path.join(out_dir, f"run-{tag}.json")
    if tag != "reference":
        args = args + EXTRA_ARGS
    # size None: the scene's own.
    cmd = [fastrt, "-q"] + (["--width", str(size[0]), "--height", str(size[1])] if size else []) + [
           "-o", os.path.join(out_dir, f"run-{tag}.png"), "--stats", stats] + args
    if scene:
        cmd.insert(1, scene)
    subprocess.run(cmd, check=True)
    with open(stats) as f:
        return json.load(f)


def build_id(fastrt):
    # The stats do not carry the build id; the binary's modification time stands in for it.
    return str(os.path.getmtime(fastrt))


def ensure_reference(o, size):
    tag = f"{size[0]}x{size[1]}" if size else "scene-size"
    ref_exr = os.path.join(o.out, f"reference-{tag}.exr")
    meta_path = os.path.join(o.out, f"reference-{tag}.json")
    meta = {"scene": o.scene or "(default scene)", "size": list(size) if size else "scene's own",
            "spp": o.reference_spp,
            "shadow_samples": o.reference_spp, "sampling": "naive", "seed": REFERENCE_SEED,
            "build": build_id(o.fastrt)}
    if os.path.exists(ref_exr) and os.path.exists(meta_path):
        with open(meta_path) as f:
            stored = json.load(f)
        if {k: stored.get(k) for k in meta} == meta:
            return ref_exr, stored
    print(f"rendering the {tag} reference ({o.reference_spp} AA x {o.reference_spp} light samples)...",
          file=sys.stderr)
    # Its own seed: with the sweep's seed, its samples would be the very samples of the runs
    # it judges, and their error would look far smaller than it is.
    args = ["--sampling", "naive", "--spp", str(o.reference_spp), "--shadow-samples",
            str(o.reference_spp), "--seed", str(REFERENCE_SEED), "--exr", ref_exr]
    r = fastrt_run(o.fastrt, o.scene, size, args, o.out, "reference")
    meta["render_seconds"] = r["render_seconds"]
    meta["rendered_size"] = [r["width"], r["height"]]
    with open(meta_path, "w") as f:
        json.dump(meta, f, indent=1)
    return ref_exr, meta


def loglog_interp(points, x_key, y_key, x):
    """y at x on the piecewise log-log line through points (sorted by x); None outside."""
    pts = sorted(points, key=lambda p: p[x_key])
    for a, b in zip(pts, pts[1:]):
        if a[x_key] <= x <= b[x_key] and a[x_key] > 0 and b[x_key] > 0:
            if a[x_key] == b[x_key]:
                return a[y_key]
            f = (math.log(x) - math.log(a[x_key])) / (math.log(b[x_key]) - math.log(a[x_key]))
            return math.exp(math.log(a[y_key]) + f * (math.log(b[y_key]) - math.log(a[y_key])))
    return None


def time_to_reach(points, rmse):
    """Seconds a mode needs to reach `rmse`, interpolated along its curve (error falls with time)."""
    pts = sorted(points, key=lambda p: p["seconds"])
    for a, b in zip(pts, pts[1:]):
        lo, hi = sorted([a["rmse"], b["rmse"]])
        if lo <= rmse <= hi and a["rmse"] != b["rmse"]:
            f = (math.log(rmse) - math.log(a["rmse"])) / (math.log(b["rmse"]) - math.log(a["rmse"]))
            return math.exp(math.log(a["seconds"]) + f * (math.log(b["seconds"]) - math.log(a["seconds"])))
    return None


def plot(o, rows):
    gnuplot = shutil.which("gnuplot")
    if not gnuplot:
        print("no gnuplot (apt-get install gnuplot-nox): skipping the plot", file=sys.stderr)
        return None
    png = os.path.join(o.out, "error_vs_time.png")
    script = [f"set terminal png size 900,600", f"set output '{png}'", "set logscale xy",
              "set xlabel 'render seconds (2 threads)'", "set ylabel 'RMSE against the reference (linear)'",
              "set key top right", "set grid", "plot \\"]
    parts = []
    for mode in MODES:
        data = os.path.join(o.out, f"curve-{mode.replace(' ', '_').replace('(', '').replace(')', '')}.dat")
        with open(data, "w") as f:
            for r in sorted((r for r in rows if r["mode"] == mode), key=lambda r: r["seconds"]):
                f.write(f"{r['seconds']} {r['rmse']} {r['n']}\n")
        parts.append(f"  '{data}' using 1:2 with linespoints title '{mode}'")
    script[-1] = "plot " + ", \\\n".join(p.strip() for p in parts)
    gp = os.path.join(o.out, "plot.gp")
    with open(gp, "w") as f:
        f.write("\n".join(script) + "\n")
    subprocess.run([gnuplot, gp], check=True)
    return png


# The paper's Table 1 (Building a Fast Ray Tracer): render seconds on a dual-core i5 laptop.
PAPER_TABLE1 = [
    ("naive, 9AA/9SS, 1 thread", ["--sampling", "naive", "--threads", "1"], 9, 262.859),
    ("parallel naive, 9AA/9SS", ["--sampling", "naive"], 9, 121.559),
    ("adaptive AA only, 9AA/9SS", ["--sampling", "naive", "--adaptive-aa", "on", "--threads", "1"], 9, 192.231),
    ("adaptive soft shadows only, 9AA/9SS",
     ["--sampling", "naive", "--adaptive-shadows", "on", "--threads", "1"], 9, 88.983),
    ("both, 9AA/9SS, 1 thread", ["--sampling", "adaptive", "--threads", "1"], 9, 99.001),
    ("final, 9AA/9SS", ["--sampling", "adaptive"], 9, 24.189),
    ("final with the paper's plain test, 9AA/9SS",
     ["--sampling", "adaptive"] + PAPERS_REFINEMENT, 9, 24.189),
    ("final, 16AA/16SS", ["--sampling", "adaptive"], 16, 34.375),
    ("final, 25AA/25SS", ["--sampling", "adaptive"], 25, 57.680),
]


def table1(o, size, ref, meta):
    """The paper's Table 1 rows as commands, with time, rays and error; the paper's ratios beside."""
    # Interleaved: each repeat runs every row once, so a slow spell of the shared machine falls
    # on all rows alike rather than on one.
    commands = []
    for name, args, n, paper_s in PAPER_TABLE1:
        a = args + ["--spp", str(n), "--shadow-samples", str(n), "--reference", ref]
        if "--threads" not in args:
            a += ["--threads", str(o.threads)]
        commands.append(a)
    runs = [[] for _ in PAPER_TABLE1]
    for _ in range(o.table_repeats):
        for i, a in enumerate(commands):
            runs[i].append(fastrt_run(o.fastrt, o.scene, size, a, o.out, "table1"))
    rows = [(name, statistics.median(r["render_seconds"] for r in runs[i]), runs[i][-1], paper_s)
            for i, (name, _, _, paper_s) in enumerate(PAPER_TABLE1)]
    base_s, base_rmse, base_paper = rows[0][1], rows[0][2]["error"]["rmse"], rows[0][3]
    w, h = meta["rendered_size"]
    out = [f"Table 1 ({w}x{h}, median of {o.table_repeats}, rows interleaved; 'all threads' = {o.threads}; reference naive "
           f"{o.reference_spp}x{o.reference_spp}, {meta['render_seconds']:.1f} s):", "",
           "| build | render s | speed-up | rays | RMSE | RMSE / naive's | PSNR dB | paper s | paper speed-up |",
           "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for name, sec, r, paper_s in rows:
        e = r["error"]
        out.append(f"| {name} | {sec:.3f} | {base_s / sec:.2f}x | {r['rays']['total']:,} | {e['rmse']:.5f} | "
                   f"{e['rmse'] / base_rmse:.2f} | {e['psnr_db']:.2f} | {paper_s:.1f} | {base_paper / paper_s:.2f}x |")
    final = next(row for row in rows if row[0] == "final, 9AA/9SS")
    out += ["", f"Goal: final 9AA/9SS at least 10x faster than naive on 1 thread, with RMSE at "
            f"most 1.1x naive's: {base_s / final[1]:.2f}x, RMSE {final[2]['error']['rmse'] / base_rmse:.2f}x."]
    return out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.normpath(os.path.join(here, "..", ".."))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fastrt", default=os.path.join(root, "build", "fastrt"))
    ap.add_argument("--scene", default="", help="scene file (default: the bundled default scene)")
    ap.add_argument("--size", default="400x300", help="image size of the sweep")
    ap.add_argument("--table-size", default="scene",
                    help="image size of the Table 1 rows: WxH, or 'scene' for the scene's own")
    # In the current folder, not inside the build tree, which a clean or a fresh configure
    # may remove with the reference it took minutes to render.
    ap.add_argument("--out", default="error-vs-time",
                    help="output folder, created if missing (default: ./error-vs-time)")
    ap.add_argument("--modes", default=";".join(MODES),
                    help="semicolon-separated modes of the sweep, 'naive' and 'adaptive (both)' among them "
                    "(default: all: " + "; ".join(MODES) + ")")
    ap.add_argument("--no-table1", action="store_true", help="skip the paper's Table 1 rows")
    ap.add_argument("--samples", default="1,4,9,16,25", help="N for N AA x N light samples")
    ap.add_argument("--reference-spp", type=int, default=64)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=3, help="median of this many timings")
    ap.add_argument("--table-repeats", type=int, default=5, help="median of this many Table 1 timings")
    ap.add_argument("--fastrt-args", default="",
                    help="extra fastrt options for every run but the reference, e.g. '--shadow-probes 9'")
    o = ap.parse_args()
    unknown = [m for m in o.modes.split(";") if m not in MODES]
    if unknown:
        ap.error(f"--modes: unknown mode {unknown[0]!r}; modes: " + ", ".join(MODES))
    if not {"naive", "adaptive (both)"} <= set(o.modes.split(";")):
        ap.error("--modes: the comparisons need 'naive' and 'adaptive (both)'")
    for m in [m for m in MODES if m not in o.modes.split(";")]:
        del MODES[m]
    EXTRA_ARGS.extend(o.fastrt_args.split())
    size = tuple(int(v) for v in o.size.lower().split("x"))
    os.makedirs(o.out, exist_ok=True)
    ref, meta = ensure_reference(o, size)

    rows = []
    samples = [int(s) for s in o.samples.split(",")]
    for n in samples:
        for mode, margs in MODES.items():
            args = margs + ["--spp", str(n), "--shadow-samples", str(n), "--threads",
                            str(o.threads), "--reference", ref]
            runs = [fastrt_run(o.fastrt, o.scene, size, args, o.out, "sweep") for _ in range(o.repeats)]
            r = runs[-1]
            rows.append({"mode": mode, "n": n, "seconds": statistics.median(x["render_seconds"] for x in runs),
                         "rmse": r["error"]["rmse"], "relative_mse": r["error"]["relative_mse"],
                         "psnr_db": r["error"]["psnr_db"], "rays": r["rays"]["total"],
                         "refined_pixels": r["refined_pixels"]})
            print(f"{mode:>22} N={n:<3} {rows[-1]['seconds']:.3f} s  RMSE {rows[-1]['rmse']:.5f}",
                  file=sys.stderr)

    with open(os.path.join(o.out, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    lines = [f"Scene {meta['scene']} at {size[0]}x{size[1]}, {o.threads} threads, median of {o.repeats}; "
             f"reference: naive {o.reference_spp}x{o.reference_spp} ({meta.get('render_seconds', 0):.1f} s).", "",
             "| mode | N (AA x light) | render s | RMSE | relative MSE | PSNR dB | rays | refined px |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['mode']} | {r['n']} | {r['seconds']:.3f} | {r['rmse']:.5f} | "
                     f"{r['relative_mse']:.6f} | {r['psnr_db']:.2f} | {r['rays']:,} | {r['refined_pixels']:,} |")

    by_mode = {m: [r for r in rows if r["mode"] == m] for m in MODES}
    naive9 = next((r for r in by_mode["naive"] if r["n"] == 9), by_mode["naive"][len(by_mode["naive"]) // 2])
    adapt9 = next((r for r in by_mode["adaptive (both)"] if r["n"] == 9), None)
    lines += ["", f"Equal error: seconds each mode needs to reach naive N={naive9['n']}'s RMSE "
              f"{naive9['rmse']:.5f} (log-log interpolation along its curve):", ""]
    t_naive = time_to_reach(by_mode["naive"], naive9["rmse"]) or naive9["seconds"]
    for m in MODES:
        t = time_to_reach(by_mode[m], naive9["rmse"])
        lines.append(f"- {m}: " + (f"{t:.3f} s ({t_naive / t:.2f}x faster than naive)" if t else "not reached in the sweep"))
    t_adaptive = time_to_reach(by_mode["adaptive (both)"], naive9["rmse"])
    if t_adaptive:
        lines += ["", f"Goal: at equal RMSE, adaptive needs at most a third of naive's time on "
                  f"{o.threads} threads: {t_adaptive / t_naive:.3f} of it ({t_naive / t_adaptive:.2f}x faster)."]
    if adapt9:
        lines += ["", f"Equal time: RMSE each mode reaches in {adapt9['seconds']:.3f} s (adaptive N=9's time):", ""]
        for m in MODES:
            e = loglog_interp(by_mode[m], "seconds", "rmse", adapt9["seconds"])
            lines.append(f"- {m}: " + (f"RMSE {e:.5f}" if e else "outside the sweep"))
    if not o.no_table1:
        table_size = None if o.table_size == "scene" else tuple(int(v) for v in o.table_size.lower().split("x"))
        table_ref, table_meta = (ref, meta) if table_size == size else ensure_reference(o, table_size)
        lines += ["", *table1(o, table_size, table_ref, table_meta)]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(o.out, "results.md"), "w") as f:
        f.write(text)
    png = plot(o, rows)
    print(text)
    if png:
        print(f"plot: {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
