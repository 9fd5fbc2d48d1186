# A textured turntable, defined once for both renderers: a torus knot with texture coordinates
# and a fine checker texture on a principled material (roughness 0.45), spinning one turn over
# the frames above a grey floor, lit by a constant environment and one two-sided emissive quad.
# The same interface as sphere_row.py (see cycles_side_by_side.sh, which drives both):
#
#   /usr/bin/python3 benchmarks/textured_turntable.py versor-scene DIR [--res W H] [--spp N]
#       writes DIR/principled.json and DIR/lambert.json (the same scene with a diffuse material
#       of the same texture), the meshes and the texture they name
#   blender -b --factory-startup -noaudio -P benchmarks/textured_turntable.py -- cycles DIR \
#       [--res W H] [--spp N] [--threads N]
#       renders the principled scene in Cycles to DIR/cycles.####.exr
#   /usr/bin/python3 benchmarks/textured_turntable.py compare DIR
#       the first frame of each: mean luminance, their difference and the relative MSE
#
# The texture is a 1024 x 1024 checker of 16 tiles a side in eight colours with thin dark lines,
# fine enough that the distant knot needs filtering: Versor filters it by ray cones over a mip
# pyramid, Cycles (without OSL's texture cache) bilinearly at full size.
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import side_by_side_scene as common  # noqa: E402

FRAMES = 24
CAMERA, FOV_DEGREES = (0.0, 0.9, 5.0), 40.0
KNOT_HEIGHT = 0.7
ENVIRONMENT = 0.3
KEY_RADIANCE = (14.0, 13.4, 12.8)
KEY_CENTRE, KEY_SIZE = (-2.5, 3.5, 3.0), 1.6
FLOOR = (0.4, 0.4, 0.42)
MAX_DEPTH = 6
ROUGHNESS = 0.45
# The trefoil of scenes/meshes/make_torus_knot.py, with texture coordinates: u along the curve
# (eight repeats of the texture), v once around the tube.
P, Q, MAJOR, MINOR, TUBE = 2, 3, 1.0, 0.4, 0.16
SEGMENTS, SIDES, U_REPEATS = 360, 24, 8


def curve(t):
    ring = MAJOR + MINOR * math.cos(Q * t)
    return (ring * math.cos(P * t), MINOR * math.sin(Q * t), ring * math.sin(P * t))


def torus_knot():
    """Vertices, normals, uvs and quads; a seam's vertices are doubled to carry both ends' uvs."""
    vertices, normals, uvs = [], [], []
    h = 1e-4
    for i in range(SEGMENTS + 1):
        t = 2 * math.pi * i / SEGMENTS
        centre = curve(t)
        tangent = common.normalized(common.subtract(curve(t + h), curve(t - h)))
        bend = common.subtract(common.subtract(curve(t + h), centre), common.subtract(centre, curve(t - h)))
        binormal = common.normalized(common.cross(tangent, bend))
        normal = common.cross(binormal, tangent)
        for j in range(SIDES + 1):
            a = 2 * math.pi * j / SIDES
            n = tuple(math.cos(a) * nx + math.sin(a) * bx for nx, bx in zip(normal, binormal))
            normals.append(n)
            vertices.append(tuple(c + TUBE * x for c, x in zip(centre, n)))
            uvs.append((U_REPEATS * i / SEGMENTS, j / SIDES))
    row = SIDES + 1
    faces = [(i * row + j, i * row + j + 1, (i + 1) * row + j + 1, (i + 1) * row + j)
             for i in range(SEGMENTS) for j in range(SIDES)]
    return vertices, normals, uvs, faces


def floor_disk(radius=8.0, sides=64):
    """A disk in the xz plane facing +y: a fan about its centre."""
    vertices = [(0.0, 0.0, 0.0)] + [(radius * math.cos(2 * math.pi * k / sides), 0.0,
                                      -radius * math.sin(2 * math.pi * k / sides)) for k in range(sides)]
    return vertices, [(0, 1 + k, 1 + (k + 1) % sides) for k in range(sides)]


