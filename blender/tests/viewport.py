"""The viewport in Rendered mode (Blender with a window, under xvfb-run): the object is drawn by
view_draw, and a style saved on disk shows without touching the scene (the add-on's poll timer
redraws the viewport, which compiles the style again).

xvfb-run blender --factory-startup EMPTY.blend --python viewport.py -- SOURCE_DIR STYLC STYLRUN MESH OUT_DIR
"""
import os
import shutil
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene  # noqa: E402

source, stylc, stylrun, mesh, out = sys.argv[sys.argv.index("--") + 1 :]
os.environ["STYLC"] = stylc
addon = scene.load_addon(source)
checks = scene.Checks()
os.makedirs(out, exist_ok=True)
style = os.path.join(out, "viewport.yaml")
shutil.copy(os.path.join(source, "styles", "toon.yaml"), style)
scene.stylrun(stylrun, style, mesh, out)
scene.setup_scene()
bpy.context.scene.view_settings.view_transform = "Raw"
obj = scene.import_mesh(os.path.join(out, "mesh.gltf"))
scene.style_material(obj, style)
scene.set_camera(os.path.join(out, "view.json"))
area = next(a for a in bpy.context.window.screen.areas if a.type == "VIEW_3D")
area.spaces.active.shading.type = "RENDERED"
area.spaces.active.region_3d.view_perspective = "CAMERA"
area.spaces.active.overlay.show_overlays = False
state_path = os.path.abspath(style)
steps = {"n": 0, "phase": "first"}


def shot(name):
    path = os.path.join(out, name)
    with bpy.context.temp_override(window=bpy.context.window, area=area):
        bpy.ops.screen.screenshot_area(filepath=path)
    return scene.read_png(path)[1]


def finish():
    print("%d failed" % checks.failed, flush=True)
    os._exit(1 if checks.failed else 0)  # a timer cannot give Blender its exit status otherwise


def tick():
    steps["n"] += 1
    state = addon.compile.STATES.get(state_path)
    if steps["n"] > 60:
        checks.expect(
            False, "the viewport did %s within 60 ticks (%s)" % (steps["phase"], state and state.compiles)
        )
        finish()
    if steps["phase"] == "first":
        if state is None or addon.frame.OBJECT_STATUS.get(obj.name, "") is not None:
            area.tag_redraw()  # the first draw, as the user's switch to Rendered shading gives
            return 0.2
        checks.expect(state.compiles == 1, "the viewport compiled the style once (%d)" % state.compiles)
        steps["first"] = shot("first.png")
        with open(style, encoding="utf-8") as f:
            text = f.read()
        with open(style, "w", encoding="utf-8") as f:
            f.write(text.replace("#4a3658", "#1f7a3a"))
        steps["phase"], steps["n"] = "recompile after the save", 0
        return 0.2
    if state.compiles < 2:
        return 0.2  # no tag_redraw here: the add-on's own poll must notice the save
    checks.expect(state.diagnostic is None, "the edited style compiles (%s)" % state.diagnostic)
    edited = shot("edited.png")
    checks.expect(edited != steps["first"], "the viewport shows the edit")
    finish()


bpy.app.timers.register(tick, first_interval=0.5)
