#!/usr/bin/env python3
"""VMD-sized scenes: how fast they load and how much memory they take, per size.

    scripts/bench/big_scene.py OUT_DIR [--build build] [--base BASE_BUILD] [--atoms 10000,...]
                               [--kinds spheres,molecule] [--repeats 3] [--peers]
                               [--threads 2] [--keep]

Writes, under OUT_DIR (never the repository; the 10M-atom file is about 1.8 GB), Tachyon
files of the form VMD's exporter writes, for each --atoms count:

* spheres-N.dat: N spheres, each with its own inline Texture block (VMD's CPK or VDW
  representation), on a jittered lattice;
* molecule-N.dat: the same N atoms as licorice, a sphere per atom and an FCylinder per bond
  (about 0.9 N bonds, each with its inline Texture), and a coloured molecular surface as VMD
  writes it: one VertexArray with Coords, Normals and Colors and a TriMesh (about N / 2
  triangles), as in ../shared/vmd-real/cubeVis_vmdscene.dat;
* bonds-N.dat and surface-N.dat (only when --kinds names them): about N FCylinders alone, or
  about N triangles of that surface alone, for the bytes a primitive of each kind takes.

For each file and build it runs `fastrt FILE --threads T --spp 1 --sampling naive` (1024x1024)
--repeats times, interleaved with --base when given, and prints medians: parse s (the
timeline's scene_loaded), build s (scene_loaded to bvh_built: scene set-up and the BVH),
render s, wall s (the whole process), peak MiB (GNU time's maximum resident set), MB/s of
text parsed, and bytes per primitive: the peak less the peak of the same build on a
one-sphere scene, over the primitives (spheres + cylinders + triangles). With --peers also
`fastrt-mpi -np 2` (rank 0 reads and broadcasts, one worker renders; the peak is GNU time's
over mpirun, the largest of its child processes: one rank's) with the time until the worker
starts its first tile on rank 0's clock, and tachyon-nox (its own parse and render, wall and
peak only). Files are kept between runs (generated once); --keep=no deletes each
file after its rows (for 10M on a small disk).
"""
import argparse
import json
import os
import random
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vs_tachyon import run_timed  # noqa: E402  (GNU time: see run_timed)

# Element colours and radii, as a VMD CPK representation might give them.
ELEMENTS = [((0.25, 0.75, 0.75), 1.7), ((0.0, 0.0, 1.0), 1.55), ((1.0, 0.0, 0.0), 1.52),
            ((1.0, 1.0, 1.0), 1.2), ((1.0, 1.0, 0.0), 1.8)]
SPACING = 2.2

TEXTURE = ("Texture\n  Ambient 0 Diffuse 0.65 Specular 0 Opacity 1\n"
           "  Phong Plastic 0.5 Phong_size 40 Color {:g} {:g} {:g} TexFunc 0\n\n")


def header(half):
    return ("BEGIN_SCENE\nRESOLUTION 1024 1024\n\nCamera\n  Projection Perspective\n"
            "  Zoom 1\n  Aspectratio 1\n  Antialiasing 0\n  Raydepth 6\n"
            f"  Center 0 0 {-3.2 * half:g}\n  Viewdir 0 0 1\n  Updir 0 1 0\nEnd_Camera\n\n"
            "Light Center 0.1 0.1 -1e4 Rad 0 Color 1 1 1\n"
            "Light Center -0.3 1.0 -1e4 Rad 0 Color 0.5 0.5 0.5\n"
            "Background 1 1 1\n\n")


def atoms_of(count, seed=1):
    """(x, y, z, colour, radius) of `count` atoms on a jittered lattice, in lattice order."""
    rng = random.Random(seed)
    side = round(count ** (1.0 / 3.0)) + 1
    half = side * SPACING / 2.0
    out = []
    for i in range(side):
        for j in range(side):
            for k in range(side):
                if len(out) == count:
                    return out, side, half
                (c, r) = ELEMENTS[rng.randrange(len(ELEMENTS))]
                out.append((i * SPACING - half + rng.uniform(-0.4, 0.4),
                            j * SPACING - half + rng.uniform(-0.4, 0.4),
                            k * SPACING - half + rng.uniform(-0.4, 0.4), c, r))
    return out, side, half


def write_spheres(path, count, licorice=False):
    """Spheres with inline textures; for licorice, thinner spheres and an FCylinder to the
    next atom along the lattice's last axis. Returns (spheres, cylinders)."""
    atoms, side, half = atoms_of(count)
    cylinders = 0
    with open(path, "w") as f:
        f.write(header(half))
        for n, (x, y, z, c, r) in enumerate(atoms):
            rad = 0.3 if licorice else 0.3 * r
            f.write(f"Sphere \n  Center {x:g} {y:g} {z:g} \n  Rad {rad:g} \n")
            f.write(TEXTURE.format(*c))
            if licorice and (n + 1) % side != 0 and n + 1 < len(atoms):
                (x2, y2, z2, c2, _) = atoms[n + 1]
                f.write(f"FCylinder\n  Base {x:g} {y:g} {z:g}\n  Apex {x2:g} {y2:g} {z2:g}\n"
                        "  Rad 0.3\n")
                f.write(TEXTURE.format(*c))
                cylinders += 1
        if licorice:
            triangles = write_surface(f, count, half)
        f.write("END_SCENE\n")
    return len(atoms), cylinders, (triangles if licorice else 0)


