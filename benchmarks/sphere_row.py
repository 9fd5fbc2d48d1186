# The principled sphere row, defined once for both renderers: Versor's scene file, the same scene
# built in Blender for Cycles, and the per-sphere comparison of the two renders.
#
#   /usr/bin/python3 benchmarks/sphere_row.py versor-scene DIR [--res W H] [--spp N]
#       writes DIR/principled.json and DIR/lambert.json (every sphere diffuse in its base colour)
#       with the meshes they name; they render to DIR/versor/<variant>.exr
#   blender -b --factory-startup -noaudio -P benchmarks/sphere_row.py -- cycles DIR \
#       [--res W H] [--spp N] [--threads N]
#       builds the principled scene from the same numbers in Cycles and renders DIR/cycles.exr
#   /usr/bin/python3 benchmarks/sphere_row.py compare DIR
#       per sphere: the mean luminance of each render over the inner 70% of its disc, their
#       difference and the relative MSE between them
# cycles_side_by_side.sh drives it.
#
# Both renderers get the very same sphere and light meshes (a geodesic sphere with its exact
# normals), so what differs is the shading. The scene is lit by a constant environment and one
# two-sided emissive quad: a constant environment is the same in both without any map convention
# to match, and the quad gives every roughness a highlight that BSDF and light sampling can both
# find (a sun would not: Versor's sun is seen by shading only).
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import side_by_side_scene as common  # noqa: E402

RADIUS = 0.4
COLUMNS = [-2.2, -1.1, 0.0, 1.1, 2.2]
ROW_Y = [1.1, 0.0, -1.1]
CAMERA_Z = 12.0
FOV_DEGREES = 22.0
ENVIRONMENT = 0.5
KEY_RADIANCE = (9.0, 8.6, 8.2)
KEY_CENTRE, KEY_SIZE = (-3.0, 4.0, 6.0), 3.0
MAX_DEPTH = 8
BASE = (0.8, 0.2, 0.08)
GOLD = (1.0, 0.78, 0.34)


def spheres():
    """(name, row, column, glTF parameters) of every sphere, top row first."""
    roughnesses = [0.0, 0.25, 0.5, 0.75, 1.0]
    out = []
    for c, r in enumerate(roughnesses):
        out.append((f"dielectric r{r}", 0, c, {"base_color": BASE, "roughness": r}))
    for c, r in enumerate(roughnesses):
        out.append((f"metal r{r}", 1, c, {"base_color": GOLD, "metallic": 1.0, "roughness": r}))
    out.append(("half metal r0.5", 2, 0, {"base_color": GOLD, "metallic": 0.5, "roughness": 0.5}))
    out.append(("glass r0", 2, 1, {"base_color": (1, 1, 1), "roughness": 0.0, "transmission": 1.0}))
    out.append(("glass r0.3", 2, 2, {"base_color": (1, 1, 1), "roughness": 0.3, "transmission": 1.0}))
    out.append(("clearcoat r0.1 over r0.6", 2, 3,
                {"base_color": BASE, "roughness": 0.6, "clearcoat": 1.0, "clearcoat_roughness": 0.1}))
    out.append(("clearcoat r0.5 over r0.6", 2, 4,
                {"base_color": BASE, "roughness": 0.6, "clearcoat": 1.0, "clearcoat_roughness": 0.5}))
    return out


def centre(row, column):
    return (COLUMNS[column], ROW_Y[row], 0.0)


