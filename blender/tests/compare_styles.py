"""F12 renders of example styles in Blender against stylrun on the same mesh and camera:
2/255 on 99 % of the pixels covered in both (the clients' bound, examples/clients_test.cpp).

blender -b --factory-startup --python compare_styles.py -- SOURCE_DIR STYLC STYLRUN MESH OUT_DIR STYLE...
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene  # noqa: E402

source, stylc, stylrun, mesh, out, *styles = sys.argv[sys.argv.index("--") + 1 :]
os.environ["STYLC"] = stylc
addon = scene.load_addon(source)
checks = scene.Checks()
for style in styles:
    folder = os.path.join(out, style)
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(source, "styles", style + ".yaml")
    reference = scene.read_png(scene.stylrun(stylrun, path, mesh, folder))
    scene.setup_scene()
    bpy_scene = __import__("bpy").context.scene
    bpy_scene.view_settings.view_transform = "Raw"
    obj = scene.import_mesh(os.path.join(folder, "mesh.gltf"))
    scene.style_material(obj, path)
    scene.set_camera(os.path.join(folder, "view.json"))
    image = scene.render(os.path.join(folder, "blender.png"))
    status = addon.frame.OBJECT_STATUS.get(obj.name, "absent from the frame")
    checks.expect(status is None, "%s: the object is drawn (%s)" % (style, status))
    both, share, one = scene.measure(style, reference, image)
    checks.expect(both > scene.SIZE * scene.SIZE // 20, "%s: the object covers the image" % style)
    checks.expect(share >= 0.99, "%s: 99 %% of the covered pixels within 2/255" % style)
    checks.expect(one <= both // 50, "%s: the coverage is stylrun's but at silhouettes" % style)
checks.exit()
