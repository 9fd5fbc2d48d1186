#!/usr/bin/env python3
"""Writes seeds for fuzz_gltf that reach what the test fixtures (tests/data/gltf/) leave out, so
the fuzzer starts inside those readers instead of having to invent their JSON: textures from a
PNG data URI with a sampler and KHR_texture_transform, every KHR_materials extension the loader
reads, a sparse accessor, strips, fans and byte texture coordinates, a CUBICSPLINE animation, a
spot light. Called by make_corpus.sh: `make_gltf_seeds.py OUT_DIR`.
"""
import base64
import json
import pathlib
import struct
import sys
import zlib

sys.dont_write_bytecode = True  # no __pycache__ in the source tree

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "tests/data/gltf"))
import make_fixtures  # noqa: E402  (its Builder, quad() and glb())
from make_fixtures import FLOAT, UBYTE, USHORT, Builder, quad  # noqa: E402


def png(width, height, channels, bits):
    """A tiny PNG of gray levels (colour type 0, 4 or 2, 6 by channel count), unfiltered rows."""
    colour_type = {1: 0, 2: 4, 3: 2, 4: 6}[channels]
    row = bytes(range(width * channels * bits // 8))
    raw = b"".join(b"\0" + row for _ in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", width, height, bits, colour_type, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def data_uri(mime, data):
    return f"data:{mime};base64," + base64.b64encode(data).decode()


def textured():
    b = Builder()
    strip = quad(b)
    strip["mode"] = 5
    del strip["indices"]
    fan = dict(quad(b), mode=6, material=1)
    fan["attributes"]["TEXCOORD_0"] = b.add("B", [0, 255, 255, 255, 255, 0, 0, 0], UBYTE, "VEC2", 4)
    b.doc["accessors"][fan["attributes"]["TEXCOORD_0"]]["normalized"] = True
    # POSITION with two vertices replaced sparsely.
    sparse_indices = b.add("H", [1, 3], USHORT, "SCALAR", 2)
    sparse_values = b.floats([0.6, -0.6, 0, -0.6, 0.6, 0], "VEC3", 2)
    dense = b.doc["accessors"][fan["attributes"]["POSITION"]]
    fan["attributes"]["POSITION"] = len(b.doc["accessors"])
    b.doc["accessors"].append({
        "bufferView": dense["bufferView"], "componentType": FLOAT,
        "count": 4, "type": "VEC3", "sparse": {
            "count": 2,
            "indices": {"bufferView": b.doc["accessors"][sparse_indices]["bufferView"], "componentType": USHORT},
            "values": {"bufferView": b.doc["accessors"][sparse_values]["bufferView"]}}})
    b.doc["meshes"] = [{"name": "strip and fan", "primitives": [strip, fan]}]
    b.doc["images"] = [{"uri": data_uri("image/png", png(2, 2, 3, 8))},
                       {"uri": data_uri("image/png", png(2, 1, 4, 16))},
                       {"uri": data_uri("image/png", png(1, 2, 1, 8))}]
    b.doc["samplers"] = [{"magFilter": 9728, "minFilter": 9728, "wrapS": 33071, "wrapT": 33648}, {"minFilter": 9729}]
    b.doc["textures"] = [{"source": 0, "sampler": 0}, {"source": 1, "sampler": 1}, {"source": 2}]
    transform = {"KHR_texture_transform": {"offset": [0.5, 0], "rotation": 0.3, "scale": [2, 2]}}
    b.doc["extensionsUsed"] = ["KHR_texture_transform", "KHR_materials_clearcoat", "KHR_materials_emissive_strength",
                               "KHR_materials_ior", "KHR_materials_specular", "KHR_materials_transmission",
                               "KHR_materials_unlit", "KHR_lights_punctual"]
    b.doc["materials"] = [
        {"name": "everything", "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": True,
         "pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "extensions": transform},
                                  "metallicRoughnessTexture": {"index": 2}, "metallicFactor": 0.5},
         "normalTexture": {"index": 1, "scale": 0.5}, "occlusionTexture": {"index": 2},
         "emissiveTexture": {"index": 0}, "emissiveFactor": [1, 0.5, 0],
         "extensions": {
             "KHR_materials_emissive_strength": {"emissiveStrength": 4},
             "KHR_materials_clearcoat": {"clearcoatFactor": 0.5, "clearcoatRoughnessFactor": 0.2,
                                         "clearcoatTexture": {"index": 2}},
             "KHR_materials_ior": {"ior": 1.4},
             "KHR_materials_specular": {"specularFactor": 0.7, "specularColorFactor": [1, 0.9, 0.8]},
             "KHR_materials_transmission": {"transmissionFactor": 0.6}}},
        {"name": "flat", "alphaMode": "BLEND", "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 0.6, 0.5]},
         "extensions": {"KHR_materials_unlit": {}}}]
    b.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "spot", "color": [1, 1, 1], "intensity": 100, "range": 10,
         "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}}]}}
    times = b.floats([0.0, 1.0], "SCALAR", 2, minmax=True)
    # CUBICSPLINE: in-tangent, value, out-tangent per key.
    cubic = b.floats([0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0], "VEC3", 6)
    b.doc["animations"] = [{"name": "slide", "samplers": [{"input": times, "output": cubic,
                                                           "interpolation": "CUBICSPLINE"}],
                            "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]}]
    b.doc["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1, "zfar": 100}}]
    b.doc["nodes"] = [{"name": "model", "mesh": 0, "scale": [1, 2, 1]},
                      {"name": "camera", "camera": 0, "translation": [0, 0, 4]},
                      {"name": "spot", "rotation": [0, 0, 0, 1], "translation": [0, 2, 2],
                       "extensions": {"KHR_lights_punctual": {"light": 0}}},
                      {"name": "copy", "mesh": 0, "matrix": [0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1]}]
    b.doc["scenes"] = [{"name": "main", "nodes": [0, 1, 2, 3]}]
    b.doc["scene"] = 0
    return b.finish()


def main():
    out = pathlib.Path(sys.argv[1])
    doc = textured()
    (out / "seed-textured.gltf").write_text(json.dumps(doc, indent=1) + "\n")
    (out / "seed-textured.glb").write_bytes(make_fixtures.glb(doc))


if __name__ == "__main__":
    main()
