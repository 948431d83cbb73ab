"""The render engine "stylc": F12 and animation renders (render) and the viewport's Rendered mode
(view_update, view_draw), both drawing frame.Frame with Blender's GPU context."""
import traceback

import bpy
import gpu
from gpu_extras.presets import draw_texture_2d

from . import compile as compile_mod
from .frame import OBJECT_STATUS, Frame

# The view transform that leaves the style's colours as stylrun writes them (docs/blender.md).
VIEW_TRANSFORM = "Raw"


def colour_warning(scene):
    """A warning when the scene's colour management (or dithering) changes the style's colours, or None."""
    v = scene.view_settings
    if (
        v.view_transform != VIEW_TRANSFORM
        or v.look != "None"
        or v.exposure != 0
        or v.gamma != 1
        or v.use_curve_mapping
    ):
        return (
            "the view transform is '%s' (look '%s'): Blender changes the style's colours; use '%s', no look, "
            "exposure 0 and gamma 1 to see what stylrun draws" % (v.view_transform, v.look, VIEW_TRANSFORM)
        )
    if scene.render.dither_intensity != 0:
        return (
            "dither %.2f: Blender adds noise of up to 2/255 to 8-bit images; set Post Processing > Dither to 0 "
            "to save what stylrun draws" % scene.render.dither_intensity
        )
    return None


def diagnostics():
    """Every style's last diagnostic, one message per style file."""
    return [(s.path, s.diagnostic) for s in list(compile_mod.STATES.values()) if s.diagnostic]


class StylcRenderEngine(bpy.types.RenderEngine):
    bl_idname = "STYLC"
    bl_label = "stylc"
    bl_use_gpu_context = True
    bl_use_preview = False

    def __init__(self):
        self.frame = None
        # The viewport's last image and what it was drawn for: Blender redraws the viewport for
        # every hover and overlay change, which need no new image.
        self.drawn_key = None
        self.drawn_texture = None

    def _frame(self):
        if self.frame is None:
            self.frame = Frame()
        return self.frame

    def render(self, depsgraph):
        scene = depsgraph.scene
        r = scene.render
        width = max(1, int(r.resolution_x * r.resolution_percentage / 100))
        height = max(1, int(r.resolution_y * r.resolution_percentage / 100))
        camera = scene.camera
        if camera is None:
            self.report({"ERROR"}, "stylc: the scene has no camera")
            return
        view = camera.matrix_world.inverted()
        projection = camera.calc_matrix_camera(
            depsgraph, x=width, y=height, scale_x=r.pixel_aspect_x, scale_y=r.pixel_aspect_y
        )
        # A render's GPU objects are freed here, in its GPU context: freed later, with the engine,
        # they would be freed on a thread without one (Blender aborts: "Couldn't find current GLX
        # or EGL context"), as F12 in Blender's window showed.
        frame = Frame()
        try:
            _, framebuffer = frame.draw(depsgraph, view, projection, width, height)
            with framebuffer.bind():
                pixels = framebuffer.read_color(0, 0, width, height, 4, 0, "FLOAT")
            del framebuffer, _
        except Exception as e:  # a bug of the add-on: said in the render's report, not a bare traceback
            traceback.print_exc()
            self.report({"ERROR"}, "stylc: internal error (the traceback is on the console): %r" % e)
            return
        finally:
            del frame
        pixels.dimensions = (width * height, 4)  # the pass's shape: assigned in C, not per pixel
        result = self.begin_result(0, 0, width, height)
        result.layers[0].passes["Combined"].rect = pixels
        self.end_result(result)
        self._report(scene)

    def _report(self, scene):
        for path, text in diagnostics():
            self.report({"WARNING"}, "stylc: %s" % text.splitlines()[0])
        for name, status in sorted(dict(OBJECT_STATUS).items()):
            if status and not status.startswith("no style"):
                self.report({"WARNING"}, "stylc: object '%s' %s" % (name, status))
        warning = colour_warning(scene)
        if warning:
            self.report({"WARNING"}, "stylc: " + warning)

    def view_update(self, context, depsgraph):
        self.drawn_key = None
        frame = self._frame()
        for update in depsgraph.updates:
            if isinstance(update.id, bpy.types.Object) and update.is_updated_geometry:
                frame.forget_meshes([update.id.original.name])
            elif isinstance(update.id, bpy.types.Mesh):
                frame.forget_meshes()

    def view_draw(self, context, depsgraph):
        region, rv3d = context.region, context.region_data
        width, height = region.width, region.height
        key = (tuple(map(tuple, rv3d.view_matrix)), tuple(map(tuple, rv3d.window_matrix)), width, height)
        if key != self.drawn_key or compile_mod.changed():
            self.drawn_key = key
            try:
                self.drawn_texture, _ = self._frame().draw(
                    depsgraph, rv3d.view_matrix, rv3d.window_matrix, width, height
                )
            except Exception:  # a bug of the add-on: printed once per change, not at every redraw
                traceback.print_exc()
                self.drawn_texture = None
        texture = self.drawn_texture
        if texture is None:
            return
        # The style's values go to the display as they are (no view transform), as stylrun's PNG.
        gpu.state.blend_set("ALPHA_PREMULT")
        draw_texture_2d(texture, (0, 0), width, height)
        gpu.state.blend_set("NONE")
