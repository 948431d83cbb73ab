"""Blender with a window (under xvfb-run): an F12 render on Blender's render thread matches stylrun
(and Blender does not abort when it frees the render's engine); then the viewport in Rendered
mode draws the object, and a style saved on disk shows without touching the scene (the add-on's
poll timer redraws the viewport, which compiles the style again); then Solid shading frees the
viewport's engine.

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
reference = scene.read_png(scene.stylrun(stylrun, style, mesh, out))
scene.setup_scene()
bpy.context.scene.view_settings.view_transform = "Raw"
obj = scene.import_mesh(os.path.join(out, "mesh.gltf"))
scene.style_material(obj, style)
scene.set_camera(os.path.join(out, "view.json"))
area = next(a for a in bpy.context.window.screen.areas if a.type == "VIEW_3D")
space = area.spaces.active
space.region_3d.view_perspective = "CAMERA"
space.overlay.show_overlays = False
state_path = os.path.abspath(style)
steps = {"n": 0, "phase": "start"}
bpy.app.handlers.render_complete.append(lambda *args: steps.update(rendered=True))


def shot(name):
    path = os.path.join(out, name)
    with bpy.context.temp_override(window=bpy.context.window, area=area):
        bpy.ops.screen.screenshot_area(filepath=path)
    return scene.read_png(path)[1]


def finish():
    print("%d failed" % checks.failed, flush=True)
    os._exit(1 if checks.failed else 0)  # a timer cannot give Blender its exit status otherwise


def next_phase(name):
    steps["phase"], steps["n"] = name, 0


def tick():
    steps["n"] += 1
    state = addon.compile.STATES.get(state_path)
    if steps["n"] > 160:  # 40 s or more a phase: a loaded machine, not a hang
        checks.expect(
            False, "%s within 160 ticks (compiles: %s)" % (steps["phase"], state and state.compiles)
        )
        finish()
    phase = steps["phase"]
    if phase == "start":
        bpy.ops.render.render("INVOKE_DEFAULT")  # on the render thread, as F12
        next_phase("the F12 render")
    elif phase == "the F12 render":
        if steps.get("rendered"):
            next_phase("the render's engine freed")
    elif phase == "the render's engine freed":
        if steps["n"] < 4:
            return 0.25
        path = os.path.join(out, "f12.png")
        bpy.data.images["Render Result"].save_render(path)
        both, within, one, worst = scene.compare(reference, scene.read_png(path))
        print(
            "F12: %d covered in both, %d within 2/255, %d in one only, worst %.1f/255"
            % (both, within, one, 255 * worst)
        )
        checks.expect(
            both > 1000 and within >= 0.99 * both and one <= both // 50, "the F12 render matches stylrun"
        )
        space.shading.type = "RENDERED"
        next_phase("the first viewport draw")
    elif phase == "the first viewport draw":
        if addon.frame.OBJECT_STATUS.get(obj.name, "") is not None:
            area.tag_redraw()
            return 0.2
        checks.expect(state.compiles == 1, "the style was compiled once (%d)" % state.compiles)
        steps["first"] = shot("first.png")
        with open(style, encoding="utf-8") as f:
            text = f.read()
        with open(style, "w", encoding="utf-8") as f:
            f.write(text.replace("#4a3658", "#1f7a3a"))
        next_phase("a recompile after the save")
    elif phase == "a recompile after the save":
        if state.compiles < 2:
            return 0.2  # no tag_redraw here: the add-on's own poll must notice the save
        checks.expect(state.diagnostic is None, "the edited style compiles (%s)" % state.diagnostic)
        checks.expect(shot("edited.png") != steps["first"], "the viewport shows the edit")
        space.shading.type = "SOLID"
        next_phase("the viewport's engine freed")
    elif phase == "the viewport's engine freed":
        if steps["n"] < 4:
            area.tag_redraw()
            return 0.25
        finish()
    return 0.25


bpy.app.timers.register(tick, first_interval=0.5)
