"""Parametrization and behavior views: `stylrun --debug-views` on the active object, loaded as
Blender images ("stylc view: NAME") that any Image Editor shows.

stylrun draws the object's evaluated mesh (exported as OBJ in style space), seen from the scene
camera's direction (stylrun frames the object itself), with the sun lamps bound to the style's
lights, so each view is the parametrization or behavior of the style the render draws.
"""
import math
import os
import shutil
import subprocess
import tempfile

import bpy
from mathutils import Vector

from . import compile as compile_mod
from . import lights as lights_mod
from .frame import style_path

IMAGE_PREFIX = "stylc view: "
# stylrun's views are drawn at the render's size, at most this many pixels a side.
MAX_SIZE = 1024
TIMEOUT_S = 120
# {object name: [image names]} of the last views, for the panel.
LAST_VIEWS = {}


def _az_el(direction):
    """stylrun's azimuth and elevation (degrees) of a style-space direction."""
    d = direction.normalized()
    return math.degrees(math.atan2(d.x, d.z)), math.degrees(math.asin(max(-1.0, min(1.0, d.y))))


def _export(context, obj, path):
    """The object as OBJ in style space (Y up): Blender's exporter, forward -Z and up Y."""
    view_layer = context.view_layer
    selected = [o for o in view_layer.objects if o.select_get()]
    active = view_layer.objects.active
    try:
        for o in selected:
            o.select_set(False)
        obj.select_set(True)
        view_layer.objects.active = obj
        bpy.ops.wm.obj_export(
            filepath=path,
            export_selected_objects=True,
            export_materials=False,
            export_uv=False,
            forward_axis="NEGATIVE_Z",
            up_axis="Y",
            apply_modifiers=True,
        )
    finally:
        obj.select_set(False)
        for o in selected:
            o.select_set(True)
        view_layer.objects.active = active


class STYLC_OT_debug_views(bpy.types.Operator):
    """Draw the active object's parametrizations and layer behaviors with stylrun, as images"""

    bl_idname = "stylc.debug_views"
    bl_label = "Parametrization and Behavior Views"

    def execute(self, context):
        obj = context.active_object
        path = style_path(obj) if obj else None
        if not path:
            self.report({"ERROR"}, "stylc: the active object's material names no style file")
            return {"CANCELLED"}
        addon = context.preferences.addons.get(__package__)
        stylrun = compile_mod.find_tool("stylrun", addon.preferences.stylc_path if addon else "")
        if not stylrun:
            self.report({"ERROR"}, "stylc: stylrun not found (beside stylc, $STYLRUN or PATH)")
            return {"CANCELLED"}
        scene = context.scene
        r = scene.render
        w = max(16, min(MAX_SIZE, int(r.resolution_x * r.resolution_percentage / 100)))
        h = max(16, min(MAX_SIZE, int(r.resolution_y * r.resolution_percentage / 100)))
        folder = tempfile.mkdtemp(prefix="stylc-views-")
        try:
            mesh_path = os.path.join(folder, "object.obj")
            _export(context, obj, mesh_path)
            command = [
                stylrun,
                path,
                "--mesh",
                mesh_path,
                "--size",
                "%dx%d" % (w, h),
                "--debug-views",
                os.path.join(folder, "views"),
                "-o",
                os.path.join(folder, "style.png"),
            ]
            if scene.camera:
                centre = sum((obj.matrix_world @ Vector(c) for c in obj.bound_box), Vector()) / 8
                toward = lights_mod.STYLE_FROM_BLENDER @ (scene.camera.matrix_world.translation - centre)
                command += ["--camera", "%.4f,%.4f" % _az_el(toward)]
            state = compile_mod.refresh(
                path, compile_mod.find_stylc(addon.preferences.stylc_path if addon else "")
            )
            uniforms = (state.good.manifest.get("uniforms") or {}) if state.good else {}
            style_lights = {m["light"] for m in uniforms.get("members", []) if m["semantic"] == "light"}
            for name, (toward, _) in lights_mod.sun_lamps(context.evaluated_depsgraph_get()).items():
                if name not in style_lights:
                    continue
                command += [
                    "--light",
                    "%s=%.4f,%.4f" % ((name,) + _az_el(lights_mod.STYLE_FROM_BLENDER @ toward)),
                ]
            try:
                run = subprocess.run(command, capture_output=True, text=True, timeout=TIMEOUT_S)
            except subprocess.TimeoutExpired:
                self.report({"ERROR"}, "stylc: stylrun took over %d s; stopped" % TIMEOUT_S)
                return {"CANCELLED"}
            if run.returncode != 0:
                message = (
                    run.stderr or run.stdout or "stylrun exited with status %d" % run.returncode
                ).strip()
                self.report({"ERROR"}, "stylc: stylrun: %s" % message.splitlines()[0])
                return {"CANCELLED"}
            names = []
            for file in sorted(os.listdir(os.path.join(folder, "views"))):
                if not file.endswith(".png"):
                    continue
                name = IMAGE_PREFIX + file[:-4]
                old = bpy.data.images.get(name)
                if old:
                    bpy.data.images.remove(old)
                image = bpy.data.images.load(os.path.join(folder, "views", file), check_existing=False)
                image.name = name
                image.colorspace_settings.name = "Non-Color"
                image.pack()  # the temporary folder goes away
                names.append(image.name)
            LAST_VIEWS[obj.name] = names
            self.report(
                {"INFO"}, "stylc: %d views of '%s' (images '%s...')" % (len(names), obj.name, IMAGE_PREFIX)
            )
            return {"FINISHED"}
        finally:
            shutil.rmtree(folder, ignore_errors=True)