def write_surface(f, count, half):
    """A coloured sphere-like surface around the lattice, as VMD's VertexArray: about
    count / 2 triangles. Returns the triangle count."""
    import math
    rows = max(4, int(math.sqrt(count / 4.0)))
    cols = 2 * rows
    radius = 1.15 * half
    verts, normals, colours = [], [], []
    for i in range(rows + 1):
        theta = math.pi * i / rows
        for j in range(cols):
            phi = 2.0 * math.pi * j / cols
            n = (math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi))
            bump = 1.0 + 0.02 * math.sin(7 * theta) * math.cos(5 * phi)
            verts.append(tuple(radius * bump * a for a in n))
            normals.append(n)
            colours.append((0.5 + 0.5 * n[0], 0.5 + 0.5 * n[1], 0.5 - 0.5 * n[2]))
    tris = []
    for i in range(rows):
        for j in range(cols):
            a = i * cols + j
            b = i * cols + (j + 1) % cols
            tris.append((a, a + cols, b))
            tris.append((b, a + cols, b + cols))
    f.write(f"VertexArray  Numverts {len(verts)}\n\nCoords\n")
    f.writelines(f"{x:g} {y:g} {z:g}\n" for (x, y, z) in verts)
    f.write("\nNormals\n")
    f.writelines(f"{x:.3f} {y:.3f} {z:.3f}\n" for (x, y, z) in normals)
    f.write("\nColors\n")
    f.writelines(f"{x:.3f} {y:.3f} {z:.3f}\n" for (x, y, z) in colours)
    # Opacity below 1: the atoms stay visible through it, as VMD's transparent surfaces.
    f.write("\nTexture\n  Ambient 0.1 Diffuse 0.7 Specular 0 Opacity 0.3\n"
            "  Phong Plastic 0 Phong_size 40 Color 1 1 1 TexFunc 0\n\n")
    f.write(f"TriMesh {len(tris)}\n")
    f.writelines(f"{a} {b} {c}\n" for (a, b, c) in tris)
    f.write("\nEnd_VertexArray\n")
    return len(tris)


