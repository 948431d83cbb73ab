"""stylc in Blender: a render engine drawing each object with the style its material names."""
bl_info = {
    "name": "stylc render engine",
    "author": "stylc",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Render Properties > Render Engine > stylc; Material Properties > stylc Style",
    "description": "Draws stylc styles (stylized shading) in the viewport and in renders",
    "category": "Render",
}

import atexit

import bpy

from . import compile as compile_mod
from . import engine, ui

# How often the viewport checks the style files and their images for a saved change.
POLL_S = 0.25


class StylcPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__
    stylc_path: bpy.props.StringProperty(
        name="stylc",
        subtype="FILE_PATH",
        description="The stylc program; empty: $STYLC, then PATH, then the build's bin/ beside the add-on's source",
    )

    def draw(self, context):
        self.layout.prop(self, "stylc_path")
        found = compile_mod.find_stylc(self.stylc_path)
        self.layout.label(
            text="Using %s" % found if found else "stylc not found", icon="CHECKMARK" if found else "ERROR"
        )


def _poll():
    """Redraws the viewports in Rendered mode when a style file or an image it reads changed."""
    if compile_mod.changed():
        for window in getattr(bpy.context.window_manager, "windows", ()):
            for area in window.screen.areas:
                if area.type == "VIEW_3D":
                    area.tag_redraw()
    return POLL_S


def register():
    bpy.utils.register_class(StylcPreferences)
    bpy.utils.register_class(engine.StylcRenderEngine)
    ui.register()
    bpy.app.timers.register(_poll, first_interval=POLL_S, persistent=True)
    atexit.register(compile_mod.forget_all)  # the compiled styles' temporary folders


def unregister():
    if bpy.app.timers.is_registered(_poll):
        bpy.app.timers.unregister(_poll)
    ui.unregister()
    bpy.utils.unregister_class(engine.StylcRenderEngine)
    bpy.utils.unregister_class(StylcPreferences)
    atexit.unregister(compile_mod.forget_all)
    compile_mod.forget_all()
