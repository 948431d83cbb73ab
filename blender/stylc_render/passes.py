"""A compiled style's passes drawn with Blender's `gpu` module, as examples/opengl/style_runner.cpp
draws them: the G-buffer the manifest asks for (front faces, then the farthest back faces), the
atlas, the uniform block packed at the manifest's offsets, then every pass in order into
offscreen textures (a shadow pass: the object drawn from its light), each sampler bound by name
to the image its binding's `resource` names.
"""
import array
import math

import gpu
from mathutils import Matrix, Vector

from .lights import STYLE_FROM_BLENDER
from .manifest import Refusal

# The G-buffer's vertex stage: the docs/forward.md varyings from the object's local attributes.
_MESH_VERTEX = """
in vec3 in_position;
in vec3 in_normal;
%(tangent_in)s
%(curvature_in)s
uniform mat4 stylgl_view_projection;
uniform mat4 stylgl_model_view;
uniform mat4 stylgl_normal_matrix;
uniform mat4 stylgl_style_from_local;
out vec3 stylc_normal;
out vec4 stylc_tangent;
out vec3 stylc_model_position;
out vec3 stylc_view_position;
out float stylc_mean_curvature;
void main() {
  gl_Position = stylgl_view_projection * vec4(in_position, 1.0);
  stylc_normal = mat3(stylgl_normal_matrix) * in_normal;
  stylc_tangent = %(tangent)s;
  stylc_model_position = (stylgl_style_from_local * vec4(in_position, 1.0)).xyz;
  stylc_view_position = (stylgl_model_view * vec4(in_position, 1.0)).xyz;
  stylc_mean_curvature = %(curvature)s;
}
"""

_FULLSCREEN_VERTEX = "in vec2 in_corner;\nvoid main() { gl_Position = vec4(in_corner, 0.0, 1.0); }\n"

_GBUFFER_FORMAT = {"normal": "RGBA16F", "tangent": "RGBA16F", "position": "RGBA32F"}


def _gbuffer_fragment(channels):
    s = (
        "in vec3 stylc_normal;\nin vec4 stylc_tangent;\nin vec3 stylc_model_position;\nin vec3 stylc_view_position;\n"
        "in float stylc_mean_curvature;\n"
    )
    body = ""
    for i, c in enumerate(channels):
        scalar = c in ("depth", "back_depth", "mean_curvature")
        s += "layout(location = %d) out %s out_%s;\n" % (i, "float" if scalar else "vec4", c)
        if c == "normal":
            body += "  out_normal = vec4(unit_or(stylc_normal, vec3(0.0, 0.0, 1.0)), 1.0);\n"
        elif c == "tangent":
            body += "  out_tangent = vec4(unit_or(stylc_tangent.xyz, vec3(1.0, 0.0, 0.0)), 1.0);\n"
        elif c == "position":
            body += "  out_position = vec4(stylc_model_position, 1.0);\n"
        elif c == "mean_curvature":
            body += "  out_mean_curvature = stylc_mean_curvature;\n"
        else:
            body += "  out_%s = -stylc_view_position.z;\n" % c
    return (
        s + "vec3 unit_or(vec3 v, vec3 f) { float l = length(v); return l > 1e-20 ? v / l : f; }\n"
        "void main() {\n" + body + "}\n"
    )


def _shader(vertex, fragment, what):
    try:
        return gpu.types.GPUShader(vertex, fragment)
    except Exception as e:  # Blender raises a bare Exception and prints the GLSL log
        raise Refusal("%s does not compile in Blender's OpenGL: %s" % (what, e))


def _set(shader, name, matrix):
    try:
        shader.uniform_float(name, matrix)
    except ValueError:  # the GLSL compiler dropped a uniform this G-buffer does not read
        pass


def _output_format(fmt):
    """A pass output's texture: its own float format, and RGBA32F for the rest (the colour's
    rgba8_unorm included, as the OpenGL client reads it back in floats)."""
    return {"rgba16f": "RGBA16F", "r32f": "R32F"}.get(fmt, "RGBA32F")


def shadow_matrix(toward, sphere):
    """The manifest's `shadow_matrix` (docs/manifest.md) for the unit style-space direction toward
    the light and the object's sphere (centre, 1 / radius), row 1 negated as OpenGL's rows go up
    (the map keeps the faces' winding; the style pass reads the same matrix, so the same texels)."""
    l = Vector(toward).normalized()
    c, r = Vector(sphere[:3]), 1.0 / sphere[3]
    up = Vector((0, 0, 1)) if abs(l.y) > math.cos(math.radians(0.1)) else Vector((0, 1, 0))
    x = up.cross(l).normalized()
    y = x.cross(l)
    return Matrix(
        (
            (*(x / r), -x.dot(c) / r),
            (*(-y / r), y.dot(c) / r),
            (*(-l / (2 * r)), l.dot(c) / (2 * r) + 0.5),
            (0, 0, 0, 1),
        )
    )


