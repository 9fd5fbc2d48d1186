# What the side-by-side benchmarks with Cycles share (sphere_row.py, textured_turntable.py):
# meshes written once as OBJ for both renderers, the key light, and the Blender side of a scene
# (meshes with exact normals and uvs, node materials, camera, constant world, unbiased Cycles
# settings). Coordinates are Versor's, y up; Blender's are (x, -z, y) of them.
import math
import os
import sys
import time


def command_line():
    """The script's own arguments: after Blender's "--", or all of them under plain python."""
    return sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]


def normalized(v):
    n = math.sqrt(sum(x * x for x in v))
    return tuple(x / n for x in v)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def subtract(a, b):
    return tuple(x - y for x, y in zip(a, b))


def light_quad(centre, size, target=(0.0, 0.0, 0.0)):
    """A size x size quad at `centre` facing `target`, wound counter-clockwise seen from its front."""
    towards = normalized(subtract(target, centre))
    side = normalized((towards[2], 0.0, -towards[0]))  # horizontal, perpendicular to `towards`
    up = cross(side, towards)
    h = size / 2
    corners = [tuple(c + h * (su * s + uu * u) for c, s, u in zip(centre, side, up))
               for su, uu in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
    normal = cross(subtract(corners[1], corners[0]), subtract(corners[2], corners[0]))
    if sum(n * t for n, t in zip(normal, towards)) < 0:
        corners.reverse()  # the front (the normal's side, which emits) must face the target
    return corners


def write_obj(path, vertices, faces, normals=None, uvs=None):
    """Faces index vertices, and normals and uvs alike (one index per corner for all three)."""
    with open(path, "w") as f:
        for v in vertices:
            f.write("v %.9g %.9g %.9g\n" % v)
        for n in normals or []:
            f.write("vn %.9g %.9g %.9g\n" % n)
        for t in uvs or []:
            f.write("vt %.9g %.9g\n" % t)
        for face in faces:
            if normals and uvs:
                corners = ("%d/%d/%d" % (i + 1, i + 1, i + 1) for i in face)
            elif normals:
                corners = ("%d//%d" % (i + 1, i + 1) for i in face)
            else:
                corners = (str(i + 1) for i in face)
            f.write("f " + " ".join(corners) + "\n")


def read_rgb(path):
    """The first three channels of an image, as a float64 numpy array (height, width, 3)."""
    import numpy
    import OpenImageIO as oiio

    image = oiio.ImageInput.open(path)
    if image is None:
        sys.exit(f"cannot read {path}: {oiio.geterror()}")
    pixels = image.read_image(0, 0, 0, 3, "float")
    image.close()
    return numpy.asarray(pixels, dtype=numpy.float64)


def to_blender(p):
    return (p[0], -p[2], p[1])


class BlenderScene:
    """The Cycles side: an empty factory scene that these methods fill."""

    def __init__(self):
        import bpy

        self.bpy = bpy
        self.scene = bpy.context.scene
        for ob in list(bpy.data.objects):
            bpy.data.objects.remove(ob, do_unlink=True)

    def add_mesh(self, name, vertices, faces, material, normals=None, uvs=None, location=(0, 0, 0), scale=1.0):
        """A mesh whose corners take the normals and uvs of their vertex (exact, not Blender's own)."""
        me = self.bpy.data.meshes.new(name)
        me.from_pydata([to_blender(v) for v in vertices], [], faces)
        me.update()
        if uvs:
            layer = me.uv_layers.new(name="uv")
            for loop in me.loops:
                layer.data[loop.index].uv = uvs[loop.vertex_index]
        if normals:
            me.polygons.foreach_set("use_smooth", [True] * len(me.polygons))
            me.use_auto_smooth = True
            me.normals_split_custom_set_from_vertices([to_blender(n) for n in normals])
        me.materials.append(material)
        ob = self.bpy.data.objects.new(name, me)
        ob.location = to_blender(location)
        ob.scale = (scale, scale, scale)
        self.scene.collection.objects.link(ob)
        return ob

    def node_material(self, name):
        """An empty node material: (material, node tree, output node)."""
        m = self.bpy.data.materials.new(name)
        m.use_nodes = True
        nt = m.node_tree
        for n in list(nt.nodes):
            nt.nodes.remove(n)
        return m, nt, nt.nodes.new("ShaderNodeOutputMaterial")

    def emitter(self, name, radiance):
        m, nt, out = self.node_material(name)
        emission = nt.nodes.new("ShaderNodeEmission")
        s = max(radiance)
        emission.inputs["Color"].default_value = tuple(x / s for x in radiance) + (1.0,)
        emission.inputs["Strength"].default_value = s  # radiance = Color * Strength
        nt.links.new(emission.outputs["Emission"], out.inputs["Surface"])
        return m

    def principled(self, name, p, base_color_image=None):
        """Blender 3.4's Principled BSDF (v1) with glTF's parameters; multiple-scattering GGX."""
        m, nt, out = self.node_material(name)
        bsdf = nt.nodes.new("ShaderNodeBsdfPrincipled")
        bsdf.distribution = "MULTI_GGX"
        bsdf.inputs["Base Color"].default_value = tuple(p.get("base_color", (0.8, 0.8, 0.8))) + (1.0,)
        if base_color_image:
            texture = nt.nodes.new("ShaderNodeTexImage")
            texture.image = self.bpy.data.images.load(base_color_image)
            texture.interpolation = "Linear"
            nt.links.new(texture.outputs["Color"], bsdf.inputs["Base Color"])
        bsdf.inputs["Metallic"].default_value = p.get("metallic", 0.0)
        bsdf.inputs["Roughness"].default_value = p.get("roughness", 0.5)
        # Blender's Specular 0.5 is f0 = 0.08 * 0.5 = 0.04, glTF's ior 1.5.
        bsdf.inputs["Specular"].default_value = 0.5
        bsdf.inputs["IOR"].default_value = 1.5
        bsdf.inputs["Transmission"].default_value = p.get("transmission", 0.0)
        bsdf.inputs["Clearcoat"].default_value = p.get("clearcoat", 0.0)
        bsdf.inputs["Clearcoat Roughness"].default_value = p.get("clearcoat_roughness", 0.0)
        bsdf.inputs["Sheen Tint"].default_value = 0.0
        nt.links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])
        return m

    def diffuse(self, name, rgb):
        m, nt, out = self.node_material(name)
        bsdf = nt.nodes.new("ShaderNodeBsdfDiffuse")
        bsdf.inputs["Color"].default_value = tuple(rgb) + (1.0,)
        bsdf.inputs["Roughness"].default_value = 0.0  # Lambert
        nt.links.new(bsdf.outputs["BSDF"], out.inputs["Surface"])
        return m

    def camera(self, position, fov_degrees):
        """A camera at `position` looking down Versor's -z (Blender's +y), vertical field of view."""
        data = self.bpy.data.cameras.new("camera")
        data.sensor_fit = "VERTICAL"
        data.angle_y = math.radians(fov_degrees)
        data.clip_start = 0.01
        camera = self.bpy.data.objects.new("camera", data)
        camera.location = to_blender(position)
        camera.rotation_euler = (math.radians(90.0), 0.0, 0.0)
        self.scene.collection.objects.link(camera)
        self.scene.camera = camera
        return camera

    def constant_world(self, radiance):
        world = self.bpy.data.worlds.new("constant")
        world.use_nodes = True
        background = world.node_tree.nodes["Background"]
        background.inputs["Color"].default_value = (radiance, radiance, radiance, 1.0)
        background.inputs["Strength"].default_value = 1.0
        self.scene.world = world

    def render(self, resolution, spp, threads, max_depth, out, animation=False):
        """Renders with Versor's meaning of the settings: every kind of bounce up to max_depth, no
        clamping, no adaptive sampling or denoising. Prints the render-only seconds (set-up and
        writing left out, as Versor's "rendered in")."""
        r = self.scene.render
        r.engine = "CYCLES"
        r.resolution_x, r.resolution_y = resolution
        r.resolution_percentage = 100
        r.threads_mode = "FIXED"
        r.threads = threads
        r.image_settings.file_format = "OPEN_EXR"
        r.image_settings.color_depth = "32"
        r.filepath = out
        c = self.scene.cycles
        c.device = "CPU"
        c.samples = spp
        c.use_adaptive_sampling = False
        c.use_denoising = False
        c.max_bounces = c.diffuse_bounces = c.glossy_bounces = c.transmission_bounces = max_depth
        c.sample_clamp_direct = 0.0
        c.sample_clamp_indirect = 0.0
        c.caustics_reflective = c.caustics_refractive = True
        c.blur_glossy = 0.0
        seconds = []
        start = {}
        self.bpy.app.handlers.render_pre.append(lambda *_: start.__setitem__("t", time.perf_counter()))
        self.bpy.app.handlers.render_post.append(lambda *_: seconds.append(time.perf_counter() - start["t"]))
        if animation:
            self.bpy.ops.render.render(animation=True)
        else:
            self.bpy.ops.render.render(write_still=True)
        print("side_by_side_scene.py: cycles rendered in %.3f s (%d frames)" % (sum(seconds), len(seconds)),
              flush=True)


def run(prog, frames, default_res, default_spp, versor_scene, cycles, compare):
    """The command line every scene file takes (cycles_side_by_side.sh drives it): versor-scene
    DIR, cycles DIR, compare DIR, frames; --res W H and --spp N for the first two."""
    import argparse

    parser = argparse.ArgumentParser(prog=prog)
    commands = parser.add_subparsers(dest="command", required=True)
    scene_parser = commands.add_parser("versor-scene")
    cycles_parser = commands.add_parser("cycles")
    cycles_parser.add_argument("--threads", type=int, default=2)
    compare_parser = commands.add_parser("compare")
    commands.add_parser("frames")
    for p in (scene_parser, cycles_parser, compare_parser):
        p.add_argument("dir")
    for p in (scene_parser, cycles_parser):
        p.add_argument("--res", type=int, nargs=2, default=list(default_res))
        p.add_argument("--spp", type=int, default=default_spp)
    args, _unknown = parser.parse_known_args(command_line())  # Blender's own flags too
    if args.command == "frames":
        print(frames)
        return
    {"versor-scene": versor_scene, "cycles": cycles, "compare": compare}[args.command](args)


def ensure_directory(path):
    os.makedirs(path, exist_ok=True)
    return path