def write_one_kind(path, count, kind):
    """Only bonds (about `count` FCylinders) or only a surface (about `count` triangles): the
    bytes a primitive of one kind takes. Returns (spheres, cylinders, triangles)."""
    atoms, side, half = atoms_of(count + count // side_guess(count) + 1)
    with open(path, "w") as f:
        f.write(header(half))
        if kind == "surface":
            triangles = write_surface(f, 2 * count, half)
            f.write("END_SCENE\n")
            return 0, 0, triangles
        cylinders = 0
        for n in range(len(atoms) - 1):
            if cylinders == count:
                break
            if (n + 1) % side == 0:
                continue
            (x, y, z, c, _), (x2, y2, z2, _, _) = atoms[n], atoms[n + 1]
            f.write(f"FCylinder\n  Base {x:g} {y:g} {z:g}\n  Apex {x2:g} {y2:g} {z2:g}\n"
                    "  Rad 0.3\n" + TEXTURE.format(*c))
            cylinders += 1
        f.write("END_SCENE\n")
    return 0, cylinders, 0


def side_guess(count):
    return max(2, round(count ** (1.0 / 3.0)))


def scene_file(out, kind, count):
    path = os.path.join(out, f"{kind}-{count}.dat")
    counts = path + ".counts"
    if not (os.path.exists(path) and os.path.exists(counts)):
        if kind in ("surface", "bonds"):
            c = write_one_kind(path, count, kind)
        else:
            c = write_spheres(path, count, licorice=(kind == "molecule"))
        with open(counts, "w") as f:
            json.dump(c, f)
    with open(counts) as f:
        return path, json.load(f)


def run_fastrt(build, scene, out, threads, tag):
    stats = os.path.join(out, f"stats-{tag}.json")
    wall, mib = run_timed([os.path.join(build, "fastrt"), scene, "-q", "--threads", str(threads),
                           "--spp", "1", "--sampling", "naive", "-o",
                           os.path.join(out, f"image-{tag}.png"), "--stats", stats])
    with open(stats) as f:
        s = json.load(f)
    t = s.get("timeline", {})
    parse = t.get("scene_loaded", s["load_seconds"])
    build_s = t.get("bvh_built", s["load_seconds"]) - parse
    return {"parse": parse, "build": build_s, "render": s["render_seconds"], "wall": wall,
            "mib": mib}


def run_mpi(build, scene, out, threads, tag):
    stats = os.path.join(out, f"stats-mpi-{tag}.json")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    wall, mib = run_timed(["mpirun", "-np", "2", os.path.join(build, "fastrt-mpi"), scene, "-q",
                           "--threads", str(threads), "--spp", "1", "--sampling", "naive", "-o",
                           os.path.join(out, f"image-mpi-{tag}.png"), "--stats", stats], env=env)
    with open(stats) as f:
        s = json.load(f)
    first = [w["timeline"]["first_tile_started"] + w.get("start_after_master_seconds", 0.0)
             for w in s.get("workers", []) if "first_tile_started" in w.get("timeline", {})]
    return {"wall": wall, "mib": mib, "render": s["render_seconds"],
            "first_tile": min(first) if first else float("nan"),
            "parse": s.get("timeline", {}).get("scene_loaded", float("nan"))}


def run_tachyon(scene, out):
    wall, mib = run_timed(["tachyon-nox", scene, "-res", "1024", "1024", "-format", "PNG", "-o",
                           os.path.join(out, "image-tachyon.png")])
    return {"wall": wall, "mib": mib}


def median_of(runs, key):
    return statistics.median(r[key] for r in runs)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", help="folder for the generated scenes (outside the repository)")
    ap.add_argument("--build", default="build")
    ap.add_argument("--base", help="a build folder to compare with, run interleaved")
    ap.add_argument("--atoms", default="10000,100000,1000000")
    ap.add_argument("--kinds", default="spheres,molecule")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--peers", action="store_true",
                    help="also fastrt-mpi -np 2 and tachyon-nox")
    ap.add_argument("--keep", default="yes", choices=["yes", "no"])
    o = ap.parse_args()
    out = os.path.abspath(o.out)
    repo = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    if out == repo or out.startswith(repo + os.sep):
        sys.exit("big_scene: OUT_DIR must lie outside the repository")
    os.makedirs(out, exist_ok=True)
    builds = [("new", o.build)] + ([("base", o.base)] if o.base else [])

    # The floor every peak stands on: the process, its libraries and a 1024x1024 render.
    tiny = os.path.join(out, "one-sphere.dat")
    with open(tiny, "w") as f:
        f.write(header(4.0) + "Sphere Center 0 0 0 Rad 1\n" + TEXTURE.format(1, 1, 1) +
                "END_SCENE\n")
    floor = {name: statistics.median(run_fastrt(b, tiny, out, o.threads, name)["mib"]
                                     for _ in range(3)) for name, b in builds}
    print(f"floor (one sphere, 1024x1024): " +
          ", ".join(f"{n} {floor[n]:.1f} MiB" for n, _ in builds), flush=True)
    print("| scene | MB | primitives | build | parse s | build s | render s | wall s | "
          "peak MiB | MB/s parsed | bytes/primitive |")
    print("|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    for kind in o.kinds.split(","):
        for count in [int(a) for a in o.atoms.split(",")]:
            path, (spheres, cylinders, triangles) = scene_file(out, kind, count)
            mb = os.path.getsize(path) / 1e6
            prims = spheres + cylinders + triangles
            runs = {name: [] for name, _ in builds}
            peers = {"mpi": [], "tachyon": []}
            for rep in range(o.repeats):
                for name, b in builds:
                    runs[name].append(run_fastrt(b, path, out, o.threads, name))
                if o.peers:
                    peers["mpi"].append(run_mpi(o.build, path, out, o.threads, "new"))
                    if rep == 0 or count < 5_000_000:
                        peers["tachyon"].append(run_tachyon(path, out))
            label = f"{kind} {count}"
            for name, b in builds:
                r = runs[name]
                parse = median_of(r, "parse")
                mib = median_of(r, "mib")
                per = (mib - floor[name]) * 1048576.0 / prims
                print(f"| {label} | {mb:.0f} | {spheres}+{cylinders}+{triangles} | {name} | "
                      f"{parse:.3f} | {median_of(r, 'build'):.3f} | "
                      f"{median_of(r, 'render'):.3f} | {median_of(r, 'wall'):.2f} | {mib:.1f} | "
                      f"{mb / parse:.0f} | {per:.0f} |", flush=True)
            if o.peers:
                m = peers["mpi"]
                print(f"| {label} | {mb:.0f} | | fastrt-mpi -np 2 | {median_of(m, 'parse'):.3f} "
                      f"| first tile at {median_of(m, 'first_tile'):.3f} s | "
                      f"{median_of(m, 'render'):.3f} | {median_of(m, 'wall'):.2f} | "
                      f"{median_of(m, 'mib'):.1f} (GNU time over mpirun) | | |", flush=True)
                t = peers["tachyon"]
                print(f"| {label} | {mb:.0f} | | tachyon-nox | | | | {median_of(t, 'wall'):.2f} | "
                      f"{median_of(t, 'mib'):.1f} | | |", flush=True)
            if o.keep == "no":
                os.remove(path)


if __name__ == "__main__":
    main()
