#!/usr/bin/env python3
"""Writes the procedural assets of Sheet 3 (run from this folder; the output
is committed, so this only needs to run when the asset changes).

- courtyard.obj: the shadow task's scene as one mesh. A 10 x 10 m floor at
  y = 0; a 1 m box standing on it (its contact edges show a shadow that
  detaches when the bias is too large); a sphere of radius 0.7 floating 1.3 m
  above the floor (a curved surface lit at every angle, where shadow acne
  shows first); a slender pillar of 0.3 x 2 x 0.3 m standing on it (a long,
  thin shadow whose edges show the filtering). Flat faces have their face
  normal, the sphere smooth normals; uv is the floor's position in metres.
"""
import math

vertices, normals, uvs, faces = [], [], [], []


def vertex(p, n, uv):
    vertices.append(p)
    normals.append(n)
    uvs.append(uv)
    return len(vertices)  # OBJ indices start at 1


def quad(a, b, c, d, n):
    """One flat quad, counter-clockwise seen from where n points."""
    idx = [vertex(p, n, (p[0], p[2])) for p in (a, b, c, d)]
    faces.append((idx[0], idx[1], idx[2]))
    faces.append((idx[0], idx[2], idx[3]))


def box(cx, cz, sx, sy, sz, y0=0.0):
    x0, x1 = cx - sx / 2, cx + sx / 2
    z0, z1 = cz - sz / 2, cz + sz / 2
    y1 = y0 + sy
    quad((x0, y1, z1), (x1, y1, z1), (x1, y1, z0), (x0, y1, z0), (0, 1, 0))    # top
    quad((x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1), (0, 0, 1))    # +z
    quad((x1, y0, z0), (x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (0, 0, -1))   # -z
    quad((x1, y0, z1), (x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (1, 0, 0))    # +x
    quad((x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0), (-1, 0, 0))   # -x


def sphere(c, r, segments=48, rings=24):
    first = len(vertices) + 1
    for j in range(rings + 1):
        theta = math.pi * j / rings
        for i in range(segments + 1):
            phi = 2 * math.pi * i / segments
            n = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
            p = (c[0] + r * n[0], c[1] + r * n[1], c[2] + r * n[2])
            vertex(p, n, (i / segments, 1 - j / rings))
    row = segments + 1
    for j in range(rings):
        for i in range(segments):
            a = first + j * row + i
            b, c2, d = a + row, a + row + 1, a + 1
            if j > 0:
                faces.append((a, b, d))
            if j < rings - 1:
                faces.append((d, b, c2))


quad((-5, 0, 5), (5, 0, 5), (5, 0, -5), (-5, 0, -5), (0, 1, 0))
box(-1.5, 0.5, 1.0, 1.0, 1.0)
box(0.6, 1.8, 0.3, 2.0, 0.3)
sphere((1.2, 2.0, -0.6), 0.7)

with open("courtyard.obj", "w") as out:
    out.write("# Sheet 3's courtyard (make_assets.py): floor, box, pillar, floating sphere.\n")
    for p in vertices:
        out.write("v %.6g %.6g %.6g\n" % p)
    for t in uvs:
        out.write("vt %.6g %.6g\n" % t)
    for n in normals:
        out.write("vn %.6g %.6g %.6g\n" % n)
    for f in faces:
        out.write("f " + " ".join("%d/%d/%d" % (i, i, i) for i in f) + "\n")
