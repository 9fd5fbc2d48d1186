#!/usr/bin/env python3
"""Writes the glTF fixtures of the tests (tests/unit/scene/gltf_*_test.cpp, the fuzz seed corpus).

Each file tests one thing; the bad ones are a good file with one defect, named after it. Run from
anywhere: `python3 tests/data/gltf/make_fixtures.py`; the files are committed, so a change here
shows as a change to them.
"""
import base64
import copy
import json
import math
import pathlib
import struct
import zlib

HERE = pathlib.Path(__file__).resolve().parent
FLOAT, UBYTE, USHORT, UINT = 5126, 5121, 5123, 5125


class Builder:
    """A glTF document with one buffer, filled by add(), written as a base64 data URI."""

    def __init__(self):
        self.doc = {"asset": {"version": "2.0", "generator": "Versor tests/data/gltf/make_fixtures.py"},
                    "buffers": [], "bufferViews": [], "accessors": []}
        self.data = bytearray()

    def add(self, fmt, values, component, kind, count, minmax=False):
        while len(self.data) % 4:
            self.data.append(0)
        offset = len(self.data)
        self.data += struct.pack("<" + fmt * len(values), *values)
        self.doc["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": len(self.data) - offset})
        accessor = {"bufferView": len(self.doc["bufferViews"]) - 1, "componentType": component, "count": count,
                    "type": kind}
        if minmax:
            n = len(values) // count
            accessor["min"] = [min(values[i::n]) for i in range(n)]
            accessor["max"] = [max(values[i::n]) for i in range(n)]
        self.doc["accessors"].append(accessor)
        return len(self.doc["accessors"]) - 1

    def floats(self, values, kind, count, minmax=False):
        return self.add("f", values, FLOAT, kind, count, minmax)

    def finish(self):
        doc = copy.deepcopy(self.doc)
        doc["buffers"] = [{"byteLength": len(self.data),
                           "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.data)).decode()}]
        return doc


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def quad(builder):
    """A unit square in the xy plane facing +z, two triangles, indexed."""
    positions = builder.floats([-0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0], "VEC3", 4, minmax=True)
    normals = builder.floats([0, 0, 1] * 4, "VEC3", 4)
    uvs = builder.floats([0, 1, 1, 1, 1, 0, 0, 0], "VEC2", 4)
    indices = builder.add("H", [0, 1, 2, 0, 2, 3], USHORT, "SCALAR", 6)
    return {"attributes": {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs}, "indices": indices,
            "material": 0}


def red_material():
    return {"name": "red", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.1, 0.1, 1], "metallicFactor": 0,
                                                    "roughnessFactor": 0.5}}


def hierarchy():
    """A parent (turned, moved, scaled uniformly) with two children that share one mesh."""
    b = Builder()
    b.doc["meshes"] = [{"name": "square", "primitives": [quad(b)]}]
    b.doc["materials"] = [red_material()]
    s = math.sqrt(0.5)
    b.doc["nodes"] = [
        {"name": "parent", "translation": [1, 2, 3], "rotation": [0, s, 0, s], "scale": [2, 2, 2], "children": [1, 2]},
        {"name": "left", "mesh": 0, "translation": [-1, 0, 0], "rotation": [s, 0, 0, s]},
        {"name": "right", "mesh": 0, "translation": [1, 0, 0], "scale": [1, 3, 1]},
    ]
    b.doc["scenes"] = [{"nodes": [0]}]
    b.doc["scene"] = 0
    return b.finish()


# Rotation keys about random-looking axes, with a negative dot product between keys 1 and 2
# and steps of 179 and 181 degrees about y (the second is the short way round the other side).
def axis_angle(axis, degrees):
    n = math.sqrt(sum(a * a for a in axis))
    h = math.radians(degrees) / 2
    return [f32(axis[0] / n * math.sin(h)), f32(axis[1] / n * math.sin(h)), f32(axis[2] / n * math.sin(h)),
            f32(math.cos(h))]


ROTATION_KEYS = [axis_angle([0.3, 1, -0.2], 10), [-v for v in axis_angle([0.3, 1, -0.2], 60)],
                 axis_angle([1, 0.2, 0.5], 120), axis_angle([0, 1, 0], 0), axis_angle([0, 1, 0], 179),
                 axis_angle([0, 1, 0], 360)]
ROTATION_TIMES = [0.0, 0.5, 1.0, 1.25, 1.5, 2.0]