def write_texture(path, size=1024, tiles=16):
    import numpy
    import OpenImageIO as oiio

    palette = numpy.array([[0.85, 0.2, 0.15], [0.95, 0.75, 0.2], [0.2, 0.6, 0.3], [0.15, 0.35, 0.8],
                           [0.9, 0.9, 0.85], [0.55, 0.25, 0.6], [0.1, 0.1, 0.12], [0.9, 0.5, 0.7]])
    y, x = numpy.mgrid[0:size, 0:size]
    tile = size // tiles
    colour = palette[((x // tile) * 3 + (y // tile) * 5) % len(palette)]
    line = ((x % tile) == 0) | ((y % tile) == 0)
    colour[line] = 0.05
    pixels = numpy.round(colour * 255).astype(numpy.uint8)  # stored as sRGB-encoded 8-bit
    out = oiio.ImageOutput.create(path)
    out.open(path, oiio.ImageSpec(size, size, 3, "uint8"))
    out.write_image(pixels)
    out.close()


def versor_scene(args):
    common.ensure_directory(args.dir)
    vertices, normals, uvs, faces = torus_knot()
    common.write_obj(os.path.join(args.dir, "knot.obj"), vertices, faces, normals=normals, uvs=uvs)
    floor_vertices, floor_faces = floor_disk()
    common.write_obj(os.path.join(args.dir, "floor.obj"), floor_vertices, floor_faces)
    common.write_obj(os.path.join(args.dir, "key-light.obj"),
                     common.light_quad(KEY_CENTRE, KEY_SIZE, target=(0.0, KNOT_HEIGHT, 0.0)), [(0, 1, 2, 3)])
    write_texture(os.path.join(args.dir, "checker.png"))
    variants = {
        "principled": {"type": "principled", "base_color_texture": "checker.png", "roughness": ROUGHNESS},
        "lambert": {"type": "diffuse", "albedo_texture": "checker.png"},
    }
    for variant, knot_material in variants.items():
        scene = {
            "animation": {"first_frame": 1, "last_frame": FRAMES, "fps": 24},
            "camera": {"position": list(CAMERA), "look_at": [CAMERA[0], CAMERA[1], 0], "fov": FOV_DEGREES},
            "film": {"resolution": list(args.res), "spp": args.spp},
            "output": {"path": f"versor/{variant}.####.exr"},
            "render": {"max_depth": MAX_DEPTH, "seed": 1},
            "materials": {
                "knot": knot_material,
                "floor": {"type": "diffuse", "albedo": list(FLOOR)},
                "key": {"type": "emissive", "radiance": list(KEY_RADIANCE), "two_sided": True},
            },
            "objects": [
                {"name": "floor", "mesh": "floor.obj", "material": "floor"},
                {"name": "knot", "mesh": "knot.obj", "material": "knot", "translation": [0, KNOT_HEIGHT, 0],
                 "spin": {"axis": [0, 1, 0], "turns": 1}},
                {"name": "key light", "mesh": "key-light.obj", "material": "key"},
            ],
            "environment": {"color": [ENVIRONMENT] * 3},
        }
        with open(os.path.join(args.dir, f"{variant}.json"), "w") as f:
            json.dump(scene, f, indent=1)


def cycles(args):
    blender = common.BlenderScene()
    vertices, normals, uvs, faces = torus_knot()
    knot = blender.add_mesh("knot", vertices, faces,
                            blender.principled("knot", {"roughness": ROUGHNESS},
                                               base_color_image=os.path.join(args.dir, "checker.png")),
                            normals=normals, uvs=uvs, location=(0.0, KNOT_HEIGHT, 0.0))
    # Versor's looping spin: frame f turns 360 (f - 1) / FRAMES degrees about +y (Blender's +z).
    scene = blender.scene
    scene.frame_start, scene.frame_end = 1, FRAMES
    for frame, degrees in ((1, 0.0), (FRAMES + 1, 360.0)):
        knot.rotation_euler = (0.0, 0.0, math.radians(degrees))
        knot.keyframe_insert("rotation_euler", frame=frame)
    for fcurve in knot.animation_data.action.fcurves:
        for key in fcurve.keyframe_points:
            key.interpolation = "LINEAR"
    floor_vertices, floor_faces = floor_disk()
    blender.add_mesh("floor", floor_vertices, floor_faces, blender.diffuse("floor", FLOOR))
    blender.add_mesh("key light", common.light_quad(KEY_CENTRE, KEY_SIZE, target=(0.0, KNOT_HEIGHT, 0.0)),
                     [(0, 1, 2, 3)], blender.emitter("key", KEY_RADIANCE))
    blender.camera(CAMERA, FOV_DEGREES)
    blender.constant_world(ENVIRONMENT)
    blender.render(args.res, args.spp, args.threads, MAX_DEPTH, os.path.join(args.dir, "cycles.####"),
                   animation=True)


def compare(args):
    import numpy

    versor = common.read_rgb(os.path.join(args.dir, "versor", "principled.0001.exr"))
    cycles_image = common.read_rgb(os.path.join(args.dir, "cycles.0001.exr"))
    luminance = numpy.array([0.2126, 0.7152, 0.0722])
    a, b = versor @ luminance, cycles_image @ luminance
    relmse = numpy.mean((a - b) ** 2 / (b * b + 1e-2))
    print(f"frame 1, whole image: mean luminance versor {a.mean():.4f}, cycles {b.mean():.4f} "
          f"({100 * (a.mean() / b.mean() - 1):+.1f}%), relMSE {relmse:.4f}")


common.run("textured_turntable.py", FRAMES, (256, 256), 16, versor_scene, cycles, compare)
