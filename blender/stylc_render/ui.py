"""The material's style file (with a file picker), its diagnostics with line:col, the objects
drawn without a style, and the colour-management check."""
import os
import textwrap

import bpy

from . import compile as compile_mod
from .engine import VIEW_TRANSFORM, colour_warning
from .frame import OBJECT_STATUS
from .views import LAST_VIEWS, STYLC_OT_debug_views

ENGINE = "STYLC"
# Blender's own panels that also serve this engine: material slots, light settings.
_SHARED_PANELS = ("EEVEE_MATERIAL_PT_context_material", "DATA_PT_context_light", "DATA_PT_EEVEE_light")


class StylcMaterialSettings(bpy.types.PropertyGroup):
    style_path: bpy.props.StringProperty(
        name="Style",
        subtype="FILE_PATH",
        description="The stylc style file (.yaml) this material is drawn with; relative paths start at the .blend file",
    )


def _compat(cls, context):
    return context.engine == ENGINE


class STYLC_OT_use_raw_view(bpy.types.Operator):
    """Set the scene's colour management so that Blender shows the style's colours as stylrun does"""

    bl_idname = "stylc.use_raw_view"
    bl_label = "Show the Style's Colours"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        v = context.scene.view_settings
        v.view_transform = VIEW_TRANSFORM
        v.look = "None"
        v.exposure = 0.0
        v.gamma = 1.0
        v.use_curve_mapping = False
        context.scene.render.dither_intensity = 0.0
        return {"FINISHED"}


def _draw_diagnostic(layout, state, width):
    """stylc's messages, each as "line:col: error: ...", wrapped to the panel's width in pixels
    (no folder, no caret lines: the panel is narrow and its font proportional)."""
    box = layout.box()
    if state.location:
        file, line, col = state.location
        box.label(text="%s:%d:%d" % (os.path.basename(file), line, col), icon="ERROR")
    else:
        box.label(text="not drawn", icon="ERROR")
    shown = 0
    for text in state.diagnostic.splitlines():
        m = compile_mod.LOCATED_LINE.match(text)
        if m:
            text = "%s:%s: %s" % (m["line"], m["col"], m["rest"])
        elif text.strip().startswith("|"):
            continue  # the caret line under the source line
        for piece in textwrap.wrap(text.strip(), max(16, width // 7)) or [""]:
            box.label(text=piece)
            shown += 1
        if shown >= 16:
            break
    if state.good:
        box.label(text="drawing the last good version", icon="INFO")


class STYLC_PT_material(bpy.types.Panel):
    bl_label = "stylc Style"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "material"
    poll = classmethod(lambda cls, context: _compat(cls, context) and context.material is not None)

    def draw(self, context):
        mat = context.material
        self.layout.prop(mat.stylc, "style_path")
        if not mat.stylc.style_path:
            self.layout.label(text="No style: objects with this material are not drawn", icon="INFO")
            return
        state = compile_mod.STATES.get(
            os.path.abspath(bpy.path.abspath(mat.stylc.style_path, library=mat.library))
        )
        if state is None:
            self.layout.label(text="Not compiled yet (render or use Rendered shading)")
        elif state.diagnostic:
            _draw_diagnostic(self.layout, state, context.region.width)
        else:
            passes = state.good.manifest["passes"]
            self.layout.label(
                text="%d pass%s: %s"
                % (len(passes), "" if len(passes) == 1 else "es", ", ".join(p["name"] for p in passes[:8])),
                icon="CHECKMARK",
            )
        self.layout.operator(STYLC_OT_debug_views.bl_idname, icon="IMAGE_DATA")
        obj = context.object
        views = LAST_VIEWS.get(obj.name, []) if obj else []
        if views:
            box = self.layout.box()
            box.label(text="Views of '%s' (open them in an Image Editor):" % obj.name)
            for name in views[:24]:
                box.label(text=name, icon="IMAGE")


class STYLC_PT_render(bpy.types.Panel):
    bl_label = "stylc"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"
    poll = classmethod(_compat)

    def draw(self, context):
        layout = self.layout
        warning = colour_warning(context.scene)
        if warning:
            layout.label(text="Colour management changes the style's colours", icon="ERROR")
            layout.operator(STYLC_OT_use_raw_view.bl_idname)
        status = dict(OBJECT_STATUS)  # a copy: a render thread rewrites it
        skipped = sorted(n for n, s in status.items() if s)
        if skipped:
            layout.label(text="Not drawn in the last frame:")
            for name in skipped[:20]:
                layout.label(text="%s: %s" % (name, status[name]), icon="OBJECT_DATA")
        for state in list(compile_mod.STATES.values()):
            if state.diagnostic:
                _draw_diagnostic(layout, state, context.region.width)


classes = (
    StylcMaterialSettings,
    STYLC_OT_use_raw_view,
    STYLC_OT_debug_views,
    STYLC_PT_material,
    STYLC_PT_render,
)


def register():
    for c in classes:
        bpy.utils.register_class(c)
    bpy.types.Material.stylc = bpy.props.PointerProperty(type=StylcMaterialSettings)
    for name in _SHARED_PANELS:
        panel = getattr(bpy.types, name, None)
        if panel is not None:
            panel.COMPAT_ENGINES.add(ENGINE)


def unregister():
    for name in _SHARED_PANELS:
        panel = getattr(bpy.types, name, None)
        if panel is not None:
            panel.COMPAT_ENGINES.discard(ENGINE)
    del bpy.types.Material.stylc
    for c in reversed(classes):
        bpy.utils.unregister_class(c)
