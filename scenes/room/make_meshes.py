#!/usr/bin/env python3
"""Writes the room scene's two meshes: a lathed vase and an icosahedron (run from this folder)."""
import math


def write_obj(path, comment, vertices, faces, normals=None):
    with open(path, "w") as f:
        f.write("# " + comment + "\n")
        for v in vertices:
            f.write("v %.5f %.5f %.5f\n" % v)
        for n in normals or []:
            f.write("vn %.5f %.5f %.5f\n" % n)
        for face in faces:
            if normals:
                f.write("f " + " ".join("%d//%d" % (i + 1, i + 1) for i in face) + "\n")
            else:
                f.write("f " + " ".join("%d" % (i + 1) for i in face) + "\n")


def vase():
    # Profile (radius, height) from the foot to the lip; the lathe closes the foot with a fan.
    profile = [(0.10, 0.00), (0.14, 0.04), (0.17, 0.12), (0.18, 0.20), (0.16, 0.28),
               (0.11, 0.36), (0.08, 0.42), (0.08, 0.48), (0.10, 0.53)]
    segments = 16
    vertices, normals, faces = [], [], []
    for r, y in profile:
        for s in range(segments):
            a = 2.0 * math.pi * s / segments
            vertices.append((r * math.cos(a), y, r * math.sin(a)))
    # Normals from the profile's slope: perpendicular to it in the meridian plane.
    for i, (r, y) in enumerate(profile):
        r0, y0 = profile[max(i - 1, 0)]
        r1, y1 = profile[min(i + 1, len(profile) - 1)]
        dr, dy = r1 - r0, y1 - y0
        length = math.hypot(dr, dy)
        nr, ny = dy / length, -dr / length
        for s in range(segments):
            a = 2.0 * math.pi * s / segments
            normals.append((nr * math.cos(a), ny, nr * math.sin(a)))
    for i in range(len(profile) - 1):
        for s in range(segments):
            a = i * segments + s
            b = i * segments + (s + 1) % segments
            faces.append((a, a + segments, b + segments))
            faces.append((a, b + segments, b))
    write_obj("vase.obj", "a lathed vase, %d rings of %d, smooth normals" % (len(profile), segments),
              vertices, faces, normals)


def icosahedron():
    t = (1.0 + math.sqrt(5.0)) / 2.0
    raw = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
           (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    scale = 1.0 / math.sqrt(1.0 + t * t)
    vertices = [tuple(c * scale for c in v) for v in raw]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    write_obj("icosa.obj", "a unit icosahedron, flat-shaded", vertices, faces)


vase()
icosahedron()