class _Pass:
    def __init__(self, name):
        self.name = name
        self.light = None  # a shadow pass's light, drawn from there into a map of its own size
        self.depth = None  # its depth texture
        self.mesh = False
        self.back_faces = False
        self.half = False
        self.shader = None
        self.framebuffer = None
        self.outputs = []  # (resource name, texture)
        self.samplers = []  # (sampler name, resource)
        self.uses_block = False
        self.size = (0, 0)


class StyleRunner:
    """The GPU objects of one compiled style at one image size."""

    def __init__(self, compiled, width, height, atlas_pixels):
        m = compiled.manifest
        self.manifest = m
        self.width, self.height = width, height
        self.passes = []
        self.depth = gpu.types.GPUTexture((width, height), format="DEPTH_COMPONENT32F")
        self.back_depth = None
        self.block = m["uniforms"]["block"] if m.get("uniforms") else None
        self.uniform_floats = array.array("f", bytes(m["uniforms"]["size"])) if self.block else None
        self.atlas = None
        if m.get("atlas"):
            a = m["atlas"]
            self.atlas = gpu.types.GPUTexture(
                (a["width"], a["height"]),
                format="RGBA32F",
                data=gpu.types.Buffer("FLOAT", a["width"] * a["height"] * 4, atlas_pixels),
            )
        corners = array.array("f", [-1, -1, 3, -1, -1, 3])
        front = [c for c in m["gbuffer"] if c != "back_depth"]
        if not front:  # the composite needs the nearest surface's depth
            raise Refusal("the G-buffer has no front-face channel")
        back = [c for c in m["gbuffer"] if c == "back_depth"]
        for channels, is_back in ((front, False), (back, True)):
            if not channels:
                continue
            p = _Pass("gbuffer (back faces)" if is_back else "gbuffer")
            p.mesh, p.back_faces = True, is_back
            p.shader = _shader(self._mesh_vertex(channels), _gbuffer_fragment(channels), p.name)
            outs = [("gbuffer:" + c, _GBUFFER_FORMAT.get(c, "R32F")) for c in channels]
            if is_back:
                self.back_depth = gpu.types.GPUTexture((width, height), format="DEPTH_COMPONENT32F")
            self._make_outputs(p, outs, self.back_depth if is_back else self.depth)
            self.passes.append(p)
        self.fullscreen = None
        for mp in m["passes"]:
            p = _Pass(mp["name"])
            p.half = mp.get("resolution", "full") == "half"
            if mp.get("role") == "shadow":
                p.mesh, p.light = True, mp["light"]
                p.size = tuple(mp["size"])
                p.shader = _shader(self._mesh_vertex([]), compiled.shaders[mp["name"]], "pass '%s'" % p.name)
            else:
                p.shader = _shader(_FULLSCREEN_VERTEX, compiled.shaders[mp["name"]], "pass '%s'" % p.name)
            if self.fullscreen is None and not p.mesh:
                self.fullscreen = self._batch(p.shader, 3, {"in_corner": (corners, 2)})
            for b in m["bindings"]:
                if b["pass"] != mp["name"]:
                    continue
                if b["type"] == "uniform_buffer":
                    p.uses_block = True
                else:
                    p.samplers.append((b["name"], b["resource"]))
            outs = [("pass:" + o["name"], _output_format(o["format"])) for o in mp["outputs"]]
            # Kept on the pass: a framebuffer does not keep its attachments alive, and a freed
            # depth texture leaves the map with whichever face was drawn last.
            p.depth = gpu.types.GPUTexture(p.size, format="DEPTH_COMPONENT32F") if p.light else None
            self._make_outputs(p, outs, p.depth)
            self.passes.append(p)
        self.color = self.passes[-1].outputs[0][1]

    def _mesh_vertex(self, channels):
        tangent = "tangent" in channels
        curvature = "mean_curvature" in channels
        return _MESH_VERTEX % {
            "tangent_in": "in vec4 in_tangent;" if tangent else "",
            "curvature_in": "in float in_mean_curvature;" if curvature else "",
            "tangent": "vec4(mat3(stylgl_model_view) * in_tangent.xyz, in_tangent.w)"
            if tangent
            else "vec4(0.0)",
            "curvature": "in_mean_curvature" if curvature else "0.0",
        }

    def _make_outputs(self, p, outs, depth):
        if p.light:
            w, h = p.size
        else:
            w, h = ((self.width + 1) // 2, (self.height + 1) // 2) if p.half else (self.width, self.height)
        p.size = (w, h)
        for name, fmt in outs:
            p.outputs.append((name, gpu.types.GPUTexture((w, h), format=fmt)))
        p.framebuffer = gpu.types.GPUFrameBuffer(depth_slot=depth, color_slots=tuple(t for _, t in p.outputs))

    @staticmethod
    def _batch(shader, count, attributes):
        vbo = gpu.types.GPUVertBuf(shader.format_calc(), count)
        names = {n for n, _ in shader.attrs_info_get()}
        for name, (values, width) in attributes.items():
            if name in names:  # the GLSL compiler drops an attribute the shader does not read
                vbo.attr_fill(
                    name, memoryview(values).cast("B").cast("f", (count, width)) if width > 1 else values
                )
        return gpu.types.GPUBatch(type="TRIS", buf=vbo)

    def mesh_batches(self, data):
        attributes = {"in_position": (data.position, 3), "in_normal": (data.normal, 3)}
        if data.tangent is not None:
            attributes["in_tangent"] = (data.tangent, 4)
        if data.mean_curvature is not None:
            attributes["in_mean_curvature"] = (data.mean_curvature, 1)
        return {id(p): self._batch(p.shader, data.count, attributes) for p in self.passes if p.mesh}

    def _texture(self, resource):
        if resource == "atlas":
            return self.atlas
        for p in self.passes:
            for name, t in p.outputs:
                if name == resource:
                    return t
        raise Refusal("no pass writes '%s'" % resource)

    def _pack(self, lights, view_uniform, sphere, shadows):
        if not self.block:
            return None
        f = self.uniform_floats
        for member in self.manifest["uniforms"]["members"]:
            semantic = member["semantic"]
            if semantic == "shadow_matrix":  # column-major, as std140 holds a mat4
                s = shadows[member["light"]]
                value = [s[row][col] for col in range(4) for row in range(4)]
            elif semantic == "light":
                d, intensity = lights[member["light"]]
                value = (d[0], d[1], d[2], intensity)
            elif semantic == "view":
                value = view_uniform
            elif semantic == "object":
                value = sphere
            elif semantic == "viewport":
                value = (float(self.width), float(self.height), 0.0, 0.0)
            else:
                value = (float(member["default"]),)
            offset, size = member["offset"], member["size"]
            if offset % 4 or size % 4 or offset + size > len(f) * 4 or size > 4 * len(value):
                raise Refusal("uniform '%s' lies outside the block" % member["name"])
            for k in range(size // 4):
                f[offset // 4 + k] = value[k]
        return gpu.types.GPUUniformBuf(gpu.types.Buffer("FLOAT", len(f), f))

    def render(self, batches, model, view, projection, lights, view_uniform, sphere):
        """Draws one object's style; its colour is self.color, its depth self.depth."""
        model_view = view @ model
        normal_matrix = model_view.to_3x3().inverted_safe().transposed().to_4x4()
        style_from_local = STYLE_FROM_BLENDER.to_4x4()
        # Each light's shadow map is fitted to this object alone, in its style space: the
        # view-space direction back through the model-view's linear part.
        local_from_view = model_view.to_3x3().inverted_safe()
        shadows = {
            p.light: shadow_matrix(STYLE_FROM_BLENDER @ (local_from_view @ lights[p.light][0]), sphere)
            for p in self.passes
            if p.light
        }
        ubo = self._pack(lights, view_uniform, sphere, shadows)
        for p in self.passes:
            with p.framebuffer.bind():
                if p.mesh:
                    p.framebuffer.clear(color=(0.0, 0.0, 0.0, 0.0), depth=0.0 if p.back_faces else 1.0)
                    gpu.state.depth_mask_set(True)
                    gpu.state.depth_test_set("GREATER" if p.back_faces else "LESS")
                    gpu.state.face_culling_set("FRONT" if p.back_faces else "BACK")
                else:
                    p.framebuffer.clear(color=(0.0, 0.0, 0.0, 0.0))
                    gpu.state.depth_test_set("NONE")
                    gpu.state.face_culling_set("NONE")
                gpu.state.blend_set("NONE")
                p.shader.bind()
                if p.uses_block and ubo is not None:
                    p.shader.uniform_block(self.block, ubo)
                for name, resource in p.samplers:
                    p.shader.uniform_sampler(name, self._texture(resource))
                if p.light:  # from the light: its matrix over the style-space position
                    _set(p.shader, "stylgl_view_projection", shadows[p.light] @ style_from_local)
                    _set(p.shader, "stylgl_style_from_local", style_from_local)
                    batches[id(p)].draw(p.shader)
                elif p.mesh:
                    _set(p.shader, "stylgl_view_projection", projection @ model_view)
                    _set(p.shader, "stylgl_model_view", model_view)
                    _set(p.shader, "stylgl_normal_matrix", normal_matrix)
                    _set(p.shader, "stylgl_style_from_local", style_from_local)
                    batches[id(p)].draw(p.shader)
                else:
                    self.fullscreen.draw(p.shader)
        gpu.state.depth_test_set("NONE")
        gpu.state.face_culling_set("NONE")