def animated():
    """One node turning through ROTATION_KEYS (LINEAR), moving in STEPs, scaling LINEARly."""
    b = Builder()
    b.doc["meshes"] = [{"name": "square", "primitives": [quad(b)]}]
    b.doc["materials"] = [red_material()]
    b.doc["nodes"] = [{"name": "spinner", "mesh": 0}]
    b.doc["scenes"] = [{"nodes": [0]}]
    times = b.floats(ROTATION_TIMES, "SCALAR", len(ROTATION_TIMES), minmax=True)
    rotations = b.floats([c for q in ROTATION_KEYS for c in q], "VEC4", len(ROTATION_KEYS))
    step_times = b.floats([0.0, 1.0], "SCALAR", 2, minmax=True)
    steps = b.floats([0, 0, 0, 0, 1, 0], "VEC3", 2)
    scales = b.floats([1, 1, 1, 2, 2, 2], "VEC3", 2)
    b.doc["animations"] = [{"name": "spin", "samplers": [
        {"input": times, "output": rotations, "interpolation": "LINEAR"},
        {"input": step_times, "output": steps, "interpolation": "STEP"},
        {"input": step_times, "output": scales}],
        "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}},
                     {"sampler": 1, "target": {"node": 0, "path": "translation"}},
                     {"sampler": 2, "target": {"node": 0, "path": "scale"}}]}]
    return b.finish()


CUBIC_ROTATION = [[0, 0, 0, 0], [0, 0, 0, 1], [0, 0.5, 0, 0],
                  [0, 0.25, 0, 0], axis_angle([0, 1, 0], 90), [0, 0, 0, 0]]
CUBIC_TRANSLATION = [[0, 0, 0], [0, 0, 0], [1, 0, 0],
                     [0, 1, 0], [1, 1, 1], [0, 0, 0]]


def cubicspline():
    """One node whose rotation (over 1 s) and translation (over 2 s) are CUBICSPLINEs; each key
    is (in-tangent, value, out-tangent)."""
    b = Builder()
    b.doc["meshes"] = [{"name": "square", "primitives": [quad(b)]}]
    b.doc["materials"] = [red_material()]
    b.doc["nodes"] = [{"name": "swinger", "mesh": 0}]
    rotation_times = b.floats([0.0, 1.0], "SCALAR", 2, minmax=True)
    rotations = b.floats([c for q in CUBIC_ROTATION for c in q], "VEC4", 6)
    translation_times = b.floats([0.0, 2.0], "SCALAR", 2, minmax=True)
    translations = b.floats([c for v in CUBIC_TRANSLATION for c in v], "VEC3", 6)
    b.doc["animations"] = [{"samplers": [
        {"input": rotation_times, "output": rotations, "interpolation": "CUBICSPLINE"},
        {"input": translation_times, "output": translations, "interpolation": "CUBICSPLINE"}],
        "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}},
                     {"sampler": 1, "target": {"node": 0, "path": "translation"}}]}]
    return b.finish()


def studio():
    """A square lit by a point, a spot and a sun, seen by a perspective camera: the equivalent of
    studio.json beside it, for the render test."""
    b = Builder()
    b.doc["meshes"] = [{"name": "square", "primitives": [quad(b)]}]
    b.doc["materials"] = [red_material()]
    b.doc["cameras"] = [{"name": "front", "type": "perspective",
                         "perspective": {"yfov": math.radians(40), "aspectRatio": 4 / 3, "znear": 0.01}}]
    b.doc["extensionsUsed"] = ["KHR_lights_punctual"]
    b.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "point", "color": [1, 1, 1], "intensity": 683 * 2},
        {"type": "directional", "color": [1, 0.5, 0.25], "intensity": 683}]}}
    b.doc["nodes"] = [
        {"name": "square", "mesh": 0},
        {"name": "camera", "camera": 0, "translation": [0, 0, 3]},
        {"name": "bulb", "translation": [0.5, 0.5, 1], "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"name": "sun", "extensions": {"KHR_lights_punctual": {"light": 1}}},
    ]
    b.doc["scenes"] = [{"nodes": [0, 1, 2, 3]}]
    return b.finish()


def no_uvs():
    """The square without texture coordinates, which a normal map cannot be read on."""
    b = Builder()
    primitive = quad(b)
    del primitive["attributes"]["TEXCOORD_0"]
    b.doc["meshes"] = [{"name": "square", "primitives": [primitive]}]
    b.doc["materials"] = [red_material()]
    b.doc["nodes"] = [{"name": "square", "mesh": 0}]
    return b.finish()


def orthographic_studio():
    """studio() seen by an orthographic camera 4 wide and 3 tall."""
    doc = studio()
    doc["cameras"] = [{"name": "plan", "type": "orthographic",
                       "orthographic": {"xmag": 2, "ymag": 1.5, "znear": 0.01, "zfar": 100}}]
    return doc


def glb(doc):
    """The document as a GLB: its buffer moved into the binary chunk."""
    doc = copy.deepcopy(doc)
    data = base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1])
    doc["buffers"][0] = {"byteLength": len(data)}
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    data += b"\0" * (-len(data) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + struct.pack("<II", len(data), 0x004E4942) + data
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


def bad_inputs(good):
    """One defect each, named by the file."""
    def edit(change):
        doc = copy.deepcopy(good)
        change(doc)
        return doc

    def set_accessor_count(doc):
        doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]["count"] = 400

    def wrong_type(doc):
        doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]["type"] = "VEC2"

    def cycle(doc):
        doc["nodes"][1]["children"] = [0]
        doc["scenes"][0]["nodes"] = [2]

    def two_parents(doc):
        doc["nodes"][1]["children"] = [2]

    def missing_bin(doc):
        doc["buffers"][0]["uri"] = "missing.bin"

    def short_bin(doc):
        doc["buffers"][0]["uri"] = "short.bin"

    def bad_index(doc):
        doc["meshes"][0]["primitives"][0]["indices"] = 99

    return {
        "bad-accessor-past-buffer.gltf": edit(set_accessor_count),
        "bad-position-type.gltf": edit(wrong_type),
        "bad-cycle.gltf": edit(cycle),
        "bad-two-parents.gltf": edit(two_parents),
        "bad-missing-bin.gltf": edit(missing_bin),
        "bad-short-bin.gltf": edit(short_bin),
        "bad-accessor-index.gltf": edit(bad_index),
    }


