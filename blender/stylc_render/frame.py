"""One frame: every object whose material names a style, each drawn by its style's passes, then
composited by depth into one premultiplied RGBA image (what Blender's render result holds).

Each object's style sees only that object (its G-buffer, contours and glow are its own); the
composite keeps the nearest surface per pixel and lays a glow beyond a silhouette (`extend`)
behind every surface.
"""
import array
import os

import bpy
import gpu

from . import compile as compile_mod
from . import lights as lights_mod
from . import mesh as mesh_mod
from .manifest import Refusal, mesh_needs
from .passes import StyleRunner

_COMPOSITE_VERTEX = "in vec2 in_corner;\nvoid main() { gl_Position = vec4(in_corner, 0.0, 1.0); }\n"
_COMPOSITE_FRAGMENT = """
uniform sampler2D stylgl_color;
uniform sampler2D stylgl_depth;
out vec4 out_color;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 c = texelFetch(stylgl_color, p, 0);
  if (c.a <= 0.0) discard;
  gl_FragDepth = texelFetch(stylgl_depth, p, 0).r;
  out_color = vec4(c.rgb * c.a, c.a);
}
"""

# Why each object was not drawn in the last frame ({object name: message}), for the UI.
OBJECT_STATUS = {}


def style_path(obj):
    """The absolute path of the style the object's first styled material names, or None."""
    for slot in getattr(obj, "material_slots", ()):
        mat = slot.material
        settings = getattr(mat, "stylc", None) if mat else None
        if settings and settings.style_path:
            return bpy.path.abspath(settings.style_path, library=mat.library)
    return None


def _stylc_path():
    addon = bpy.context.preferences.addons.get(__package__)
    return compile_mod.find_stylc(addon.preferences.stylc_path if addon else "")


def _atlas_pixels(compiled):
    """The atlas's texels, row 0 of the file first, as floats (None when the style has no atlas).

    Read with pypng (Debian's python3-png): Blender refuses to load images into bpy.data while
    the viewport draws."""
    a = compiled.manifest.get("atlas")
    if not a:
        return None
    if getattr(compiled, "atlas_pixels", None) is None:
        if not a["file"].endswith(".png"):
            raise Refusal(
                "the atlas is '%s': the add-on reads PNG atlases (atlas_format unorm8 or unorm16)" % a["file"]
            )
        try:
            import png
        except ImportError:
            raise Refusal(
                "reading the atlas needs pypng in Blender's Python (Debian: apt-get install python3-png)"
            )
        try:
            w, h, rows, info = png.Reader(filename=os.path.join(compiled.folder, a["file"])).asRGBA()
            scale = 1.0 / ((1 << info["bitdepth"]) - 1)
            pixels = array.array("f", (v * scale for row in rows for v in row))
        except (png.Error, OSError) as e:
            raise Refusal("the atlas cannot be read: %s" % e)
        if (w, h) != (a["width"], a["height"]) or len(pixels) != w * h * 4:
            raise Refusal("the atlas is %dx%d, the manifest says %dx%d" % (w, h, a["width"], a["height"]))
        compiled.atlas_pixels = pixels
    return compiled.atlas_pixels


class Frame:
    """The GPU objects of one engine instance (Blender's batches and framebuffers belong to the GPU
    context that made them, and a render and a viewport each have their own)."""

    def __init__(self):
        self.runners = {}  # style path: (generation, width, height, StyleRunner)
        self.meshes = {}  # object name: (needs, MeshData)
        self.batches = {}  # object name: (runner, batches)
        self.composite = {}

    def forget_meshes(self, names=None):
        for cache in (self.meshes, self.batches):
            for n in list(cache) if names is None else names:
                cache.pop(n, None)

    def _runner(self, path, compiled, width, height):
        cached = self.runners.get(path)
        if cached and cached[:3] == (compiled.generation, width, height):
            return cached[3]
        runner = StyleRunner(compiled, width, height, _atlas_pixels(compiled))
        self.runners[path] = (compiled.generation, width, height, runner)
        return runner

    def _composite_objects(self, width, height):
        _composite = self.composite
        if _composite.get("size") != (width, height):
            shader = gpu.types.GPUShader(_COMPOSITE_VERTEX, _COMPOSITE_FRAGMENT)
            vbo = gpu.types.GPUVertBuf(shader.format_calc(), 3)
            vbo.attr_fill("in_corner", ((-1, -1), (3, -1), (-1, 3)))
            color = gpu.types.GPUTexture((width, height), format="RGBA32F")
            depth = gpu.types.GPUTexture((width, height), format="DEPTH_COMPONENT32F")
            _composite.update(
                size=(width, height),
                shader=shader,
                batch=gpu.types.GPUBatch(type="TRIS", buf=vbo),
                color=color,
                framebuffer=gpu.types.GPUFrameBuffer(depth_slot=depth, color_slots=(color,)),
            )
        return _composite

    def draw(self, depsgraph, view, projection, width, height):
        """Draws the frame; returns (the composite's colour texture, its framebuffer)."""
        stylc = _stylc_path()
        suns = lights_mod.sun_lamps(depsgraph)
        view_uniform = lights_mod.view_uniform(projection)
        OBJECT_STATUS.clear()
        jobs = []
        for inst in depsgraph.object_instances:
            obj = inst.object
            if obj.type != "MESH":
                continue
            name = obj.original.name if obj.original else obj.name
            path = style_path(obj)
            if not path:
                OBJECT_STATUS[name] = "no style: its material names no style file"
                continue
            state = compile_mod.refresh(path, stylc)
            if state.good is None:
                OBJECT_STATUS[name] = (
                    "not drawn: %s" % (state.diagnostic or "no style compiled").splitlines()[0]
                )
                continue
            try:
                runner = self._runner(path, state.good, width, height)
                needs = mesh_needs(state.good.manifest)
                cached = self.meshes.get(name)
                if not cached or cached[0] != needs:
                    cached = (needs, mesh_mod.read(obj, needs))
                    self.meshes[name] = cached
                    self.batches.pop(name, None)
                batches = self.batches.get(name)
                if not batches or batches[0] is not runner:
                    batches = (runner, runner.mesh_batches(cached[1]))
                    self.batches[name] = batches
            except Refusal as e:
                OBJECT_STATUS[name] = "refused: %s" % e
                continue
            model = inst.matrix_world.copy()
            depth = -(view @ model.translation).z
            jobs.append((depth, name, runner, batches[1], model, state.good.manifest, cached[1].sphere))
        target = self._composite_objects(width, height)
        with target["framebuffer"].bind():
            target["framebuffer"].clear(color=(0.0, 0.0, 0.0, 0.0), depth=1.0)
        # Far to near, so that a glow beyond a silhouette blends over what lies behind it.
        for depth, name, runner, batches, model, manifest, sphere in sorted(jobs, key=lambda j: -j[0]):
            view_lights = lights_mod.view_lights(manifest, view, suns)
            runner.render(batches, model, view, projection, view_lights, view_uniform, sphere)
            fb = target["framebuffer"]
            with fb.bind():
                gpu.state.depth_test_set("LESS_EQUAL")
                gpu.state.depth_mask_set(True)
                gpu.state.blend_set("ALPHA_PREMULT")
                shader = target["shader"]
                shader.bind()
                shader.uniform_sampler("stylgl_color", runner.color)
                shader.uniform_sampler("stylgl_depth", runner.depth)
                target["batch"].draw(shader)
                gpu.state.blend_set("NONE")
                gpu.state.depth_test_set("NONE")
            OBJECT_STATUS[name] = None
        return target["color"], target["framebuffer"]
