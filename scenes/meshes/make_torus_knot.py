#!/usr/bin/env python3
"""Writes torus_knot.obj beside this script: a (p, q) torus knot swept by a circular tube.

The knot's centre line is ((R + r cos(q t)) cos(p t), r sin(q t), (R + r cos(q t)) sin(p t)),
t in [0, 2 pi), so it winds p times around the y axis and q times through the hole; it lies
flat in the xz plane (y up), centred on the origin. The tube's cross-section is spanned by the
curve's normal and binormal (Frenet frame from finite differences), and the mesh is a closed
grid of quads with smooth per-vertex normals (the tube's outward directions), so it is
watertight. Standard library only; deterministic output.

    python3 scenes/meshes/make_torus_knot.py
"""
import math
import pathlib

P, Q = 2, 3                  # a trefoil
MAJOR, MINOR = 1.0, 0.4      # R, r of the torus the knot lies on
TUBE = 0.16                  # tube radius
SEGMENTS, SIDES = 180, 12    # along the curve, around the tube


def curve(t):
    ring = MAJOR + MINOR * math.cos(Q * t)
    return (ring * math.cos(P * t), MINOR * math.sin(Q * t), ring * math.sin(P * t))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normalize(a):
    n = math.sqrt(sum(x * x for x in a))
    return tuple(x / n for x in a)


def main():
    lines = [f"# ({P}, {Q}) torus knot: R {MAJOR}, r {MINOR}, tube {TUBE}, {SEGMENTS} x {SIDES} quads;",
             "# written by make_torus_knot.py", "o torus_knot"]
    positions, normals = [], []
    h = 1e-4
    for i in range(SEGMENTS):
        t = 2 * math.pi * i / SEGMENTS
        centre = curve(t)
        tangent = normalize(sub(curve(t + h), curve(t - h)))
        # The second difference points into the bend; it never vanishes on this knot.
        bend = sub(sub(curve(t + h), centre), sub(centre, curve(t - h)))
        binormal = normalize(cross(tangent, bend))
        normal = cross(binormal, tangent)
        for j in range(SIDES):
            a = 2 * math.pi * j / SIDES
            n = tuple(math.cos(a) * nx + math.sin(a) * bx for nx, bx in zip(normal, binormal))
            normals.append(n)
            positions.append(tuple(c + TUBE * x for c, x in zip(centre, n)))
    lines += [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in positions]
    lines += [f"vn {x:.4f} {y:.4f} {z:.4f}" for x, y, z in normals]
    for i in range(SEGMENTS):
        for j in range(SIDES):
            # Counter-clockwise seen from outside: along the side circle, then along the curve.
            a = i * SIDES + j
            b = i * SIDES + (j + 1) % SIDES
            c = ((i + 1) % SEGMENTS) * SIDES + (j + 1) % SIDES
            d = ((i + 1) % SEGMENTS) * SIDES + j
            lines.append("f " + " ".join(f"{k + 1}//{k + 1}" for k in (a, b, c, d)))
    out = pathlib.Path(__file__).with_name("torus_knot.obj")
    out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