def bad_geometry():
    """Defects inside the buffer: an index past the vertices, a NaN position."""
    out = {}
    b = Builder()
    positions = b.floats([0, 0, 0, 1, 0, 0, 0, 1, 0], "VEC3", 3)
    indices = b.add("H", [0, 1, 7], USHORT, "SCALAR", 3)
    b.doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": positions}, "indices": indices}]}]
    b.doc["nodes"] = [{"mesh": 0}]
    out["bad-index-past-vertices.gltf"] = b.finish()
    b = Builder()
    positions = b.floats([0, 0, 0, 1, math.nan, 0, 0, 1, 0], "VEC3", 3)
    b.doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": positions}}]}]
    b.doc["nodes"] = [{"mesh": 0}]
    out["bad-nan-position.gltf"] = b.finish()
    return out


def bad_animations():
    """Defects in an animation: times that go back, a CUBICSPLINE of too few values, a zero key."""
    out = {}
    for name, times, values, interpolation in [
            ("bad-times-decrease.gltf", [0.0, 1.0, 0.5], [0, 0, 0, 1] * 3, "LINEAR"),
            ("bad-cubicspline-count.gltf", [0.0, 1.0], [0, 0, 0, 1] * 2, "CUBICSPLINE"),
            ("bad-zero-quaternion.gltf", [0.0, 1.0], [0, 0, 0, 1, 0, 0, 0, 0], "LINEAR")]:
        b = Builder()
        b.doc["meshes"] = [{"primitives": [quad(b)]}]
        b.doc["materials"] = [red_material()]
        b.doc["nodes"] = [{"mesh": 0}]
        t = b.floats(times, "SCALAR", len(times))
        v = b.floats(values, "VEC4", len(values) // 4)
        b.doc["animations"] = [{"samplers": [{"input": t, "output": v, "interpolation": interpolation}],
                                "channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}}]}]
        out[name] = b.finish()
    return out


# quad() as an OBJ, for the scene file that must render as studio.gltf does: the same vertices in
# the same order (v flipped, as Versor's v runs up the image), the same two triangles.
SQUARE_OBJ = """# quad() of make_fixtures.py
v -0.5 -0.5 0
v 0.5 -0.5 0
v 0.5 0.5 0
v -0.5 0.5 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
f 1/1/1 2/2/1 3/3/1
f 1/1/1 3/3/1 4/4/1
"""


def png(width, height, rgba_rows):
    """An 8-bit RGBA PNG of the given rows (top row first), written by hand: no imaging library."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = b"".join(b"\0" + bytes(row) for row in rgba_rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


# A 2x2 texture: top row red, green; bottom row blue, half-transparent white.
TEXTURE_ROWS = [[255, 0, 0, 255, 0, 255, 0, 255], [0, 0, 255, 255, 255, 255, 255, 128]]


def textured():
    """The square with an embedded PNG as its base colour, tinted by a factor, clamped, and moved
    by KHR_texture_transform; and a normal map, to make tangents."""
    b = Builder()
    b.doc["meshes"] = [{"name": "square", "primitives": [quad(b)]}]
    image = base64.b64encode(png(2, 2, TEXTURE_ROWS)).decode()
    b.doc["images"] = [{"uri": "data:image/png;base64," + image}]
    b.doc["samplers"] = [{"wrapS": 33071, "wrapT": 33648, "minFilter": 9728}]
    b.doc["textures"] = [{"source": 0, "sampler": 0}]
    b.doc["extensionsUsed"] = ["KHR_texture_transform"]
    b.doc["materials"] = [{"name": "tinted", "alphaMode": "BLEND", "pbrMetallicRoughness": {
        "baseColorFactor": [0.5, 1, 1, 0.8],
        "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform": {"offset": [0.5, 0], "scale": [2, 2]}}},
        "metallicFactor": 0},
        "normalTexture": {"index": 0, "scale": 0.5}}]
    b.doc["nodes"] = [{"name": "square", "mesh": 0}]
    return b.finish()


def coloured(colours, component=FLOAT, kind="VEC4", material=None):
    """studio() with COLOR_0 on the square: `colours` per vertex (floats, or the integers of a
    normalized `component`), under white base colour unless `material` says otherwise."""
    doc = studio()
    b = Builder()
    primitive = quad(b)
    n = len(colours) // (4 if kind == "VEC4" else 3)
    if component == FLOAT:
        accessor = b.floats(colours, kind, n)
    else:
        accessor = b.add("B" if component == UBYTE else "H", colours, component, kind, n)
        b.doc["accessors"][accessor]["normalized"] = True
    primitive["attributes"]["COLOR_0"] = accessor
    b.doc["meshes"] = [{"name": "square", "primitives": [primitive]}]
    b.doc["materials"] = [material or {"name": "white", "pbrMetallicRoughness": {
        "baseColorFactor": [1, 1, 1, 1], "metallicFactor": 0, "roughnessFactor": 1}}]
    for key in ("cameras", "extensionsUsed", "extensions", "nodes", "scenes"):
        b.doc[key] = doc[key]
    return b.finish()


# Vertices 0 and 3 (the square's left edge) red, 1 and 2 (its right edge) green.
RED_GREEN = [1, 0, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 1, 0, 0, 1]
# One colour on every vertex, of powers of two, so that it times red_material()'s base colour is
# exact in float: the tinted material of uniform_tint() below.
TINT = [0.5, 1, 0.25]


def uniform_tint():
    """studio()'s square with red_material() tinted by TINT in its base colour factor instead."""
    doc = studio()
    factor = doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"]
    doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = [f * t for f, t in zip(factor, TINT)] + [1]
    return doc


def bad_colours():
    """A COLOR_0 of the wrong type, one with a NaN, one negative."""
    out = {}
    for name, colours in [("bad-color-nan.gltf", [1, 0, 0, 1] * 3 + [math.nan, 0, 0, 1]),
                          ("bad-color-negative.gltf", [1, 0, 0, 1] * 3 + [1, -0.5, 0, 1])]:
        out[name] = coloured(colours)
    doc = coloured(RED_GREEN)
    accessor = doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"]]
    accessor["type"], accessor["count"] = "VEC2", 8
    out["bad-color-type.gltf"] = doc
    return out


def write(name, doc):
    (HERE / name).write_text(json.dumps(doc, indent=1) + "\n")


def main():
    write("hierarchy.gltf", hierarchy())
    write("animated.gltf", animated())
    write("studio.gltf", studio())
    write("cubicspline.gltf", cubicspline())
    write("textured.gltf", textured())
    write("orthographic.gltf", orthographic_studio())
    write("no-uvs.gltf", no_uvs())
    # A flat normal map (every texel the unturned normal), for scene materials put on a glTF.
    (HERE / "flat-normal.png").write_bytes(png(2, 2, [[128, 128, 255, 255] * 2] * 2))
    (HERE / "studio.glb").write_bytes(glb(studio()))
    (HERE / "short.bin").write_bytes(b"\0" * 16)
    (HERE / "square.obj").write_text(SQUARE_OBJ)
    write("colours.gltf", coloured(RED_GREEN))
    write("colours-ubyte.gltf", coloured([255 * c for c in RED_GREEN], UBYTE))
    write("colours-ushort.gltf", coloured([65535 * c for c in RED_GREEN], USHORT))
    write("colours-uniform.gltf", coloured(TINT * 4, kind="VEC3", material=red_material()))
    # Vertex alpha below 1 under a blended material: a warning that it is not applied.
    write("colours-alpha.gltf", coloured([1, 0, 0, 0.5] * 4, material={**red_material(), "alphaMode": "BLEND"}))
    write("colours-uniform-tint.gltf", uniform_tint())
    for name, doc in {**bad_inputs(hierarchy()), **bad_geometry(), **bad_animations(), **bad_colours()}.items():
        write(name, doc)


if __name__ == "__main__":
    main()
