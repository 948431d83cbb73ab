"""The pictures of docs/blender.md, drawn by the add-on in Blender (run by render-blender-images.sh):
three objects in one scene, each with its own style (toon, woven, glow), and glow drawn by stylrun
and by Blender from the same exported mesh and view."""
import math
import os
import sys

import bpy

source, stylc, mesh_gltf, view_json, out = sys.argv[sys.argv.index("--") + 1 :]
sys.path.insert(0, os.path.join(source, "blender", "tests"))
import scene  # noqa: E402

os.environ["STYLC"] = stylc
scene.load_addon(source)
s = scene.setup_scene()
s.view_settings.view_transform = "Raw"
s.render.resolution_x, s.render.resolution_y = 480, 192
for i, style in enumerate(("toon", "woven", "glow")):
    obj = scene.import_mesh(mesh_gltf, name=style)
    centre = sum((v.co for v in obj.data.vertices), obj.data.vertices[0].co * 0) / len(obj.data.vertices)
    obj.location = (-centre[0] + (i - 1) * 3.2, -centre[1], -centre[2])
    obj.rotation_euler = (0, 0, math.radians((i - 1) * -20))
    scene.style_material(obj, os.path.join(source, "styles", style + ".yaml"))
cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
cam.data.lens = 50
cam.location = (0, -13.5, 1.2)
cam.rotation_euler = (math.radians(85), 0, 0)
s.collection.objects.link(cam)
s.camera = cam
scene.render(os.path.join(out, "scene.png"))
# Glow on stylrun's camera, for the side-by-side picture.
scene.setup_scene()
bpy.context.scene.view_settings.view_transform = "Raw"
bpy.context.scene.render.resolution_x = bpy.context.scene.render.resolution_y = 192
obj = scene.import_mesh(mesh_gltf)
scene.style_material(obj, os.path.join(source, "styles", "glow.yaml"))
scene.set_camera(view_json)
scene.render(os.path.join(out, "glow-blender.png"))
