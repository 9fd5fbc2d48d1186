#!/usr/bin/env python3
"""Writes mug_z_up.obj beside this script: a mug with a handle, modelled Z-up as CAD tools and
3ds Max export (its base on the z = 0 plane, its opening towards +z, its handle towards +x).

It is the README's example of `versor turntable --up z`: without `--up z` it lies on its side.
The body is a lathe of a profile (outer wall, rounded rim, inner wall, floor) about the z axis;
the handle is a tube bent through 200 degrees in the xz plane, its ends buried in the wall. Smooth
per-vertex normals come from the profile's and the tube's own geometry. Standard library only;
deterministic output.

    python3 scenes/meshes/make_mug.py
"""
import math
import pathlib

RADIUS, HEIGHT = 0.40, 0.95     # outer radius and height of the body
WALL, FLOOR = 0.04, 0.06        # wall and floor thickness
FILLET = 0.06                   # radius of the outer base edge and the inner floor edge
SIDES = 96                      # around the z axis
HANDLE_RADIUS, HANDLE_TUBE = 0.24, 0.045
HANDLE_HEIGHT = 0.50            # the handle's centre above the base
HANDLE_SEGMENTS, HANDLE_SIDES = 48, 12


def arc(centre, radius, start, end, steps):
    """Points and outward normals on a circular arc in the (r, z) plane, angles in degrees."""
    out = []
    for i in range(steps + 1):
        a = math.radians(start + (end - start) * i / steps)
        n = (math.cos(a), math.sin(a))
        out.append(((centre[0] + radius * n[0], centre[1] + radius * n[1]), n))
    return out


def ring_quads(first, rings, sides):
    """The quads between consecutive rings of `sides` vertices each (vertex first + ring * sides
    + j), closed around each ring: (a, b, c, d) runs along a ring, then to the next."""
    faces = []
    for i in range(rings - 1):
        for j in range(sides):
            a = first + i * sides + j
            b = first + i * sides + (j + 1) % sides
            c = first + (i + 1) * sides + (j + 1) % sides
            d = first + (i + 1) * sides + j
            faces.append((a, b, c, d))
    return faces


def profile():
    """(r, z) points with normals, from the base's centre round the outside, over the rim and
    down the inside to the floor's centre; the lathe's surface faces the way the normals point."""
    inner = RADIUS - WALL
    pts = [((0.0, 0.0), (0.0, -1.0))]
    pts += arc((RADIUS - FILLET, FILLET), FILLET, -90, 0, 6)                 # outer base edge
    pts += [((RADIUS, z), (1.0, 0.0)) for z in (0.35, 0.6)]                  # outer wall
    pts += arc((RADIUS - WALL / 2, HEIGHT - WALL / 2), WALL / 2, 0, 180, 8)  # rim
    pts += [((inner, z), (-1.0, 0.0)) for z in (0.6, 0.35)]                  # inner wall
    # Inner floor edge: the surface faces inwards, so the normal points to the fillet's centre.
    for (r, z), (nr, nz) in arc((inner - FILLET, FLOOR + FILLET), FILLET, 0, -90, 6):
        pts.append(((r, z), (-nr, -nz)))
    pts.append(((0.0, FLOOR), (0.0, 1.0)))
    return pts


def lathe(first):
    pts = profile()
    vertices, normals = [], []
    for (r, z), (nr, nz) in pts:
        for j in range(SIDES):
            a = 2 * math.pi * j / SIDES
            c, s = math.cos(a), math.sin(a)
            vertices.append((r * c, r * s, z))
            normals.append((nr * c, nr * s, nz))
    # Counter-clockwise seen from the side the normals face: (angle, then profile) crossed
    # gives the profile's outward side, as the normals are chosen.
    return vertices, normals, ring_quads(first, len(pts), SIDES)


def handle(first):
    vertices, normals = [], []
    centre = (RADIUS - 0.02, 0.0, HANDLE_HEIGHT)
    for i in range(HANDLE_SEGMENTS + 1):
        u = math.radians(-100 + 200 * i / HANDLE_SEGMENTS)
        out = (math.cos(u), 0.0, math.sin(u))       # from the bend's centre to the tube's line
        line = tuple(c + HANDLE_RADIUS * o for c, o in zip(centre, out))
        for j in range(HANDLE_SIDES):
            v = 2 * math.pi * j / HANDLE_SIDES
            n = (math.cos(v) * out[0], math.sin(v), math.cos(v) * out[2])
            normals.append(n)
            vertices.append(tuple(p + HANDLE_TUBE * x for p, x in zip(line, n)))
    return vertices, normals, ring_quads(first, HANDLE_SEGMENTS + 1, HANDLE_SIDES)


def main():
    body_v, body_n, body_f = lathe(0)
    handle_v, handle_n, handle_f = handle(len(body_v))
    lines = ["# A mug, Z-up (base on z = 0, handle towards +x); written by make_mug.py", "o mug"]
    lines += [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in body_v + handle_v]
    lines += [f"vn {x:.4f} {y:.4f} {z:.4f}" for x, y, z in body_n + handle_n]
    for face in body_f + handle_f:
        lines.append("f " + " ".join(f"{k + 1}//{k + 1}" for k in face))
    out = pathlib.Path(__file__).with_name("mug_z_up.obj")
    out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
