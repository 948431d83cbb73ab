"""docs/images/blender/ui.png: Blender's window with the viewport in Rendered mode (glow) and the
material's stylc panel showing a broken style's located diagnostic over the last good image (run
by render-blender-images.sh, under xvfb-run: the viewport needs a window)."""
import os
import sys

import bpy

source, stylc, mesh_gltf, view_json, out = sys.argv[sys.argv.index("--") + 1 :]
sys.path.insert(0, os.path.join(source, "blender", "tests"))
import scene  # noqa: E402

os.environ["STYLC"] = stylc
addon = scene.load_addon(source)
style = os.path.join(out, "glow.yaml")
with open(os.path.join(source, "styles", "glow.yaml"), encoding="utf-8") as f:
    text = f.read()
with open(style, "w", encoding="utf-8") as f:
    f.write(text)
scene.setup_scene()
bpy.context.scene.view_settings.view_transform = "Raw"
obj = scene.import_mesh(mesh_gltf)
scene.style_material(obj, style)
scene.set_camera(view_json)
bpy.context.view_layer.objects.active = obj
obj.select_set(True)
areas = bpy.context.window.screen.areas
view3d = next(a for a in areas if a.type == "VIEW_3D")
view3d.spaces.active.shading.type = "RENDERED"
view3d.spaces.active.region_3d.view_perspective = "CAMERA"
view3d.spaces.active.overlay.show_overlays = False
props = next(a for a in areas if a.type == "PROPERTIES")
props.spaces.active.context = "MATERIAL"
step = {"n": 0}


def tick():
    step["n"] += 1
    state = addon.compile.STATES.get(os.path.abspath(style))
    if step["n"] == 1 or state is None:
        view3d.tag_redraw()
        return 0.3
    if step["n"] == 2:  # the good style is drawn: now break it on disk
        with open(style, "w", encoding="utf-8") as f:
            f.write(text.replace("map(diffuse(key), lit)", "map(difuse(key), lit)", 1))
        return 0.3
    if state.diagnostic is None and step["n"] < 40:
        return 0.2
    for a in areas:
        a.tag_redraw()
    if step["n"] < 45 and step.setdefault("settle", step["n"]) + 3 > step["n"]:
        return 0.3
    with bpy.context.temp_override(window=bpy.context.window):
        bpy.ops.screen.screenshot(filepath=os.path.join(out, "ui.png"))
    os._exit(0)


bpy.app.timers.register(tick, first_interval=0.5)