def geodesic_sphere(subdivisions=4):
    """A unit icosphere: vertices (unit vectors, also the normals) and triangles."""
    t = (1 + math.sqrt(5)) / 2
    vertices = [common.normalized(v) for v in [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t),
                                               (0, 1, t), (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1),
                                               (-t, 0, -1), (-t, 0, 1)]]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
             (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        midpoints = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in midpoints:
                vertices.append(common.normalized(tuple((x + y) / 2 for x, y in zip(vertices[a], vertices[b]))))
                midpoints[key] = len(vertices) - 1
            return midpoints[key]

        faces = [f for a, b, c in faces for f in ((a, midpoint(a, b), midpoint(c, a)),
                                                   (b, midpoint(b, c), midpoint(a, b)),
                                                   (c, midpoint(c, a), midpoint(b, c)),
                                                   (midpoint(a, b), midpoint(b, c), midpoint(c, a)))]
    return vertices, faces


def versor_scene(args):
    common.ensure_directory(args.dir)
    vertices, faces = geodesic_sphere()
    common.write_obj(os.path.join(args.dir, "sphere.obj"), vertices, faces, normals=vertices)
    common.write_obj(os.path.join(args.dir, "key-light.obj"), common.light_quad(KEY_CENTRE, KEY_SIZE), [(0, 1, 2, 3)])
    def principled(parameters):
        return {"type": "principled", **{k: list(v) if isinstance(v, tuple) else v for k, v in parameters.items()}}

    def lambert(parameters):
        return {"type": "diffuse", "albedo": list(parameters["base_color"])}

    for variant, material_of in (("principled", principled), ("lambert", lambert)):
        materials = {"key": {"type": "emissive", "radiance": list(KEY_RADIANCE), "two_sided": True}}
        objects = [{"name": "key light", "mesh": "key-light.obj", "material": "key"}]
        for name, row, column, parameters in spheres():
            materials[name] = material_of(parameters)
            objects.append({"name": name, "mesh": "sphere.obj", "material": name, "scale": RADIUS,
                            "translation": list(centre(row, column))})
        scene = {
            "camera": {"position": [0, 0, CAMERA_Z], "look_at": [0, 0, 0], "fov": FOV_DEGREES},
            "film": {"resolution": list(args.res), "spp": args.spp},
            "output": {"path": f"versor/{variant}.exr"},
            "render": {"max_depth": MAX_DEPTH, "seed": 1},
            "materials": materials,
            "objects": objects,
            "environment": {"color": [ENVIRONMENT] * 3},
        }
        with open(os.path.join(args.dir, f"{variant}.json"), "w") as f:
            json.dump(scene, f, indent=1)


def cycles(args):
    blender = common.BlenderScene()
    blender.add_mesh("key light", common.light_quad(KEY_CENTRE, KEY_SIZE), [(0, 1, 2, 3)],
                     blender.emitter("key", KEY_RADIANCE))
    vertices, faces = geodesic_sphere()
    for name, row, column, parameters in spheres():
        blender.add_mesh(name, vertices, faces, blender.principled(name, parameters), normals=vertices,
                         location=centre(row, column), scale=RADIUS)
    blender.camera((0, 0, CAMERA_Z), FOV_DEGREES)
    blender.constant_world(ENVIRONMENT)
    blender.render(args.res, args.spp, args.threads, MAX_DEPTH, os.path.join(args.dir, "cycles.exr"))


def compare(args):
    import numpy

    versor = common.read_rgb(os.path.join(args.dir, "versor", "principled.exr"))
    cycles_image = common.read_rgb(os.path.join(args.dir, "cycles.exr"))
    if versor.shape != cycles_image.shape:
        sys.exit(f"sphere_row.py: sizes differ: {versor.shape} and {cycles_image.shape}")
    height, width = versor.shape[:2]
    focal = (height / 2) / math.tan(math.radians(FOV_DEGREES) / 2)
    ys, xs = numpy.mgrid[0:height, 0:width]
    luminance = numpy.array([0.2126, 0.7152, 0.0722])
    print(f"{'sphere':26s} {'versor':>8s} {'cycles':>8s} {'diff':>7s} {'relMSE':>8s}   (luminance, inner 70% of each disc)")
    for name, row, column, _ in spheres():
        x, y, z = centre(row, column)
        depth = CAMERA_Z - z
        px, py = width / 2 + focal * x / depth, height / 2 - focal * y / depth
        radius = focal * RADIUS / math.sqrt(depth * depth - RADIUS * RADIUS)
        disc = (xs + 0.5 - px) ** 2 + (ys + 0.5 - py) ** 2 < (0.7 * radius) ** 2
        a, b = versor[disc] @ luminance, cycles_image[disc] @ luminance
        relmse = numpy.mean((a - b) ** 2 / (b * b + 1e-2))
        print(f"{name:26s} {a.mean():8.4f} {b.mean():8.4f} {100 * (a.mean() / b.mean() - 1):+6.1f}% {relmse:8.4f}")


common.run("sphere_row.py", 1, (480, 320), 256, versor_scene, cycles, compare)
